#include "reference/texture/sampler_3d.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "reference/texture/sampler_detail.h"

namespace fragcheck::reference {
namespace {

using namespace detail;

void require_es3(Api api) {
  if (api != Api::kGles3) {
    throw std::invalid_argument("sampler: ES 2.0 has no 2D array or 3D textures");
  }
}

int last_level_3d(const std::vector<TextureLevel>& levels, const SamplerState& sampler) {
  const TextureLevel& b = levels[static_cast<std::size_t>(sampler.base_level)];
  const int p = sampler.base_level + floor_log2(std::max({b.width, b.height, b.depth}));
  return std::min(p, sampler.max_level);
}

glm::dvec4 sample_level_3d(const Lookup& lookup, const TextureLevel& level, Filter filter,
                           glm::dvec3 str) {
  const SamplerState& sampler = *lookup.sampler;
  const double u = str.x * level.width, v = str.y * level.height, w = str.z * level.depth;
  if (filter == Filter::kNearest) {
    return fetch(lookup, level, wrap_index(std::floor(u), level.width, sampler.s, lookup.api),
                 wrap_index(std::floor(v), level.height, sampler.t, lookup.api),
                 wrap_index(std::floor(w), level.depth, sampler.r, lookup.api));
  }
  const double a = u - 0.5, b = v - 0.5, c = w - 0.5;
  const double i0 = std::floor(a), j0 = std::floor(b), k0 = std::floor(c);
  const double weight[3] = {a - i0, b - j0, c - k0};  // α, β, γ
  glm::dvec4 sum(0.0);
  for (int dk = 0; dk < 2; ++dk) {
    for (int dj = 0; dj < 2; ++dj) {
      for (int di = 0; di < 2; ++di) {
        const double factor = (di ? weight[0] : 1.0 - weight[0]) *
                              (dj ? weight[1] : 1.0 - weight[1]) *
                              (dk ? weight[2] : 1.0 - weight[2]);
        sum += factor * fetch(lookup, level, wrap_index(i0 + di, level.width, sampler.s, lookup.api),
                              wrap_index(j0 + dj, level.height, sampler.t, lookup.api),
                              wrap_index(k0 + dk, level.depth, sampler.r, lookup.api));
      }
    }
  }
  return sum;
}

}  // namespace

int select_array_layer(double r, int layers) {
  return static_cast<int>(std::clamp(std::floor(r + 0.5), 0.0, static_cast<double>(layers) - 1.0));
}

bool is_complete_2d_array(const Texture2DArray& texture, const SamplerState& sampler, Api api) {
  require_es3(api);
  // levels_complete_2d also requires the same layer count on every level of the chain.
  return levels_complete_2d(texture.levels, sampler, api);
}

bool is_complete_3d(const Texture3D& texture, const SamplerState& sampler, Api api) {
  require_es3(api);
  check_state(sampler, api);
  for (std::size_t n = 0; n < texture.levels.size(); ++n) check_level(texture.levels[n], n);
  const std::size_t base = static_cast<std::size_t>(sampler.base_level);
  if (base >= texture.levels.size()) return false;
  const TextureLevel& b = texture.levels[base];
  if (b.width <= 0 || b.height <= 0) return false;
  if (sampler.compare) throw std::invalid_argument("sampler: 3D textures have no depth formats");
  if (!format_filterable(b.format, sampler, api)) return false;
  if (!is_mipmapped(sampler.min)) return true;
  if (sampler.base_level > sampler.max_level) return false;
  int width = b.width, height = b.height, depth = b.depth;
  for (int level = sampler.base_level + 1; level <= last_level_3d(texture.levels, sampler);
       ++level) {
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
    depth = std::max(1, depth / 2);
    if (static_cast<std::size_t>(level) >= texture.levels.size()) return false;
    const TextureLevel& next = texture.levels[static_cast<std::size_t>(level)];
    if (next.width != width || next.height != height || next.depth != depth ||
        next.format != b.format) {
      return false;
    }
  }
  return true;
}

glm::dvec4 sample_2d_array(const Texture2DArray& texture, const SamplerState& sampler, Api api,
                           glm::dvec3 str, double lambda, double dref) {
  if (!is_complete_2d_array(texture, sampler, api)) return kIncompleteTextureColor;
  if (!std::isfinite(str.x) || !std::isfinite(str.y) || !std::isfinite(str.z) ||
      std::isnan(lambda)) {
    return kUndefinedColor;
  }
  const Lookup lookup{api, &sampler, dref};
  const int base = sampler.base_level;
  const int layer = select_array_layer(str.z, texture.levels[static_cast<std::size_t>(base)].depth);
  const int q = is_mipmapped(sampler.min) ? last_level_2d(texture.levels, sampler, api) : base;
  const LevelSelection selection = select_levels(sampler, api, base, q, lambda);
  const Filter filter = selection.magnified ? sampler.mag : within_level_filter(sampler.min);
  const glm::dvec2 st(str.x, str.y);
  const glm::dvec4 first = sample_level_2d(
      lookup, texture.levels[static_cast<std::size_t>(selection.d1)], filter, st, layer);
  if (selection.blend == 0.0) return first;
  const glm::dvec4 second = sample_level_2d(
      lookup, texture.levels[static_cast<std::size_t>(selection.d2)], filter, st, layer);
  return (1.0 - selection.blend) * first + selection.blend * second;
}

double lambda_base_3d(const Texture3D& texture, const SamplerState& sampler, Api api,
                      glm::dvec3 dx, glm::dvec3 dy) {
  require_es3(api);
  if (static_cast<std::size_t>(sampler.base_level) >= texture.levels.size()) {
    throw std::invalid_argument("lambda_base_3d: the texture has no level_base");
  }
  const TextureLevel& b = texture.levels[static_cast<std::size_t>(sampler.base_level)];
  const glm::dvec3 size(b.width, b.height, b.depth);
  const glm::dvec3 x = dx * size, y = dy * size;
  return std::log2(std::max(std::sqrt(x.x * x.x + x.y * x.y + x.z * x.z),
                            std::sqrt(y.x * y.x + y.y * y.y + y.z * y.z)));
}

glm::dvec4 sample_3d(const Texture3D& texture, const SamplerState& sampler, Api api,
                     glm::dvec3 str, double lambda) {
  if (!is_complete_3d(texture, sampler, api)) return kIncompleteTextureColor;
  if (!std::isfinite(str.x) || !std::isfinite(str.y) || !std::isfinite(str.z) ||
      std::isnan(lambda)) {
    return kUndefinedColor;
  }
  const Lookup lookup{api, &sampler, 0.0};
  const int base = sampler.base_level;
  const int q = is_mipmapped(sampler.min) ? last_level_3d(texture.levels, sampler) : base;
  const LevelSelection selection = select_levels(sampler, api, base, q, lambda);
  const Filter filter = selection.magnified ? sampler.mag : within_level_filter(sampler.min);
  const glm::dvec4 first =
      sample_level_3d(lookup, texture.levels[static_cast<std::size_t>(selection.d1)], filter, str);
  if (selection.blend == 0.0) return first;
  const glm::dvec4 second =
      sample_level_3d(lookup, texture.levels[static_cast<std::size_t>(selection.d2)], filter, str);
  return (1.0 - selection.blend) * first + selection.blend * second;
}

}  // namespace fragcheck::reference
