#include "reference/texture/sampler2d.h"

#include "reference/texture/sampler_detail.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace fragcheck::reference {
namespace {

// ES2 §3.8.2: what an incomplete texture returns to the shader.
constexpr glm::dvec4 kIncompleteTextureColor{0.0, 0.0, 0.0, 1.0};

bool is_power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

// is_mipmapped and within_level_filter are the ones the full sampler uses (sampler_detail.h).
using detail::is_mipmapped;
using detail::within_level_filter;

void check_texel_count(const TextureLevel& level, std::size_t index) {
  if (level.format != Format::kRgba8 || level.depth != 1) {
    throw std::invalid_argument("sample_level0: level " + std::to_string(index) +
                                " is not a single-slice RGBA8 level (use sample_2d)");
  }
  const std::size_t expected =
      static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height) * 4;
  if (level.rgba8.size() != expected) {
    throw std::invalid_argument("sample_level0: level " + std::to_string(index) + " is " +
                                std::to_string(level.width) + "x" + std::to_string(level.height) +
                                " but holds " + std::to_string(level.rgba8.size()) +
                                " bytes of RGBA8");
  }
}

// ES2 §3.7.10 completeness together with the §3.8.2 conditions (a)-(c) under which sampling
// returns (0,0,0,1). Every level is RGBA8 here, so only the sizes can break completeness.
bool is_complete(const Texture2D& texture, const SamplerParams& params) {
  if (texture.levels.empty()) return false;
  const TextureLevel& base = texture.levels[0];
  if (base.width <= 0 || base.height <= 0) return false;
  check_texel_count(base, 0);
  const bool npot = !is_power_of_two(base.width) || !is_power_of_two(base.height);
  if (npot && (params.s != Wrap::kClampToEdge || params.t != Wrap::kClampToEdge ||
               is_mipmapped(params.min))) {
    return false;
  }
  if (!is_mipmapped(params.min)) return true;
  // Levels 1..q must follow the halving sequence down to 1x1, q = floor(log2(max(w, h))).
  int width = base.width, height = base.height;
  std::size_t level = 0;
  while (width > 1 || height > 1) {
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
    ++level;
    if (level >= texture.levels.size()) return false;
    const TextureLevel& next = texture.levels[level];
    if (next.width != width || next.height != height) return false;
    check_texel_count(next, level);
  }
  return true;
}

// MIRRORED_REPEAT per ES2 §3.7.6 on the normalized coordinate: mirror(f) = frac(f) when ⌊f⌋
// is even, 1 - frac(f) when odd; the result is then clamped as for CLAMP_TO_EDGE, which
// wrap_index does on the texel index. ES3's integer form (Table 3.22) gives the same texels
// except at exact texel boundaries inside odd periods, where ⌊⌋ rounds the other way; this
// sampler follows the ES2 text (softpipe and llvmpipe do too).
double mirror(double f) {
  const double whole = std::floor(f);
  const double fraction = f - whole;
  const bool odd = std::fmod(whole, 2.0) != 0.0;
  return odd ? 1.0 - fraction : fraction;
}

double wrap_coordinate(double coordinate, Wrap wrap) {
  return wrap == Wrap::kMirroredRepeat ? mirror(coordinate) : coordinate;
}

// REPEAT and CLAMP_TO_EDGE on the integer texel index (the ES3 Table 3.22 form). For every
// coordinate this picks the same texels and weights as ES2's frac(s) and its clamp of s to
// [1/2N, 1 - 1/2N] (§3.7.6) followed by §3.7.7, but needs no rounded frac(s) * N: for a
// power-of-two N, u = s * N is exact. `index` is ⌊u⌋, ⌊u - 1/2⌋ or that plus one, kept in
// double (fmod is exact) so that huge coordinates cannot overflow an int.
int wrap_index(double index, int size, Wrap wrap) {
  const double n = static_cast<double>(size);
  if (wrap == Wrap::kRepeat) {
    double wrapped = std::fmod(index, n);
    if (wrapped < 0.0) wrapped += n;
    return static_cast<int>(wrapped);
  }
  return static_cast<int>(std::clamp(index, 0.0, n - 1.0));
}

glm::dvec4 texel(const TextureLevel& level, int i, int j) {
  const std::size_t offset = (static_cast<std::size_t>(j) * static_cast<std::size_t>(level.width) +
                              static_cast<std::size_t>(i)) *
                             4;
  // k / 255 in double is the correctly rounded value of the exact fixed-point texel (§2.1.2).
  return glm::dvec4(level.rgba8[offset + 0], level.rgba8[offset + 1], level.rgba8[offset + 2],
                    level.rgba8[offset + 3]) /
         255.0;
}

// ES2 eq. 3.14. Its special case i = w - 1 for s = 1 is what wrap_index's clamp gives for
// CLAMP_TO_EDGE and MIRRORED_REPEAT; under REPEAT, frac(1) = 0 selects texel 0.
glm::dvec4 sample_nearest(const TextureLevel& level, double u, double v, Wrap wrap_s, Wrap wrap_t) {
  const int i = wrap_index(std::floor(u), level.width, wrap_s);
  const int j = wrap_index(std::floor(v), level.height, wrap_t);
  return texel(level, i, j);
}

// ES2 eqs. 3.15-3.16: i0 = ⌊u - 1/2⌋, i1 = i0 + 1, α = frac(u - 1/2), likewise j and β.
glm::dvec4 sample_linear(const TextureLevel& level, double u, double v, Wrap wrap_s, Wrap wrap_t) {
  const double a = u - 0.5;
  const double b = v - 0.5;
  const double i0_unwrapped = std::floor(a);
  const double j0_unwrapped = std::floor(b);
  const double alpha = a - i0_unwrapped;
  const double beta = b - j0_unwrapped;
  const int i0 = wrap_index(i0_unwrapped, level.width, wrap_s);
  const int i1 = wrap_index(i0_unwrapped + 1.0, level.width, wrap_s);
  const int j0 = wrap_index(j0_unwrapped, level.height, wrap_t);
  const int j1 = wrap_index(j0_unwrapped + 1.0, level.height, wrap_t);
  return (1.0 - alpha) * (1.0 - beta) * texel(level, i0, j0) +
         alpha * (1.0 - beta) * texel(level, i1, j0) + (1.0 - alpha) * beta * texel(level, i0, j1) +
         alpha * beta * texel(level, i1, j1);
}

}  // namespace

glm::dvec4 sample_level0(const Texture2D& texture, const SamplerParams& params, glm::dvec2 uv,
                         double lod) {
  if (is_mipmapped(params.mag)) {
    throw std::invalid_argument("sample_level0: the mag filter must be NEAREST or LINEAR");
  }
  if (!is_complete(texture, params)) return kIncompleteTextureColor;

  // ES2 §3.7.8: the magnification threshold c.
  const bool half_threshold =
      params.mag == Filter::kLinear &&
      (params.min == Filter::kNearestMipmapNearest || params.min == Filter::kNearestMipmapLinear);
  const double c = half_threshold ? 0.5 : 0.0;
  const Filter filter = lod <= c ? params.mag : within_level_filter(params.min);

  const TextureLevel& level = texture.levels[0];
  const double u = wrap_coordinate(uv.x, params.s) * static_cast<double>(level.width);
  const double v = wrap_coordinate(uv.y, params.t) * static_cast<double>(level.height);
  // GL leaves non-finite coordinates undefined; NaN keeps that visible instead of picking a
  // texel the engine under test has no reason to pick.
  if (!std::isfinite(u) || !std::isfinite(v)) {
    return glm::dvec4(std::numeric_limits<double>::quiet_NaN());
  }
  return filter == Filter::kNearest ? sample_nearest(level, u, v, params.s, params.t)
                                    : sample_linear(level, u, v, params.s, params.t);
}

}  // namespace fragcheck::reference
