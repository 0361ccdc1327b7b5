#include "texture/texture.h"

#include <algorithm>
#include <cctype>

namespace fragcheck::texture {

namespace {

std::string normalize(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (s.rfind("gl_", 0) == 0) s = s.substr(3);
  return s;
}

}  // namespace

bool parse_filter(const std::string& name, Filter* out) {
  static const std::pair<const char*, Filter> kNames[] = {
      {"nearest", Filter::kNearest},
      {"linear", Filter::kLinear},
      {"nearest_mipmap_nearest", Filter::kNearestMipmapNearest},
      {"linear_mipmap_nearest", Filter::kLinearMipmapNearest},
      {"nearest_mipmap_linear", Filter::kNearestMipmapLinear},
      {"linear_mipmap_linear", Filter::kLinearMipmapLinear},
  };
  std::string n = normalize(name);
  for (const auto& [text, f] : kNames)
    if (n == text) {
      *out = f;
      return true;
    }
  return false;
}

bool parse_wrap(const std::string& name, Wrap* out) {
  std::string n = normalize(name);
  if (n == "repeat") *out = Wrap::kRepeat;
  else if (n == "clamp_to_edge") *out = Wrap::kClampToEdge;
  else if (n == "mirrored_repeat") *out = Wrap::kMirroredRepeat;
  else return false;
  return true;
}

const char* filter_name(Filter f) {
  switch (f) {
    case Filter::kNearest: return "nearest";
    case Filter::kLinear: return "linear";
    case Filter::kNearestMipmapNearest: return "nearest_mipmap_nearest";
    case Filter::kLinearMipmapNearest: return "linear_mipmap_nearest";
    case Filter::kNearestMipmapLinear: return "nearest_mipmap_linear";
    case Filter::kLinearMipmapLinear: return "linear_mipmap_linear";
  }
  return "?";
}

const char* wrap_name(Wrap w) {
  switch (w) {
    case Wrap::kRepeat: return "repeat";
    case Wrap::kClampToEdge: return "clamp_to_edge";
    case Wrap::kMirroredRepeat: return "mirrored_repeat";
  }
  return "?";
}

Texture Texture::from_unorm8(int w, int h, int channels, const uint8_t* data) {
  Texture t;
  t.format = channels == 3 ? TexelFormat::kRgb8 : TexelFormat::kRgba8;
  TextureLevel& l = t.levels.emplace_back();
  l.width = w;
  l.height = h;
  l.texels.resize(size_t(w) * h * 4);
  for (size_t p = 0; p < size_t(w) * h; ++p) {
    for (int k = 0; k < 4; ++k) {
      // UNORM8 k/255 exactly as the spec converts it (ES 3.0 eq. 2.1)
      l.texels[p * 4 + k] = k < channels ? float(data[p * channels + k]) / 255.0f : 1.0f;
    }
  }
  return t;
}

void Texture::add_level_unorm8(int w, int h, const uint8_t* rgba8) {
  TextureLevel& l = levels.emplace_back();
  l.width = w;
  l.height = h;
  l.texels.resize(size_t(w) * h * 4);
  for (size_t k = 0; k < l.texels.size(); ++k) l.texels[k] = float(rgba8[k]) / 255.0f;  // as from_unorm8
}

}  // namespace fragcheck::texture
