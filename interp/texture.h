// Textures and sampler state as the interpreter samples them. Texels are stored as float RGBA
// (UNORM8 sources converted exactly to k/255), row 0 at t = 0 as in GL. A texture is a mip
// chain: level 0 in Texture2D's own width/height/texels (so code that only knows level 0 stays
// as it was) and levels 1..n in `mips`, given explicitly (texture_mipmap.h builds them the way
// Mesa's glGenerateMipmap does).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fragcheck::interp {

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

/// One mip level of a texture: its own size and texels (float RGBA, row 0 = t near 0).
struct TextureLevel {
  int width = 0, height = 0;
  std::vector<float> texels;  // width*height*4
};

/// A level as the sampler reads it, whichever storage it comes from.
struct LevelView {
  int width = 0, height = 0;
  const float* texels = nullptr;
  const float* texel(int x, int y) const { return texels + (size_t(y) * width + x) * 4; }
};

struct Texture2D {
  int width = 0, height = 0;  // level 0
  std::vector<float> texels;  // level 0: width*height*4, row-major, row 0 = t near 0
  std::vector<TextureLevel> mips;  // levels 1, 2, ... in order; empty = level 0 only
  SamplerState sampler;

  const float* texel(int x, int y) const { return &texels[(size_t(y) * width + x) * 4]; }
  int level_count() const { return 1 + int(mips.size()); }
  /// Level `i` (0 <= i < level_count()).
  LevelView level(int i) const {
    if (i == 0) return {width, height, texels.data()};
    const TextureLevel& l = mips[size_t(i - 1)];
    return {l.width, l.height, l.texels.data()};
  }
  /// Build from 8-bit RGBA/RGB data (channels 3 or 4, alpha 1 for RGB), rows bottom-up.
  static Texture2D from_unorm8(int w, int h, int channels, const uint8_t* data);
  /// Append the next level from RGBA8 data (rows bottom-up), converted as level 0 is.
  void add_level_unorm8(int w, int h, const uint8_t* rgba8);
};

constexpr int kMaxTextureUnits = 32;

}  // namespace fragcheck::interp
