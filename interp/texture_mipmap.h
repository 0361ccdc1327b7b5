// Mip chain generation with the arithmetic of Mesa's glGenerateMipmap (MESA-NOTES C.9), so a
// chain built here and uploaded level by level gives Mesa and the interpreter the same texels.
//
// Rule, measured on softpipe and on llvmpipe with GALLIVM_PERF=no_aos_sampling (bit-exact):
// - level L+1 has size max(1, floor(w_L / 2)) x max(1, floor(h_L / 2)), down to 1x1;
// - each level is a bilinear blit of the previous one (not of level 0), CLAMP_TO_EDGE, sampled
//   at the new level's texel centres: s = (i + 0.5f) / w_new, u = s * w_prev - 0.5f,
//   i0 = floor(u), a = u - i0 (the same for t). For POT sizes this is exactly a 2x2 box; for
//   NPOT sizes it is not (5 -> 2 reads texels 0/1 with a = 0.75 and 3/4 with a = 0.25);
// - bytes become floats as x * (1.0f / 255.0f); lerp(a, b, t) = a + t * (b - a), along x first
//   (both rows), then along y; stored as round_half_even(float(v * 255)), saturated.
// Default llvmpipe (8-bit fixed-point AoS filtering) differs by up to 1 in ~40 % of channels.
#pragma once

#include <cstdint>
#include <vector>

namespace fragcheck::interp {

struct MipImage8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba8;  // width*height*4, row 0 = t near 0
};

/// Levels 1..n of the chain whose level 0 is `rgba8` (w x h RGBA8), in order, the last 1x1.
/// Empty for a 1x1 (or empty) level 0.
std::vector<MipImage8> generate_mipmaps(const uint8_t* rgba8, int w, int h);

}  // namespace fragcheck::interp
