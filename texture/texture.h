// Textures and sampler state as the interpreter samples them. Texels are stored as float RGBA
// (UNORM8 sources converted exactly to k/255; integer formats as their bit patterns), row 0 at
// t = 0 as in GL. A texture is a target (2D, 3D, cube, 2D array) with a chain of levels given
// explicitly (texture_mipmap.h builds 2D chains the way Mesa's glGenerateMipmap does).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "texture/texel_format.h"

namespace fragcheck::texture {

enum class Filter : uint8_t {
  kNearest,
  kLinear,
  kNearestMipmapNearest,
  kLinearMipmapNearest,
  kNearestMipmapLinear,
  kLinearMipmapLinear,
};
enum class Wrap : uint8_t { kRepeat, kClampToEdge, kMirroredRepeat };
/// ES 3.0 table 3.20 TEXTURE_COMPARE_FUNC.
enum class CompareFunc : uint8_t { kLequal, kGequal, kLess, kGreater, kEqual, kNotequal, kAlways, kNever };

bool parse_filter(const std::string& name, Filter* out);  // "nearest", "linear_mipmap_linear", GL_*
bool parse_wrap(const std::string& name, Wrap* out);      // "repeat", "clamp_to_edge", GL_*
const char* filter_name(Filter f);
const char* wrap_name(Wrap w);

/// GL defaults (ES 2.0 §3.7.12): NEAREST_MIPMAP_LINEAR / LINEAR / REPEAT.
struct SamplerState {
  Filter min_filter = Filter::kNearestMipmapLinear;
  Filter mag_filter = Filter::kLinear;
  Wrap wrap_s = Wrap::kRepeat;
  Wrap wrap_t = Wrap::kRepeat;
  Wrap wrap_r = Wrap::kRepeat;  // 3D textures (ES 3.0)
  // ES 3.0 §3.8.7 texture/sampler state (ES 2.0 has none of it: its defaults are ES2's rules).
  float min_lod = -1000, max_lod = 1000;  // λ is clamped to [min_lod, max_lod] (eq. 3.18)
  int base_level = 0, max_level = 1000;   // the levels a lookup may use
  // ES 3.0 §3.8.16 depth comparison: off unless the scene names a compare function.
  bool compare = false;
  CompareFunc compare_func = CompareFunc::kLequal;
};

/// Largest texture side accepted from any input (scene, piglit command, image file).
constexpr int kMaxTextureSize = 4096;  // 4096^2 float RGBA texels = 256 MiB

/// One mip level: `depth` images of width x height texels, float RGBA each, row 0 = t near 0.
/// depth is the slice count of a 3D level, the layer count of a 2D array level, 6 for a cube
/// level (faces in GL's order, texture_format.h kCubeFaces) and 1 for 2D. Integer formats keep
/// each component's int32/uint32 bit pattern in the float's storage (never used as a float).
struct TextureLevel {
  int width = 0, height = 0, depth = 1;
  std::vector<float> texels;  // width*height*depth*4, image k starting at texel k*width*height
};

/// One image (a 2D level, a 3D slice, an array layer or a cube face) as the sampler reads it.
struct LevelView {
  int width = 0, height = 0;
  const float* texels = nullptr;
  const float* texel(int x, int y) const { return texels + (size_t(y) * width + x) * 4; }
};

/// A texture as the interpreter samples it: its target, the format its texels came from (which
/// decides completeness and what kind of sampler may read it), the levels, and the sampler
/// state. Texel values are already expanded to RGBA (ES 3.0 table 3.15) and, for sRGB, decoded
/// (texture_convert.h builds them from glTexImage bytes).
struct Texture {
  TextureTarget target = TextureTarget::k2D;
  TexelFormat format = TexelFormat::kRgba8;
  std::vector<TextureLevel> levels;  // level 0 first
  SamplerState sampler;

  int level_count() const { return int(levels.size()); }
  TexelKind kind() const { return format_info(format).kind; }
  /// Image `slice` of level `i` (0 <= i < level_count(), 0 <= slice < that level's depth).
  LevelView level(int i, int slice = 0) const {
    const TextureLevel& l = levels[size_t(i)];
    return {l.width, l.height, l.texels.data() + size_t(slice) * size_t(l.width) * size_t(l.height) * 4};
  }
  /// A 2D RGBA8 texture from 8-bit RGBA/RGB data (channels 3 or 4, alpha 1 for RGB), rows
  /// bottom-up: level 0 only.
  static Texture from_unorm8(int w, int h, int channels, const uint8_t* data);
  /// Append the next 2D level from RGBA8 data (rows bottom-up), converted as level 0 is.
  void add_level_unorm8(int w, int h, const uint8_t* rgba8);
};

constexpr int kMaxTextureUnits = 32;

}  // namespace fragcheck::texture
