#include "reference/texture/sampler_cube.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "reference/texture/sampler_detail.h"

namespace fragcheck::reference {
namespace {

using namespace detail;

// Table 3.21 as linear maps: (sc, tc, m) of a vector v for a face, where m is the major-axis
// component with the face's sign, so m = |ma| for a direction on that face. Being linear, the
// same map gives the derivatives of sc, tc and |ma|.
glm::dvec3 face_axes(CubeFace face, glm::dvec3 v) {
  switch (face) {
    case CubeFace::kPositiveX: return {-v.z, -v.y, v.x};
    case CubeFace::kNegativeX: return {v.z, -v.y, -v.x};
    case CubeFace::kPositiveY: return {v.x, v.z, v.y};
    case CubeFace::kNegativeY: return {v.x, -v.z, -v.y};
    case CubeFace::kPositiveZ: return {v.x, -v.y, v.z};
    case CubeFace::kNegativeZ: return {-v.x, -v.y, -v.z};
  }
  throw std::invalid_argument("cube: unknown face value");
}

// The inverse of face_axes with |ma| = 1: the direction through (sc, tc) of a face.
glm::dvec3 face_direction(CubeFace face, double sc, double tc) {
  switch (face) {
    case CubeFace::kPositiveX: return {1.0, -tc, -sc};
    case CubeFace::kNegativeX: return {-1.0, -tc, sc};
    case CubeFace::kPositiveY: return {sc, 1.0, tc};
    case CubeFace::kNegativeY: return {sc, -1.0, -tc};
    case CubeFace::kPositiveZ: return {sc, -tc, 1.0};
    case CubeFace::kNegativeZ: return {-sc, -tc, -1.0};
  }
  throw std::invalid_argument("cube: unknown face value");
}

const TextureLevel& face_level(const TextureCube& texture, CubeFace face, int level) {
  return texture.faces[static_cast<std::size_t>(face)][static_cast<std::size_t>(level)];
}

int clamp_index(double index, int size) {
  return static_cast<int>(std::clamp(index, 0.0, static_cast<double>(size) - 1.0));
}

// ES3 seamless filtering: texel (i, j) of `face`, where at most one of i, j lies one texel
// outside the face; such a texel comes from the adjacent face across that edge.
glm::dvec4 seamless_texel(const Lookup& lookup, const TextureCube& texture, CubeFace face,
                          int level, int i, int j) {
  const TextureLevel& here = face_level(texture, face, level);
  const int n = here.width;
  if (i >= 0 && i < n && j >= 0 && j < n) return fetch(lookup, here, i, j, 0);
  const double sc = 2.0 * (i + 0.5) / n - 1.0;
  const double tc = 2.0 * (j + 0.5) / n - 1.0;
  const CubeFaceCoord other = select_cube_face(face_direction(face, sc, tc));
  const TextureLevel& there = face_level(texture, other.face, level);
  return fetch(lookup, there, clamp_index(std::floor(other.s * n), n),
               clamp_index(std::floor(other.t * n), n), 0);
}

glm::dvec4 sample_face_level(const Lookup& lookup, const TextureCube& texture, CubeFace face,
                             int level, Filter filter, double s, double t) {
  const TextureLevel& here = face_level(texture, face, level);
  if (lookup.api == Api::kGles2) {
    // ES2 §3.7.5: the face is then sampled as a 2D texture, wraps included.
    return sample_level_2d(lookup, here, filter, glm::dvec2(s, t), 0);
  }
  const int n = here.width;
  const double u = s * n, v = t * n;
  if (filter == Filter::kNearest) {
    return fetch(lookup, here, clamp_index(std::floor(u), n), clamp_index(std::floor(v), n), 0);
  }
  const double a = u - 0.5, b = v - 0.5;
  const double i0u = std::floor(a), j0u = std::floor(b);
  const double alpha = a - i0u, beta = b - j0u;
  const int i[2] = {static_cast<int>(i0u), static_cast<int>(i0u) + 1};
  const int j[2] = {static_cast<int>(j0u), static_cast<int>(j0u) + 1};
  auto outside = [n](int k) { return k < 0 || k >= n; };
  glm::dvec4 texels[2][2];
  int corner_x = -1, corner_y = -1;
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 2; ++x) {
      if (outside(i[x]) && outside(j[y])) {
        corner_x = x;
        corner_y = y;
        continue;
      }
      texels[y][x] = seamless_texel(lookup, texture, face, level, i[x], j[y]);
    }
  }
  if (corner_x >= 0) {
    // The recommended corner texel: the average of the three texels that exist.
    texels[corner_y][corner_x] = (texels[corner_y][1 - corner_x] + texels[1 - corner_y][corner_x] +
                                  texels[1 - corner_y][1 - corner_x]) /
                                 3.0;
  }
  return (1.0 - alpha) * (1.0 - beta) * texels[0][0] + alpha * (1.0 - beta) * texels[0][1] +
         (1.0 - alpha) * beta * texels[1][0] + alpha * beta * texels[1][1];
}

}  // namespace

CubeFaceCoord select_cube_face(glm::dvec3 d) {
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  if (ax == 0.0 && ay == 0.0 && az == 0.0) {
    throw std::invalid_argument("select_cube_face: zero direction");
  }
  CubeFace face;
  if (ax >= ay && ax >= az) {
    face = d.x >= 0.0 ? CubeFace::kPositiveX : CubeFace::kNegativeX;
  } else if (ay >= az) {
    face = d.y >= 0.0 ? CubeFace::kPositiveY : CubeFace::kNegativeY;
  } else {
    face = d.z >= 0.0 ? CubeFace::kPositiveZ : CubeFace::kNegativeZ;
  }
  const glm::dvec3 axes = face_axes(face, d);
  return CubeFaceCoord{face, 0.5 * (axes.x / axes.z + 1.0), 0.5 * (axes.y / axes.z + 1.0)};
}

bool is_complete_cube(const TextureCube& texture, const SamplerState& sampler, Api api) {
  const int base = base_level(sampler, api);
  const std::vector<TextureLevel>& first = texture.faces[0];
  for (const std::vector<TextureLevel>& levels : texture.faces) {
    if (!levels_complete_2d(levels, sampler, api)) return false;
    // Cube complete: square level_base images, identical across the faces.
    const TextureLevel& b = levels[static_cast<std::size_t>(base)];
    const TextureLevel& b0 = first[static_cast<std::size_t>(base)];
    if (b.width != b.height || b.width != b0.width || b.format != b0.format || b.depth != 1) {
      return false;
    }
  }
  return true;
}

double lambda_base_cube(const TextureCube& texture, const SamplerState& sampler, Api api,
                        glm::dvec3 direction, glm::dvec3 ddx, glm::dvec3 ddy) {
  const CubeFace face = select_cube_face(direction).face;
  const int base = base_level(sampler, api);
  const std::vector<TextureLevel>& levels = texture.faces[static_cast<std::size_t>(face)];
  if (static_cast<std::size_t>(base) >= levels.size()) {
    throw std::invalid_argument("lambda_base_cube: the face has no level_base");
  }
  const double n = static_cast<double>(levels[static_cast<std::size_t>(base)].width);
  const glm::dvec3 p = face_axes(face, direction);
  // s = ½(sc/m + 1): ∂s/∂x = ½(∂sc/∂x · m - sc · ∂m/∂x) / m², likewise t.
  auto texel_gradient = [&](glm::dvec3 d) {
    const glm::dvec3 q = face_axes(face, d);
    const double ds = 0.5 * (q.x * p.z - p.x * q.z) / (p.z * p.z);
    const double dt = 0.5 * (q.y * p.z - p.y * q.z) / (p.z * p.z);
    return std::sqrt((ds * n) * (ds * n) + (dt * n) * (dt * n));
  };
  return std::log2(std::max(texel_gradient(ddx), texel_gradient(ddy)));
}

glm::dvec4 sample_cube(const TextureCube& texture, const SamplerState& sampler, Api api,
                       glm::dvec3 direction, double lambda, double dref) {
  if (!is_complete_cube(texture, sampler, api)) return kIncompleteTextureColor;
  if (!std::isfinite(direction.x) || !std::isfinite(direction.y) || !std::isfinite(direction.z) ||
      std::isnan(lambda) || direction == glm::dvec3(0.0)) {
    return kUndefinedColor;
  }
  const Lookup lookup{api, &sampler, dref};
  const CubeFaceCoord coord = select_cube_face(direction);
  const std::vector<TextureLevel>& levels = texture.faces[static_cast<std::size_t>(coord.face)];
  const int base = base_level(sampler, api);
  const int q = is_mipmapped(sampler.min) ? last_level_2d(levels, sampler, api) : base;
  const LevelSelection selection = select_levels(sampler, api, base, q, lambda);
  const Filter filter = selection.magnified ? sampler.mag : within_level_filter(sampler.min);
  const glm::dvec4 first =
      sample_face_level(lookup, texture, coord.face, selection.d1, filter, coord.s, coord.t);
  if (selection.blend == 0.0) return first;
  const glm::dvec4 second =
      sample_face_level(lookup, texture, coord.face, selection.d2, filter, coord.s, coord.t);
  return (1.0 - selection.blend) * first + selection.blend * second;
}

}  // namespace fragcheck::reference
