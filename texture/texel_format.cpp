// The format table behind texture_format.h: storage layout and sampling class per format.
#include "texture/texel_format.h"

#include <algorithm>
#include <cctype>

namespace fragcheck::texture {
namespace {

// name, components, component bytes, kind, float storage, normalized, srgb, depth, filterable
constexpr TexelFormatInfo kFormats[] = {
    {"rgba8", 4, 1, TexelKind::kFloat, false, true, false, false, true},
    {"rgb8", 3, 1, TexelKind::kFloat, false, true, false, false, true},
    {"luminance", 1, 1, TexelKind::kFloat, false, true, false, false, true},
    {"luminance_alpha", 2, 1, TexelKind::kFloat, false, true, false, false, true},
    {"alpha", 1, 1, TexelKind::kFloat, false, true, false, false, true},
    {"srgb8_alpha8", 4, 1, TexelKind::kFloat, false, true, true, false, true},
    {"rgba16f", 4, 2, TexelKind::kFloat, true, false, false, false, true},
    {"rgba32f", 4, 4, TexelKind::kFloat, true, false, false, false, false},
    {"rgba8i", 4, 1, TexelKind::kInt, false, false, false, false, false},
    {"rgba8ui", 4, 1, TexelKind::kUint, false, false, false, false, false},
    {"rgba32i", 4, 4, TexelKind::kInt, false, false, false, false, false},
    {"rgba32ui", 4, 4, TexelKind::kUint, false, false, false, false, false},
    {"depth32f", 1, 4, TexelKind::kFloat, true, false, false, true, false},
};
constexpr int kFormatCount = int(sizeof(kFormats) / sizeof(kFormats[0]));
static_assert(kFormatCount == int(TexelFormat::kDepth32f) + 1, "one row per TexelFormat, in order");

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (s.rfind("gl_", 0) == 0) s = s.substr(3);
  return s;
}

}  // namespace

const TexelFormatInfo& format_info(TexelFormat f) { return kFormats[int(f)]; }

bool parse_texel_format(const std::string& name, TexelFormat* out) {
  std::string n = lower(name);
  // GL's spellings of the same formats
  if (n == "rgba") n = "rgba8";
  else if (n == "rgb") n = "rgb8";
  else if (n == "depth_component32f") n = "depth32f";
  for (int i = 0; i < kFormatCount; ++i)
    if (n == kFormats[i].name) {
      *out = TexelFormat(i);
      return true;
    }
  return false;
}

bool parse_texture_target(const std::string& name, TextureTarget* out) {
  std::string n = lower(name);
  if (n.rfind("texture_", 0) == 0) n = n.substr(8);
  if (n == "2d") *out = TextureTarget::k2D;
  else if (n == "3d") *out = TextureTarget::k3D;
  else if (n == "cube" || n == "cube_map") *out = TextureTarget::kCube;
  else if (n == "2d_array") *out = TextureTarget::k2DArray;
  else return false;
  return true;
}

const char* target_name(TextureTarget t) {
  switch (t) {
    case TextureTarget::k2D: return "2d";
    case TextureTarget::k3D: return "3d";
    case TextureTarget::kCube: return "cube";
    case TextureTarget::k2DArray: return "2d_array";
  }
  return "?";
}

}  // namespace fragcheck::texture
