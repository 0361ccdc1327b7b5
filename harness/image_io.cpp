#include "harness/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>

namespace fragcheck::harness {

bool load_image_rgba8(const std::string& path, Image8* out, std::string* error) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    *error = "cannot read image '" + path + "': " + OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.width > interp::kMaxTextureSize ||
      spec.height > interp::kMaxTextureSize) {
    *error = "image '" + path + "' is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
             "; textures are limited to " + std::to_string(interp::kMaxTextureSize) + " per side";
    return false;
  }
  int channels = std::clamp(spec.nchannels, 1, 4);
  std::vector<uint8_t> data(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, data.data())) {
    *error = "cannot decode image '" + path + "': " + in->geterror();
    return false;
  }
  // To RGBA, bottom row first. Grey images replicate into RGB.
  std::vector<uint8_t> rgba(size_t(spec.width) * spec.height * 4);
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      const uint8_t* s = &data[(size_t(spec.height - 1 - y) * spec.width + x) * spec.nchannels];
      uint8_t* d = &rgba[(size_t(y) * spec.width + x) * 4];
      if (channels <= 2) {
        d[0] = d[1] = d[2] = s[0];
        d[3] = channels == 2 ? s[1] : 255;
      } else {
        d[0] = s[0];
        d[1] = s[1];
        d[2] = s[2];
        d[3] = channels == 4 ? s[3] : 255;
      }
    }
  out->width = spec.width;
  out->height = spec.height;
  out->rgba8 = std::move(rgba);
  return true;
}

bool write_image(const std::string& path, const interp::Framebuffer& fb, std::string* error) {
  bool exr = path.size() > 4 && path.substr(path.size() - 4) == ".exr";
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    *error = "cannot write '" + path + "': " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(fb.width, fb.height, 4, exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec)) {
    *error = "cannot write '" + path + "': " + out->geterror();
    return false;
  }
  bool ok;
  // Images store the top row first; the framebuffer stores the bottom row first.
  if (exr) {
    std::vector<float> rows(fb.color[0].size());
    for (int y = 0; y < fb.height; ++y)
      std::copy_n(fb.pixel(0, fb.height - 1 - y), size_t(fb.width) * 4, &rows[size_t(y) * fb.width * 4]);
    ok = out->write_image(OIIO::TypeDesc::FLOAT, rows.data());
  } else {
    std::vector<uint8_t> rgba = fb.to_rgba8(0), rows(rgba.size());
    for (int y = 0; y < fb.height; ++y)
      std::copy_n(&rgba[size_t(fb.height - 1 - y) * fb.width * 4], size_t(fb.width) * 4, &rows[size_t(y) * fb.width * 4]);
    ok = out->write_image(OIIO::TypeDesc::UINT8, rows.data());
  }
  if (!ok) *error = "cannot write '" + path + "': " + out->geterror();
  out->close();
  return ok;
}

}  // namespace fragcheck::harness
