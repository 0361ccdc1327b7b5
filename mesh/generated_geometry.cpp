#include "mesh/generated_geometry.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>

namespace fragcheck::mesh {
namespace {

constexpr double kPi = std::numbers::pi;

struct VertexSample {
  glm::dvec3 position;
  glm::dvec3 normal;
  glm::dvec2 texcoord;
};

enum class PoleRows { kNone, kCollapsed };

bool fail(std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return false;
}

// Shortest round-trip text, so that 0.1f reads back as 0.1 rather than its double expansion.
template <typename Real>
std::string number_text(Real x) {
  std::array<char, 64> buffer{};
  auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return ec == std::errc() ? std::string(buffer.data(), end) : std::string("?");
}

bool check_extent(const char* function, const char* what, float value, std::string* error) {
  if (std::isfinite(value) && value > 0) return true;
  return fail(error, std::string(function) + ": " + what + " must be finite and > 0 (got " +
                         number_text(value) + ")");
}

bool check_count(const char* function, const char* what, int value, int minimum,
                 std::string* error) {
  if (value >= minimum && value <= kMaxSegments) return true;
  return fail(error, std::string(function) + ": " + what + " must be in [" +
                         std::to_string(minimum) + ", " + std::to_string(kMaxSegments) + "] (got " +
                         std::to_string(value) + ")");
}

bool check_grid_size(const char* function, int nu, int nv, std::string* error) {
  const uint64_t vertices = (uint64_t(nu) + 1) * (uint64_t(nv) + 1);
  if (vertices <= kMaxMeshVertices) return true;
  return fail(error, std::string(function) + ": " + std::to_string(vertices) +
                         " vertices exceed the limit of " + std::to_string(kMaxMeshVertices));
}

void push_vertex(Mesh& mesh, const VertexSample& s) {
  mesh.positions.insert(mesh.positions.end(),
                        {static_cast<float>(s.position.x), static_cast<float>(s.position.y),
                         static_cast<float>(s.position.z)});
  mesh.normals.insert(mesh.normals.end(),
                      {static_cast<float>(s.normal.x), static_cast<float>(s.normal.y),
                       static_cast<float>(s.normal.z)});
  mesh.texcoords.insert(mesh.texcoords.end(),
                        {static_cast<float>(s.texcoord.x), static_cast<float>(s.texcoord.y)});
}

// Samples the surface on the (nu + 1) x (nv + 1) grid and stitches the cells; with collapsed
// pole rows the first row (j = 0) and the last (j = nv) are single points, so the triangle
// of each end cell that has two vertices there is a zero-area sliver and is left out.
template <typename Sample>
Mesh build_grid(int nu, int nv, PoleRows poles, Sample sample) {
  Mesh mesh;
  const size_t vertices = (size_t(nu) + 1) * (size_t(nv) + 1);
  mesh.positions.reserve(3 * vertices);
  mesh.normals.reserve(3 * vertices);
  mesh.texcoords.reserve(2 * vertices);
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) push_vertex(mesh, sample(i, j));
  }
  mesh.indices.reserve(6 * size_t(nu) * size_t(nv));
  const auto index = [nu](int i, int j) { return uint32_t(j) * uint32_t(nu + 1) + uint32_t(i); };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                     d = index(i, j + 1);
      const bool collapsed = poles == PoleRows::kCollapsed;
      if (!(collapsed && j == 0)) mesh.indices.insert(mesh.indices.end(), {a, b, c});
      if (!(collapsed && j == nv - 1)) mesh.indices.insert(mesh.indices.end(), {a, c, d});
    }
  }
  return mesh;
}

// 2 pi k / n, except that the seam k = n uses angle 0: sin(2 pi) in double is -2.4e-16, and
// the duplicated seam vertices must coincide bit for bit with their k = 0 twins so that
// welding (compute_smooth_normals) and watertightness checks see one point.
double turn_angle(int k, int n) { return k == n ? 0.0 : 2.0 * kPi * (double(k) / n); }

Mesh plane_mesh(double size_x, double size_y, int n) {
  return build_grid(n, n, PoleRows::kNone, [=](int i, int j) {
    const double x = (double(i) / n - 0.5) * size_x;
    const double y = (double(j) / n - 0.5) * size_y;
    return VertexSample{{x, y, 0.0}, {0.0, 0.0, 1.0}, {x / size_x + 0.5, y / size_y + 0.5}};
  });
}

}  // namespace

Mesh make_fullscreen_quad() { return plane_mesh(2.0, 2.0, 1); }

bool make_plane(glm::vec2 size, int tessellation, Mesh* out, std::string* error) {
  constexpr const char* kFunction = "make_plane";
  if (!check_extent(kFunction, "size.x", size.x, error) ||
      !check_extent(kFunction, "size.y", size.y, error) ||
      !check_count(kFunction, "tessellation", tessellation, 1, error) ||
      !check_grid_size(kFunction, tessellation, tessellation, error)) {
    return false;
  }
  *out = plane_mesh(size.x, size.y, tessellation);
  return true;
}

bool make_uv_sphere(float radius, int slices, int stacks, Mesh* out, std::string* error) {
  constexpr const char* kFunction = "make_uv_sphere";
  // One stack would leave only pole-to-pole slivers, so two is the least that has area.
  if (!check_extent(kFunction, "radius", radius, error) ||
      !check_count(kFunction, "slices", slices, 3, error) ||
      !check_count(kFunction, "stacks", stacks, 2, error) ||
      !check_grid_size(kFunction, slices, stacks, error)) {
    return false;
  }
  const double r = radius;
  *out = build_grid(slices, stacks, PoleRows::kCollapsed, [=](int i, int j) {
    const double u = double(i) / slices, v = double(j) / stacks;
    const double phi = turn_angle(i, slices);
    // sin(pi) in double is 1.2e-16, which would scatter the north pole row by that much.
    const double sin_theta = j == stacks ? 0.0 : std::sin(kPi * v);
    const double cos_theta = j == stacks ? -1.0 : std::cos(kPi * v);
    const glm::dvec3 normal(sin_theta * std::cos(phi), -cos_theta, -sin_theta * std::sin(phi));
    return VertexSample{r * normal, normal, {u, v}};
  });
  return true;
}

bool make_torus(float major_radius, float minor_radius, int ring_segments, int tube_segments,
                Mesh* out, std::string* error) {
  constexpr const char* kFunction = "make_torus";
  if (!check_extent(kFunction, "major_radius", major_radius, error) ||
      !check_extent(kFunction, "minor_radius", minor_radius, error)) {
    return false;
  }
  // minor >= major makes the tube pass through the axis: the surface self-intersects and its
  // inner normals point inward, so no outward winding exists.
  if (!(minor_radius < major_radius)) {
    return fail(error, std::string(kFunction) + ": minor_radius (" + number_text(minor_radius) +
                           ") must be less than major_radius (" + number_text(major_radius) + ")");
  }
  const double outer = double(major_radius) + double(minor_radius);
  if (outer > std::numeric_limits<float>::max()) {
    return fail(error, std::string(kFunction) + ": major_radius + minor_radius (" +
                           number_text(outer) + ") is not a finite float");
  }
  if (!check_count(kFunction, "ring_segments", ring_segments, 3, error) ||
      !check_count(kFunction, "tube_segments", tube_segments, 3, error) ||
      !check_grid_size(kFunction, ring_segments, tube_segments, error)) {
    return false;
  }
  const double big_r = major_radius, small_r = minor_radius;
  *out = build_grid(ring_segments, tube_segments, PoleRows::kNone, [=](int i, int j) {
    const double u = double(i) / ring_segments, v = double(j) / tube_segments;
    const double phi = turn_angle(i, ring_segments), psi = turn_angle(j, tube_segments);
    const double ring = big_r + small_r * std::cos(psi);
    return VertexSample{
        {ring * std::cos(phi), small_r * std::sin(psi), -ring * std::sin(phi)},
        {std::cos(psi) * std::cos(phi), std::sin(psi), -std::cos(psi) * std::sin(phi)},
        {u, v}};
  });
  return true;
}

}  // namespace fragcheck::mesh
