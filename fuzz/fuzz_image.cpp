// Fuzz target: the image loaders behind scene textures (scene/image_io.h, OpenImageIO under
// them). The first byte picks the file type, since OpenImageIO goes by the extension, and the
// texel format the levels are converted to.
#include <string>

#include "fuzz_input.h"
#include "scene/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace fragcheck;
  if (size < 1) return 0;
  static const char* kExtensions[] = {".png", ".exr", ".jpg", ".tga", ".bmp", ".hdr", ".ppm", ".tif"};
  static const texture::TexelFormat kFormats[] = {texture::TexelFormat::kRgba8, texture::TexelFormat::kRgba32f,
                                                  texture::TexelFormat::kRgba16f, texture::TexelFormat::kRgba32ui};
  const uint8_t pick = data[0];
  const std::string path = fuzz::write_scratch(std::string("image") + kExtensions[pick % 8], data + 1, size - 1);
  std::string error;
  scene::Image8 image;
  scene::load_image_rgba8(path, &image, &error);
  std::vector<scene::ImageLevel> levels;
  scene::load_image_levels(path, kFormats[(pick >> 3) % 4], (pick >> 5) & 1, &levels, &error);
  return 0;
}
