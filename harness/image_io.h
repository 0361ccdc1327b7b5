// Reading textures and writing render results through OpenImageIO.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "interp/framebuffer.h"
#include "interp/texture.h"

namespace fragcheck::harness {

/// An 8-bit RGBA image, row 0 = bottom (t near 0), as every engine receives its texels.
struct Image8 {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba8;
};

/// Load an image as RGBA8 (grey replicates into RGB, alpha 1 when absent), rows flipped so
/// the image's top row is t = 1. Returns false with `error` set for a missing, unreadable or
/// oversized file.
bool load_image_rgba8(const std::string& path, Image8* out, std::string* error);

/// Write draw buffer 0: .exr keeps float values, any other extension gets RGBA8.
bool write_image(const std::string& path, const interp::Framebuffer& fb, std::string* error);

}  // namespace fragcheck::harness
