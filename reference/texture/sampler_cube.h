// Cube maps for the exact sampler (reference/texture/sampler.h): face selection (ES 2.0.25
// §3.7.5 table 3.21 and ES 3.0.6 §3.8.10 table 3.21 are the same table), per-face filtering,
// LOD from direction derivatives, and the ES3 seamless edges.
//
// Rules chosen where the specs leave a choice or differ:
// - Major axis ties (the spec lets the implementation choose): x beats y beats z, and a zero
//   (or -0) major coordinate counts as positive, as dEQP's selectCubeFace does.
// - ES2: the selected face is sampled as a 2D texture with the sampler's s/t wraps (ES2
//   §3.7.5 + §3.7.6); with CLAMP_TO_EDGE (what ES2 cube maps use in practice, and what dEQP
//   sets) that is per-face clamping, no texel from another face is ever read.
// - ES3 (§3.8.10 "seamless" cube filtering, always on in ES3): the wraps are ignored; NEAREST
//   clamps to the face; a LINEAR texel outside the face is read from the adjacent face (found
//   by turning the texel centre back into a direction and selecting again), and a texel outside
//   the face in both i and j (a cube corner) is the average of the three other texels of the
//   2x2 footprint, the method the spec recommends.
// - LOD: ρ is computed on the selected face from ∂s/∂x etc. of that face's s, t (quotient rule
//   on sc/|ma|, tc/|ma|), i.e. the exact 2D formula on face coordinates (ES3 §3.8.10.1 computes
//   λ from the s, t that face selection produces).
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <vector>

#include "reference/texture/sampler.h"

namespace fragcheck::reference {

/// GL's face order (TEXTURE_CUBE_MAP_POSITIVE_X + n).
enum class CubeFace { kPositiveX, kNegativeX, kPositiveY, kNegativeY, kPositiveZ, kNegativeZ };

/// faces[f] holds face f's levels, level 0 first.
struct TextureCube {
  std::array<std::vector<TextureLevel>, 6> faces;
};

/// The result of table 3.21: the face, and s = ½(sc/|ma| + 1), t = ½(tc/|ma| + 1).
struct CubeFaceCoord {
  CubeFace face = CubeFace::kPositiveX;
  double s = 0.0, t = 0.0;
};

/// Table 3.21 for direction (rx, ry, rz). Throws std::invalid_argument for (0,0,0).
CubeFaceCoord select_cube_face(glm::dvec3 direction);

/// ES2 §3.8.2 (d)/(e), ES3 §3.8.13: cube complete (six square level-0 / level_base faces of the
/// same size and format) and, for mipmapped min filters, every face mipmap complete.
bool is_complete_cube(const TextureCube& texture, const SamplerState& sampler, Api api);

/// λ_base on the face selected by `direction`, from the direction's screen derivatives.
double lambda_base_cube(const TextureCube& texture, const SamplerState& sampler, Api api,
                        glm::dvec3 direction, glm::dvec3 ddx, glm::dvec3 ddy);

/// Samples the cube map in `direction` with the final λ (sample_2d's conventions: incomplete
/// -> (0,0,0,1), non-finite -> NaN, shadow comparison per texel when sampler.compare).
glm::dvec4 sample_cube(const TextureCube& texture, const SamplerState& sampler, Api api,
                       glm::dvec3 direction, double lambda, double dref = 0.0);

}  // namespace fragcheck::reference
