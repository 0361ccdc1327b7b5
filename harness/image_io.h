// Reading textures and writing render results through OpenImageIO.
#pragma once

#include <string>

#include "interp/framebuffer.h"
#include "interp/texture.h"

namespace fragcheck::harness {

/// Load an 8-bit image as a texture (rows flipped so the image's top is t = 1). Returns false
/// with `error` set for a missing, unreadable or oversized file.
bool load_texture(const std::string& path, interp::Texture2D* out, std::string* error);

/// Write draw buffer 0: .exr keeps float values, any other extension gets RGBA8.
bool write_image(const std::string& path, const interp::Framebuffer& fb, std::string* error);

}  // namespace fragcheck::harness
