#include "scene/image_io.h"


#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "base/atomic_file.h"
#include "texture/mipmap.h"

namespace fragcheck::scene {

namespace {

/// The file's channels as the format's components (docs/scene-format.md): RGBA-like formats
/// take R, G, B, A (a grey file replicates into R, G, B; a missing alpha is 1); luminance takes
/// the first channel; luminance_alpha the first and the alpha (1 when absent); alpha the
/// file's alpha, or its only channel; depth32f the first channel.
int source_channel(texture::TexelFormat f, int nch, int k, bool* one) {
  using F = texture::TexelFormat;
  *one = false;
  bool has_alpha = nch == 2 || nch >= 4;
  int alpha = nch == 2 ? 1 : 3;
  switch (f) {
    case F::kLuminance8:
    case F::kDepth32f: return 0;
    case F::kLuminanceAlpha8:
      if (k == 0) return 0;
      *one = !has_alpha;
      return alpha;
    case F::kAlpha8: return has_alpha ? alpha : 0;
    default:
      if (k == 3) {
        *one = !has_alpha;
        return alpha;
      }
      return nch <= 2 ? 0 : k;
  }
}

/// The file's integers (unnormalized) for an integer format, from its native pixel type.
bool native_integers(const OIIO::ImageSpec& spec, OIIO::TypeDesc* type) {
  switch (spec.format.basetype) {
    case OIIO::TypeDesc::UINT8:
    case OIIO::TypeDesc::INT8:
    case OIIO::TypeDesc::UINT16:
    case OIIO::TypeDesc::INT16:
    case OIIO::TypeDesc::UINT32:
    case OIIO::TypeDesc::INT32:
      *type = spec.format;
      return true;
    default: return false;
  }
}

double native_value(const OIIO::TypeDesc& t, const uint8_t* p) {
  switch (t.basetype) {
    case OIIO::TypeDesc::UINT8: return *p;
    case OIIO::TypeDesc::INT8: return int8_t(*p);
    case OIIO::TypeDesc::UINT16: { uint16_t v; std::memcpy(&v, p, 2); return v; }
    case OIIO::TypeDesc::INT16: { int16_t v; std::memcpy(&v, p, 2); return v; }
    case OIIO::TypeDesc::UINT32: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    default: { int32_t v; std::memcpy(&v, p, 4); return v; }
  }
}

}  // namespace

bool load_image_levels(const std::string& path, texture::TexelFormat format, bool all_levels,
                       std::vector<ImageLevel>* out, std::string* error) {
  const texture::TexelFormatInfo& fi = texture::format_info(format);
  // The file's own values: no premultiplication by alpha (GL receives unassociated texels).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    *error = "cannot read image '" + path + "': " + OIIO::geterror();
    return false;
  }
  // MIP levels of subimage 0, or else the subimages as levels.
  std::vector<std::pair<int, int>> which;  // (subimage, miplevel)
  // A full chain of a 4096-texel side has 13 levels: a file claiming more is not read beyond
  // them (each further level would be read before its size is known to be wrong).
  constexpr int kMaxLevels = 13;
  for (int m = 0; m <= kMaxLevels && in->seek_subimage(0, m); ++m) which.push_back({0, m});
  if (which.size() <= 1)
    for (int s = 1; s <= kMaxLevels && in->seek_subimage(s, 0); ++s) which.push_back({s, 0});
  if (which.size() > size_t(kMaxLevels)) {
    *error = "image '" + path + "' has more than " + std::to_string(kMaxLevels) +
             " levels, more than a full chain of the largest texture";
    return false;
  }
  if (which.empty()) which.push_back({0, 0});
  if (!all_levels) which.resize(1);
  out->clear();
  for (size_t li = 0; li < which.size(); ++li) {
    auto [sub, mip] = which[li];
    OIIO::ImageSpec spec;
    if (!in->seek_subimage(sub, mip, spec)) {
      *error = "cannot read level " + std::to_string(li) + " of image '" + path + "': " + in->geterror();
      return false;
    }
    std::string lv = li ? " (level " + std::to_string(li) + ")" : "";
    if (spec.width <= 0 || spec.height <= 0 || spec.width > texture::kMaxTextureSize ||
        spec.height > texture::kMaxTextureSize || spec.depth > 1) {
      *error = "image '" + path + "'" + lv + " is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
               (spec.depth > 1 ? "x" + std::to_string(spec.depth) : "") + "; textures are limited to " +
               std::to_string(texture::kMaxTextureSize) + " per side (and one slice per file)";
      return false;
    }
    // At most four channels are read: the rest would never reach a texel, and a file may
    // claim thousands of them.
    const int nch = std::clamp(spec.nchannels, 1, 4);
    OIIO::TypeDesc type = fi.normalized ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
    // A float format from an 8- or 16-bit file: k / (2^n - 1) computed here in double and
    // rounded once (OpenImageIO's own conversion may be an ulp off).
    double unorm_scale = 0;
    if (fi.kind == texture::TexelKind::kFloat && !fi.normalized) {
      if (spec.format.basetype == OIIO::TypeDesc::UINT8) {
        type = OIIO::TypeDesc::UINT8;
        unorm_scale = 255.0;
      } else if (spec.format.basetype == OIIO::TypeDesc::UINT16) {
        type = OIIO::TypeDesc::UINT16;
        unorm_scale = 65535.0;
      }
    }
    if (fi.kind != texture::TexelKind::kFloat && !native_integers(spec, &type)) {
      *error = "image '" + path + "' has " + spec.format.c_str() + " pixels; the integer format " + fi.name +
               " needs an integer image (8, 16 or 32 bits)";
      return false;
    }
    const size_t csize = type.size();
    std::vector<uint8_t> raw(size_t(spec.width) * spec.height * size_t(nch) * csize);
    if (!in->read_image(sub, mip, 0, nch, type, raw.data())) {
      *error = "cannot decode image '" + path + "'" + lv + ": " + in->geterror();
      return false;
    }
    // The range an integer format holds, for the range check.
    double lo = 0, hi = 0;
    if (fi.kind != texture::TexelKind::kFloat) {
      bool i8 = fi.component_bytes == 1;
      lo = fi.kind == texture::TexelKind::kInt ? (i8 ? -128.0 : -2147483648.0) : 0.0;
      hi = fi.kind == texture::TexelKind::kInt ? (i8 ? 127.0 : 2147483647.0) : (i8 ? 255.0 : 4294967295.0);
    }
    ImageLevel level;
    level.width = spec.width;
    level.height = spec.height;
    level.data.resize(size_t(spec.width) * spec.height * size_t(fi.bytes_per_texel()));
    for (int y = 0; y < spec.height; ++y)
      for (int x = 0; x < spec.width; ++x) {
        // Images store the top row first; textures have row 0 at t near 0.
        const uint8_t* s = &raw[(size_t(spec.height - 1 - y) * spec.width + size_t(x)) * size_t(nch) * csize];
        uint8_t* d = &level.data[(size_t(y) * spec.width + size_t(x)) * size_t(fi.bytes_per_texel())];
        for (int k = 0; k < fi.components; ++k) {
          bool one = false;
          int c = source_channel(format, nch, k, &one);
          double v;
          if (fi.normalized) {
            v = one ? 255.0 : double(s[c]);
          } else if (fi.kind == texture::TexelKind::kFloat) {
            // A channel the file lacks (`one`) is not read: its index is past the pixel.
            if (one) {
              v = 1.0;
            } else if (unorm_scale > 0) {
              v = native_value(type, s + size_t(c) * csize) / unorm_scale;
            } else {
              float f;
              std::memcpy(&f, s + size_t(c) * 4, 4);
              v = double(f);
            }
            if (!std::isfinite(v) || (fi.depth && (v < 0 || v > 1))) {
              *error = "image '" + path + "'" + lv + " has the value " + std::to_string(v) + " at (" +
                       std::to_string(x) + ", " + std::to_string(spec.height - 1 - y) + "); " + fi.name +
                       (fi.depth ? " depths must be in [0, 1]" : " texels must be finite");
              return false;
            }
          } else {
            v = one ? 1.0 : native_value(type, s + size_t(c) * csize);
            if (v < lo || v > hi) {
              *error = "image '" + path + "'" + lv + " has the value " + std::to_string(int64_t(v)) + " at (" +
                       std::to_string(x) + ", " + std::to_string(spec.height - 1 - y) + "), outside " + fi.name +
                       "'s range";
              return false;
            }
          }
          // rgba16f: rounded to binary16 here, nearest even (store_component).
          texture::store_component(format, d, k, v);
        }
      }
    out->push_back(std::move(level));
  }
  return true;
}

bool load_image_rgba8(const std::string& path, Image8* out, std::string* error) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    *error = "cannot read image '" + path + "': " + OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.width > texture::kMaxTextureSize ||
      spec.height > texture::kMaxTextureSize) {
    *error = "image '" + path + "' is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
             "; textures are limited to " + std::to_string(texture::kMaxTextureSize) + " per side";
    return false;
  }
  // At most four channels are read (a file may claim thousands).
  const int channels = std::clamp(spec.nchannels, 1, 4);
  std::vector<uint8_t> data(size_t(spec.width) * spec.height * size_t(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, data.data())) {
    *error = "cannot decode image '" + path + "': " + in->geterror();
    return false;
  }
  // To RGBA, bottom row first. Grey images replicate into RGB.
  std::vector<uint8_t> rgba(size_t(spec.width) * spec.height * 4);
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      const uint8_t* s = &data[(size_t(spec.height - 1 - y) * spec.width + x) * size_t(channels)];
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
  AtomicFile file(path);  // in full or not at all; the temporary keeps the extension
  auto out = OIIO::ImageOutput::create(file.temp_path());
  if (!out) {
    *error = "cannot write '" + path + "': " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(fb.width, fb.height, 4, exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (!out->open(file.temp_path(), spec)) {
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
  if (!out->close() && ok) {
    *error = "cannot finish '" + path + "': " + out->geterror();
    return false;
  }
  return ok && file.commit(error);
}

}  // namespace fragcheck::scene
