#include "reference/texture/sampler.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "reference/texture/sampler_detail.h"

namespace fragcheck::reference {
namespace detail {

bool is_mipmapped(Filter filter) { return filter != Filter::kNearest && filter != Filter::kLinear; }

Filter within_level_filter(Filter filter) {
  switch (filter) {
    case Filter::kNearest:
    case Filter::kNearestMipmapNearest:
    case Filter::kNearestMipmapLinear:
      return Filter::kNearest;
    case Filter::kLinear:
    case Filter::kLinearMipmapNearest:
    case Filter::kLinearMipmapLinear:
      return Filter::kLinear;
  }
  throw std::invalid_argument("sampler: unknown filter value");
}

int bytes_per_texel(Format format) {
  switch (format) {
    case Format::kRgba8:
    case Format::kSrgb8Alpha8:
      return 4;
    case Format::kRgb8:
      return 3;
    case Format::kLuminanceAlpha8:
      return 2;
    case Format::kLuminance8:
    case Format::kAlpha8:
      return 1;
    case Format::kRgba16f:
    case Format::kRgba32f:
    case Format::kDepth32f:
      return 0;
  }
  throw std::invalid_argument("sampler: unknown format value");
}

int floats_per_texel(Format format) {
  switch (format) {
    case Format::kRgba16f:
    case Format::kRgba32f:
      return 4;
    case Format::kDepth32f:
      return 1;
    default:
      return 0;
  }
}

// Whether v is exactly a binary16 value (IEEE 754-2008: 11 significant bits, exponents down
// to -14, subnormals in steps of 2^-24, largest finite 65504), so that an RGBA16F level holds
// what GL would store and the oracle never samples values a real half texture cannot hold.
bool is_binary16_value(double v) {
  if (v == 0.0) return true;
  if (!std::isfinite(v) || std::abs(v) > 65504.0) return false;
  const int e = std::max(std::ilogb(v), -14);
  const double scaled = std::ldexp(v, 10 - e);
  return scaled == std::floor(scaled);
}

void check_level(const TextureLevel& level, std::size_t index) {
  if (level.width < 0 || level.height < 0 || level.depth < 1) {
    throw std::invalid_argument("sampler: level " + std::to_string(index) +
                                " has a negative size or a depth below 1");
  }
  const std::size_t texels = static_cast<std::size_t>(level.width) *
                             static_cast<std::size_t>(level.height) *
                             static_cast<std::size_t>(level.depth);
  const std::size_t bytes = texels * static_cast<std::size_t>(bytes_per_texel(level.format));
  const std::size_t floats = texels * static_cast<std::size_t>(floats_per_texel(level.format));
  if (level.rgba8.size() != bytes || level.floats.size() != floats) {
    throw std::invalid_argument("sampler: level " + std::to_string(index) + " is " +
                                std::to_string(level.width) + "x" + std::to_string(level.height) +
                                "x" + std::to_string(level.depth) + " but holds " +
                                std::to_string(level.rgba8.size()) + " bytes and " +
                                std::to_string(level.floats.size()) + " floats");
  }
  if (level.format == Format::kRgba16f) {
    for (float f : level.floats) {
      if (!is_binary16_value(static_cast<double>(f))) {
        throw std::invalid_argument("sampler: level " + std::to_string(index) +
                                    " is RGBA16F but holds " + std::to_string(f) +
                                    ", not a binary16 value (round it first)");
      }
    }
  }
}

void check_state(const SamplerState& sampler, Api api) {
  if (is_mipmapped(sampler.mag)) {
    throw std::invalid_argument("sampler: the mag filter must be NEAREST or LINEAR");
  }
  if (api == Api::kGles2) {
    const SamplerState defaults;
    if (sampler.min_lod != defaults.min_lod || sampler.max_lod != defaults.max_lod ||
        sampler.base_level != defaults.base_level || sampler.max_level != defaults.max_level ||
        sampler.compare) {
      throw std::invalid_argument(
          "sampler: ES 2.0 has no min/max LOD, base/max level or depth comparison");
    }
  }
  if (sampler.base_level < 0 || sampler.max_level < 0) {
    throw std::invalid_argument("sampler: negative base or max level (GL's INVALID_VALUE)");
  }
}

int floor_log2(int n) {
  int result = 0;
  while (n > 1) {
    n /= 2;
    ++result;
  }
  return result;
}

int base_level(const SamplerState& sampler, Api api) {
  return api == Api::kGles2 ? 0 : sampler.base_level;
}

bool half_threshold(const SamplerState& sampler, Api api) {
  // ES2 §3.7.8 only; ES3 §3.8.11 magnifies exactly when λ <= 0.
  return api == Api::kGles2 && sampler.mag == Filter::kLinear &&
         (sampler.min == Filter::kNearestMipmapNearest ||
          sampler.min == Filter::kNearestMipmapLinear);
}

bool format_filterable(Format format, const SamplerState& sampler, Api api) {
  // ES3 §3.8.13: RGBA32F is not texture-filterable (table 3.13), nor is a depth texture read
  // without comparison; with such formats only NEAREST / NEAREST_MIPMAP_NEAREST are complete.
  if (api != Api::kGles3) return true;
  const bool unfilterable = format == Format::kRgba32f ||
                            (format == Format::kDepth32f && !sampler.compare);
  if (!unfilterable) return true;
  return sampler.mag == Filter::kNearest &&
         (sampler.min == Filter::kNearest || sampler.min == Filter::kNearestMipmapNearest);
}

double mirror_normalized(double f) {
  const double whole = std::floor(f);
  const double fraction = f - whole;
  const bool odd = std::fmod(whole, 2.0) != 0.0;
  return odd ? 1.0 - fraction : fraction;
}

double pre_wrap(double coordinate, Wrap wrap, Api api) {
  // ES2 §3.7.6 mirrors the normalized coordinate; ES3 mirrors the texel index (wrap_index).
  return api == Api::kGles2 && wrap == Wrap::kMirroredRepeat ? mirror_normalized(coordinate)
                                                             : coordinate;
}

int wrap_index(double index, int size, Wrap wrap, Api api) {
  const double n = static_cast<double>(size);
  // fmod(a, b) = a - b⌊a/b⌋ of ES3 table 3.22, in double so that huge indices stay exact.
  auto positive_mod = [](double a, double b) {
    double m = std::fmod(a, b);
    if (m < 0.0) m += b;
    return m;
  };
  switch (wrap) {
    case Wrap::kRepeat:
      return static_cast<int>(positive_mod(index, n));
    case Wrap::kClampToEdge:
      return static_cast<int>(std::clamp(index, 0.0, n - 1.0));
    case Wrap::kMirroredRepeat: {
      if (api == Api::kGles2) return static_cast<int>(std::clamp(index, 0.0, n - 1.0));
      // ES3 table 3.22: (size - 1) - mirror(fmod(c, 2 size) - size), mirror(a) = a >= 0 ? a :
      // -(1 + a).
      const double a = positive_mod(index, 2.0 * n) - n;
      const double mirrored = a >= 0.0 ? a : -(1.0 + a);
      return static_cast<int>((n - 1.0) - mirrored);
    }
  }
  throw std::invalid_argument("sampler: unknown wrap value");
}

glm::dvec4 fetch(const Lookup& lookup, const TextureLevel& level, int i, int j, int k) {
  const glm::dvec4 value = texel_rgba(level, i, j, k);
  if (!lookup.sampler->compare) return value;
  // ES3 §3.8.16: the comparison replaces each texel's depth before filtering.
  return glm::dvec4(compare_depth(lookup.sampler->compare_func, lookup.dref, value.r), 0.0, 0.0,
                    1.0);
}

glm::dvec4 sample_level_2d(const Lookup& lookup, const TextureLevel& level, Filter filter,
                           glm::dvec2 st, int slice) {
  const SamplerState& sampler = *lookup.sampler;
  const double u = pre_wrap(st.x, sampler.s, lookup.api) * static_cast<double>(level.width);
  const double v = pre_wrap(st.y, sampler.t, lookup.api) * static_cast<double>(level.height);
  if (filter == Filter::kNearest) {
    // ES2 eq. 3.14 / ES3 §3.8.11: i = wrap(⌊u⌋). ES2's special case i = w - 1 at s = 1 is
    // what CLAMP_TO_EDGE's clamp gives; under REPEAT frac(1) = 0 selects texel 0.
    const int i = wrap_index(std::floor(u), level.width, sampler.s, lookup.api);
    const int j = wrap_index(std::floor(v), level.height, sampler.t, lookup.api);
    return fetch(lookup, level, i, j, slice);
  }
  // ES2 eqs. 3.15-3.16, ES3 eqs. 3.21-3.23: i0 = ⌊u - 1/2⌋, i1 = i0 + 1, α = frac(u - 1/2).
  const double a = u - 0.5, b = v - 0.5;
  const double i0u = std::floor(a), j0u = std::floor(b);
  const double alpha = a - i0u, beta = b - j0u;
  const int i0 = wrap_index(i0u, level.width, sampler.s, lookup.api);
  const int i1 = wrap_index(i0u + 1.0, level.width, sampler.s, lookup.api);
  const int j0 = wrap_index(j0u, level.height, sampler.t, lookup.api);
  const int j1 = wrap_index(j0u + 1.0, level.height, sampler.t, lookup.api);
  return (1.0 - alpha) * (1.0 - beta) * fetch(lookup, level, i0, j0, slice) +
         alpha * (1.0 - beta) * fetch(lookup, level, i1, j0, slice) +
         (1.0 - alpha) * beta * fetch(lookup, level, i0, j1, slice) +
         alpha * beta * fetch(lookup, level, i1, j1, slice);
}

int last_level_2d(const std::vector<TextureLevel>& levels, const SamplerState& sampler, Api api) {
  const int base = base_level(sampler, api);
  const TextureLevel& b = levels[static_cast<std::size_t>(base)];
  const int p = base + floor_log2(std::max(b.width, b.height));
  return api == Api::kGles2 ? p : std::min(p, sampler.max_level);
}

bool levels_complete_2d(const std::vector<TextureLevel>& levels, const SamplerState& sampler,
                        Api api) {
  check_state(sampler, api);
  for (std::size_t n = 0; n < levels.size(); ++n) check_level(levels[n], n);
  const int base = base_level(sampler, api);
  if (static_cast<std::size_t>(base) >= levels.size()) return false;
  const TextureLevel& b = levels[static_cast<std::size_t>(base)];
  if (b.width <= 0 || b.height <= 0) return false;
  if (api == Api::kGles2 && b.format == Format::kDepth32f) {
    throw std::invalid_argument("sampler: ES 2.0 has no depth textures");
  }
  if (sampler.compare && b.format != Format::kDepth32f) {
    throw std::invalid_argument("sampler: depth comparison on a non-depth texture (undefined)");
  }
  if (!format_filterable(b.format, sampler, api)) return false;
  if (api == Api::kGles2) {
    // ES2 §3.8.2 (c).
    auto pot = [](int n) { return n > 0 && (n & (n - 1)) == 0; };
    const bool npot = !pot(b.width) || !pot(b.height);
    if (npot && (sampler.s != Wrap::kClampToEdge || sampler.t != Wrap::kClampToEdge ||
                 is_mipmapped(sampler.min))) {
      return false;
    }
  }
  if (!is_mipmapped(sampler.min)) return true;
  // ES2 §3.7.10 / ES3 §3.8.13: levels base..q exist, share the format and halve in size.
  if (api == Api::kGles3 && sampler.base_level > sampler.max_level) return false;
  const int q = last_level_2d(levels, sampler, api);
  int width = b.width, height = b.height;
  for (int level = base + 1; level <= q; ++level) {
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
    if (static_cast<std::size_t>(level) >= levels.size()) return false;
    const TextureLevel& next = levels[static_cast<std::size_t>(level)];
    if (next.width != width || next.height != height || next.depth != b.depth ||
        next.format != b.format) {
      return false;
    }
  }
  return true;
}

}  // namespace detail

using namespace detail;

SamplerState to_sampler_state(const SamplerParams& params) {
  SamplerState state;
  state.min = params.min;
  state.mag = params.mag;
  state.s = params.s;
  state.t = params.t;
  return state;
}

LevelSelection select_levels(const SamplerState& sampler, Api api, int level_base, int q,
                             double lambda) {
  LevelSelection selection;
  const double c = half_threshold(sampler, api) ? 0.5 : 0.0;
  selection.magnified = lambda <= c;
  selection.d1 = selection.d2 = level_base;
  if (selection.magnified || !is_mipmapped(sampler.min)) return selection;
  const double level = static_cast<double>(level_base) + lambda;
  const double last = static_cast<double>(q);
  if (sampler.min == Filter::kNearestMipmapNearest || sampler.min == Filter::kLinearMipmapNearest) {
    int d = level_base;
    if (lambda <= 0.5) {
      d = level_base;
    } else if (level <= last + 0.5) {
      d = static_cast<int>(std::ceil(level + 0.5)) - 1;
    } else {
      d = q;
    }
    selection.d1 = selection.d2 = d;
    return selection;
  }
  if (level >= last) {
    selection.d1 = selection.d2 = q;
    return selection;
  }
  selection.d1 = static_cast<int>(std::floor(level));
  selection.d2 = selection.d1 + 1;
  selection.blend = lambda - std::floor(lambda);
  return selection;
}

bool is_complete_2d(const Texture2D& texture, const SamplerState& sampler, Api api) {
  return levels_complete_2d(texture.levels, sampler, api);
}

double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

glm::dvec4 texel_rgba(const TextureLevel& level, int i, int j, int k) {
  if (i < 0 || i >= level.width || j < 0 || j >= level.height || k < 0 || k >= level.depth) {
    throw std::out_of_range("texel_rgba: texel outside the level");
  }
  const std::size_t index =
      (static_cast<std::size_t>(k) * static_cast<std::size_t>(level.height) +
       static_cast<std::size_t>(j)) *
          static_cast<std::size_t>(level.width) +
      static_cast<std::size_t>(i);
  const int bytes = bytes_per_texel(level.format);
  // k / 255 in double is the correctly rounded value of the exact normalized texel (ES2 §2.1.2).
  auto byte = [&](int channel) {
    return static_cast<double>(level.rgba8[index * static_cast<std::size_t>(bytes) +
                                           static_cast<std::size_t>(channel)]) /
           255.0;
  };
  auto flt = [&](int channel, int count) {
    return static_cast<double>(
        level.floats[index * static_cast<std::size_t>(count) + static_cast<std::size_t>(channel)]);
  };
  switch (level.format) {
    case Format::kRgba8:
      return glm::dvec4(byte(0), byte(1), byte(2), byte(3));
    case Format::kRgb8:
      return glm::dvec4(byte(0), byte(1), byte(2), 1.0);
    case Format::kLuminance8:
      return glm::dvec4(byte(0), byte(0), byte(0), 1.0);
    case Format::kLuminanceAlpha8:
      return glm::dvec4(byte(0), byte(0), byte(0), byte(1));
    case Format::kAlpha8:
      return glm::dvec4(0.0, 0.0, 0.0, byte(0));
    case Format::kSrgb8Alpha8:
      return glm::dvec4(srgb_to_linear(byte(0)), srgb_to_linear(byte(1)), srgb_to_linear(byte(2)),
                        byte(3));
    case Format::kRgba16f:
    case Format::kRgba32f:
      return glm::dvec4(flt(0, 4), flt(1, 4), flt(2, 4), flt(3, 4));
    case Format::kDepth32f:
      return glm::dvec4(flt(0, 1), 0.0, 0.0, 1.0);
  }
  throw std::invalid_argument("sampler: unknown format value");
}

double lambda_base_2d(const Texture2D& texture, const SamplerState& sampler, Api api,
                      glm::dvec2 dx, glm::dvec2 dy) {
  const int base = base_level(sampler, api);
  if (static_cast<std::size_t>(base) >= texture.levels.size()) {
    throw std::invalid_argument("lambda_base_2d: the texture has no level_base");
  }
  const TextureLevel& level = texture.levels[static_cast<std::size_t>(base)];
  const double w = static_cast<double>(level.width), h = static_cast<double>(level.height);
  const double dudx = dx.x * w, dvdx = dx.y * h, dudy = dy.x * w, dvdy = dy.y * h;
  const double rho = std::max(std::sqrt(dudx * dudx + dvdx * dvdx),
                              std::sqrt(dudy * dudy + dvdy * dvdy));
  return std::log2(rho);
}

double final_lambda(double lambda_base, double bias, const SamplerState& sampler, Api api,
                    double max_lod_bias) {
  if (api == Api::kGles2) return lambda_base + bias;
  const double lambda = lambda_base + std::clamp(bias, -max_lod_bias, max_lod_bias);
  return std::clamp(lambda, sampler.min_lod, sampler.max_lod);
}

glm::dvec4 sample_2d(const Texture2D& texture, const SamplerState& sampler, Api api,
                     glm::dvec2 st, double lambda, double dref) {
  if (!is_complete_2d(texture, sampler, api)) return kIncompleteTextureColor;
  if (!std::isfinite(st.x) || !std::isfinite(st.y) || std::isnan(lambda)) return kUndefinedColor;
  const Lookup lookup{api, &sampler, dref};
  const int base = base_level(sampler, api);
  const int q = is_mipmapped(sampler.min) ? last_level_2d(texture.levels, sampler, api) : base;
  const LevelSelection selection = select_levels(sampler, api, base, q, lambda);
  const Filter filter = selection.magnified ? sampler.mag : within_level_filter(sampler.min);
  const glm::dvec4 first = sample_level_2d(
      lookup, texture.levels[static_cast<std::size_t>(selection.d1)], filter, st, 0);
  if (selection.blend == 0.0) return first;
  const glm::dvec4 second = sample_level_2d(
      lookup, texture.levels[static_cast<std::size_t>(selection.d2)], filter, st, 0);
  // ES2 eq. 3.19 / ES3 eq. 3.27: τ = [1 - frac(λ)] τ1 + frac(λ) τ2.
  return (1.0 - selection.blend) * first + selection.blend * second;
}

glm::dvec4 sample_2d_grad(const Texture2D& texture, const SamplerState& sampler, Api api,
                          glm::dvec2 st, glm::dvec2 dx, glm::dvec2 dy, double bias, double dref) {
  if (!is_complete_2d(texture, sampler, api)) return kIncompleteTextureColor;
  const double lambda =
      final_lambda(lambda_base_2d(texture, sampler, api, dx, dy), bias, sampler, api);
  return sample_2d(texture, sampler, api, st, lambda, dref);
}

double compare_depth(CompareFunc func, double dref, double texel_depth) {
  bool pass = false;
  switch (func) {
    case CompareFunc::kLequal: pass = dref <= texel_depth; break;
    case CompareFunc::kGequal: pass = dref >= texel_depth; break;
    case CompareFunc::kLess: pass = dref < texel_depth; break;
    case CompareFunc::kGreater: pass = dref > texel_depth; break;
    case CompareFunc::kEqual: pass = dref == texel_depth; break;
    case CompareFunc::kNotequal: pass = dref != texel_depth; break;
    case CompareFunc::kAlways: pass = true; break;
    case CompareFunc::kNever: pass = false; break;
  }
  return pass ? 1.0 : 0.0;
}

}  // namespace fragcheck::reference
