// From the bytes glTexImage* receives (texture/texel_format.h storage layouts) to the float
// RGBA texels the interpreter samples, per ES 3.0 §3.8.3:
// - UNORM8 k -> the float nearest k/255 (eq. 2.1);
// - SRGB8_ALPHA8: R, G, B decoded with eq. 3.24 (in double, then rounded to float) before any
//   filtering, as §3.8.15 requires; A stays k/255;
// - RGBA16F: the binary16 value exactly (every binary16 is a binary32);
// - table 3.15 expansions: LUMINANCE (L,L,L,1), LUMINANCE_ALPHA (L,L,L,A), ALPHA (0,0,0,A),
//   RGB (R,G,B,1), DEPTH_COMPONENT (D,0,0,1);
// - integer formats: the int32 / uint32 value's bit pattern in each component (int8 sign
//   extended), for isampler / usampler lookups that return them unchanged.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "texture/texture.h"
#include "texture/texel_format.h"

namespace fragcheck::texture {

/// binary16 bits -> the same value as binary32 (subnormals, infinities and NaN included).
float half_to_float(uint16_t h);
/// ES 3.0 eq. 3.24 for c_s = k / 255, rounded to float.
float srgb8_to_linear(uint8_t k);

/// Converts one level of `format` (width x height x depth texels, tightly packed, rows bottom
/// up) into `out`. False with a message when `size` is not the level's byte count or a size is
/// not positive.
bool convert_level(TexelFormat format, int width, int height, int depth, const uint8_t* data, size_t size,
                   TextureLevel* out, std::string* error);

}  // namespace fragcheck::texture
