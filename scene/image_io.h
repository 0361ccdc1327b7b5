// Reading textures and writing render results through OpenImageIO.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "interp/framebuffer.h"
#include "texture/texture.h"
#include "texture/texel_format.h"

namespace fragcheck::scene {

/// An 8-bit RGBA image, row 0 = bottom (t near 0), as every engine receives its texels.
struct Image8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba8;
};

/// Load an image as RGBA8 (grey replicates into RGB, alpha 1 when absent), rows flipped so
/// the image's top row is t = 1. Returns false with `error` set for a missing, unreadable or
/// oversized file.
bool load_image_rgba8(const std::string& path, Image8* out, std::string* error);

/// One level of an image file in a texel format's storage layout (texture/texel_format.h),
/// rows flipped so the image's top row is t = 1.
struct ImageLevel {
  int width = 0, height = 0;
  std::vector<uint8_t> data;
};

/// Load an image file's texels in `format`'s layout: every MIP level the file holds (OpenImageIO
/// miplevels; a file without MIP levels but with several subimages gives those as levels 0, 1,
/// ...), or only the first when `all_levels` is false. The file's channels map to the format's
/// components as docs/scene-format.md says; 8-bit formats read 8-bit values, float formats read
/// float values (rgba16f rounded to binary16, nearest even), integer formats the file's own
/// integers unnormalized (out-of-range values are errors), depth32f the first channel (in [0, 1]).
/// Returns false with `error` for a missing, unreadable, oversized or unconvertible file.
bool load_image_levels(const std::string& path, texture::TexelFormat format, bool all_levels,
                       std::vector<ImageLevel>* out, std::string* error);

/// Write draw buffer 0: .exr keeps float values, any other extension gets RGBA8.
bool write_image(const std::string& path, const interp::Framebuffer& fb, std::string* error);

}  // namespace fragcheck::scene
