// Textures and sampler state as the interpreter samples them. Texels are stored as float RGBA
// (UNORM8 sources converted exactly to k/255), row 0 at t = 0 as in GL.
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
};

/// Largest texture side accepted from any input (scene, piglit command, image file).
constexpr int kMaxTextureSize = 4096;  // 4096^2 float RGBA texels = 256 MiB

struct Texture2D {
  int width = 0, height = 0;
  std::vector<float> texels;  // width*height*4, row-major, row 0 = t near 0
  SamplerState sampler;

  const float* texel(int x, int y) const { return &texels[(size_t(y) * width + x) * 4]; }
  /// Build from 8-bit RGBA/RGB data (channels 3 or 4, alpha 1 for RGB), rows bottom-up.
  static Texture2D from_unorm8(int w, int h, int channels, const uint8_t* data);
};

constexpr int kMaxTextureUnits = 32;

}  // namespace fragcheck::interp
