// Mip chain generation with the arithmetic of Mesa's glGenerateMipmap (MESA-NOTES C.9), so a
// chain built here and uploaded level by level gives Mesa and the interpreter the same texels.
//
// Rule, measured on softpipe and on llvmpipe with GALLIVM_PERF=no_aos_sampling (bit-exact) for
// 2D RGBA8:
// - level L+1 has size max(1, floor(w_L / 2)) x max(1, floor(h_L / 2)), down to 1x1;
// - each level is a bilinear blit of the previous one (not of level 0), CLAMP_TO_EDGE, sampled
//   at the new level's texel centres: s = (i + 0.5f) / w_new, u = s * w_prev - 0.5f,
//   i0 = floor(u), a = u - i0 (the same for t). For POT sizes this is exactly a 2x2 box; for
//   NPOT sizes it is not (5 -> 2 reads texels 0/1 with a = 0.75 and 3/4 with a = 0.25);
// - bytes become floats as x * (1.0f / 255.0f); lerp(a, b, t) = a + t * (b - a), along x first
//   (both rows), then along y; stored as round_half_even(float(v * 255)), saturated.
// Default llvmpipe (8-bit fixed-point AoS filtering) differs by up to 1 in ~40 % of channels.
//
// The other formats and targets follow the same geometry. Measured against glGenerateMipmap
// on softpipe and llvmpipe (no_aos_sampling) with random texels (7x5, 8x8, 4x4x4, 5x3x7,
// 5x6x3 arrays, 5x5 cubes), although every engine receives the levels built here anyway:
// - every UNORM8 format (rgb8, luminance, luminance_alpha, alpha) per stored component as
//   above: bit-exact on softpipe for POT sizes, 3D, arrays and cubes; an NPOT 2D level can be
//   one step off in a rare component (the blit's weights differ in the last float bit);
// - srgb8_alpha8 decodes R, G, B to linear (ES 3.0 eq. 3.24) before filtering and encodes the
//   result back (rounded to nearest), as Mesa's blit does through sRGB views: Mesa's encoder
//   is an approximation, so ~3 % of components are one step off;
// - rgba16f, rgba32f and depth32f filter in float; rgba32f and depth32f store the float
//   (bit-exact on softpipe for POT sizes, NPOT within one ulp), rgba16f rounds toward zero to
//   binary16, as the blit's store does (bit-exact on softpipe for POT sizes, 3D, arrays and
//   cubes, NPOT within one binary16 step; nearest-even would differ in ~40 % of components). GL's own GenerateMipmap refuses these in ES 3.0 (§3.8.9: not
//   color-renderable, or not filterable); these levels are uploaded one by one;
// - integer formats cannot be generated (ES 3.0 §3.8.9: INVALID_OPERATION): see can_generate;
// - cube maps per face, 2D arrays per layer (the layer count stays);
// - 3D textures halve the depth too, max(1, floor(d / 2)), with the same taps along r: each
//   new texel is the bilinear value of its two source slices z0, z1 (x then y, as above), then
//   lerp(slice z0, slice z1, c) along z (trilinear, the blit's LINEAR filter in 3D; bit-exact
//   on softpipe).
#pragma once

#include <cstdint>
#include <vector>

#include "texture/texel_format.h"

namespace fragcheck::texture {

struct MipImage8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba8;  // width*height*4, row 0 = t near 0
};

/// Levels 1..n of the chain whose level 0 is `rgba8` (w x h RGBA8), in order, the last 1x1.
/// Empty for a 1x1 (or empty) level 0.
std::vector<MipImage8> generate_mipmaps(const uint8_t* rgba8, int w, int h);

/// A level in a format's storage layout (texture_format.h): `depth` slices / layers / 6 faces.
struct MipLevel {
  int width = 0, height = 0, depth = 1;
  std::vector<uint8_t> data;
};

/// Whether levels of `format` may be generated: not for the integer formats.
bool can_generate_mipmaps(TexelFormat format);

/// Levels 1..n of any format and target (the rules above), the last 1x1 (x1 for 3D). Empty
/// for a 1x1 level 0 or an integer format. `level0.depth` is the slice count (3D), the layer
/// count (2D array) or 6 (cube).
std::vector<MipLevel> generate_mipmaps(TexelFormat format, TextureTarget target, const MipLevel& level0);
/// The same from level 0's texels in place (width * height * depth texels in storage layout).
std::vector<MipLevel> generate_mipmaps(TexelFormat format, TextureTarget target, int width, int height, int depth,
                                       const uint8_t* level0);

/// A stored component as a number: the byte of a UNORM8 format (0..255, not normalized), the
/// integer of an integer format, the float of a float format (binary16 decoded exactly).
double load_component(TexelFormat format, const uint8_t* texel, int k);
/// The reverse: UNORM8 bytes and integers are saturated to the component's range (values are
/// rounded to nearest first), binary16 is rounded to nearest even, binary32 from double to
/// nearest. Native byte order (little-endian on every host fragcheck builds on).
void store_component(TexelFormat format, uint8_t* texel, int k, double value);

}  // namespace fragcheck::texture
