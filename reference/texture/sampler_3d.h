// 2D array and 3D textures for the exact sampler (reference/texture/sampler.h), ES 3.0.6 only
// (ES 2.0 has neither: both throw std::invalid_argument under Api::kGles2).
// - 2D arrays (§3.8.10): the layer is l = clamp(⌊r + 1/2⌋, 0, layers - 1) (round half up, as
//   the spec writes it), then the layer is sampled as a 2D texture; λ uses s, t only; every
//   level keeps all layers (TextureLevel::depth = layer count on every level).
// - 3D (§3.8.10-3.8.11): w = r * depth joins u, v: NEAREST k = wrap_r(⌊w⌋), LINEAR blends the
//   eight texels around (u - 1/2, v - 1/2, w - 1/2) with weights α, β, γ (eq. 3.23), ρ adds the
//   ∂w terms (eq. 3.20), and the mip chain halves all three sizes.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "reference/texture/sampler.h"

namespace fragcheck::reference {

/// Levels of a 2D array texture; TextureLevel::depth is the layer count.
struct Texture2DArray {
  std::vector<TextureLevel> levels;
};

/// Levels of a 3D texture; TextureLevel::depth is the level's depth.
struct Texture3D {
  std::vector<TextureLevel> levels;
};

/// ES3 §3.8.10: l = clamp(⌊r + 1/2⌋, 0, layers - 1).
int select_array_layer(double r, int layers);

bool is_complete_2d_array(const Texture2DArray& texture, const SamplerState& sampler, Api api);
bool is_complete_3d(const Texture3D& texture, const SamplerState& sampler, Api api);

/// (s, t) normalized, r the unnormalized layer coordinate; λ final (sample_2d's conventions).
glm::dvec4 sample_2d_array(const Texture2DArray& texture, const SamplerState& sampler, Api api,
                           glm::dvec3 str, double lambda, double dref = 0.0);

/// λ_base of a 3D lookup: ρ = max over x, y of sqrt(∂u² + ∂v² + ∂w²) on level_base's size.
double lambda_base_3d(const Texture3D& texture, const SamplerState& sampler, Api api,
                      glm::dvec3 dx, glm::dvec3 dy);

/// (s, t, r) normalized, wraps s, t, r; λ final.
glm::dvec4 sample_3d(const Texture3D& texture, const SamplerState& sampler, Api api,
                     glm::dvec3 str, double lambda);

}  // namespace fragcheck::reference
