#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/generated_geometry.h"

namespace fragcheck::mesh {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 1e-6;

glm::dvec3 position(const Mesh& m, size_t v) {
  return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
}
glm::dvec3 normal(const Mesh& m, size_t v) {
  return {m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]};
}
glm::dvec2 texcoord(const Mesh& m, size_t v) {
  return {m.texcoords[2 * v], m.texcoords[2 * v + 1]};
}

// Index of grid vertex (i, j) in the documented layout.
size_t grid_index(int nu, int i, int j) { return size_t(j) * size_t(nu + 1) + size_t(i); }

void expect_near(glm::dvec3 actual, glm::dvec3 expected, double tolerance,
                 const std::string& what) {
  EXPECT_LE(glm::length(actual - expected), tolerance)
      << what << ": (" << actual.x << ", " << actual.y << ", " << actual.z << ") vs (" << expected.x
      << ", " << expected.y << ", " << expected.z << ")";
}

void expect_well_formed(const Mesh& m) {
  ASSERT_EQ(m.positions.size() % 3, 0u);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.texcoords.size() / 2, m.vertex_count());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (uint32_t index : m.indices) ASSERT_LT(index, m.vertex_count());
}

// Every triangle must have area and face the way its vertex normals point: counter-clockwise
// seen from outside.
void expect_outward_ccw(const Mesh& m) {
  size_t failures = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const glm::dvec3 face =
        glm::cross(position(m, b) - position(m, a), position(m, c) - position(m, a));
    const double length = glm::length(face);
    bool ok = length > 0;
    for (uint32_t v : {a, b, c}) ok = ok && glm::dot(face / length, normal(m, v)) > 0;
    if (!ok && ++failures <= 5) {
      ADD_FAILURE() << "triangle " << t / 3 << " (" << a << ", " << b << ", " << c
                    << ") is degenerate or faces inward";
    }
  }
  EXPECT_EQ(failures, 0u);
}

// Divergence theorem: positive for a closed mesh wound outward, and close to the surface's
// volume when finely tessellated.
double enclosed_volume(const Mesh& m) {
  double volume = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    volume += glm::dot(position(m, m.indices[t]),
                       glm::cross(position(m, m.indices[t + 1]), position(m, m.indices[t + 2])));
  }
  return volume / 6;
}

Mesh sphere(float radius, int slices, int stacks) {
  Mesh mesh;
  std::string error;
  EXPECT_TRUE(make_uv_sphere(radius, slices, stacks, &mesh, &error)) << error;
  return mesh;
}

Mesh torus(float major, float minor, int rings, int tubes) {
  Mesh mesh;
  std::string error;
  EXPECT_TRUE(make_torus(major, minor, rings, tubes, &mesh, &error)) << error;
  return mesh;
}

TEST(GeometryQuad, CornersNormalsAndTexcoords) {
  const Mesh quad = make_fullscreen_quad();
  expect_well_formed(quad);
  ASSERT_EQ(quad.vertex_count(), 4u);
  ASSERT_EQ(quad.indices.size(), 6u);
  for (size_t v = 0; v < 4; ++v) {
    const glm::dvec3 p = position(quad, v);
    EXPECT_EQ(std::abs(p.x), 1.0);
    EXPECT_EQ(std::abs(p.y), 1.0);
    EXPECT_EQ(p.z, 0.0);
    EXPECT_EQ(normal(quad, v), glm::dvec3(0, 0, 1));
    EXPECT_EQ(texcoord(quad, v), glm::dvec2((p.x + 1) / 2, (p.y + 1) / 2));
  }
  expect_outward_ccw(quad);
}

TEST(GeometryPlane, CountsPerTessellation) {
  for (int n : {1, 2, 3, 7, 64}) {
    Mesh plane;
    std::string error;
    ASSERT_TRUE(make_plane({3.0f, 2.0f}, n, &plane, &error)) << error;
    expect_well_formed(plane);
    EXPECT_EQ(plane.vertex_count(), size_t(n + 1) * size_t(n + 1)) << n;
    EXPECT_EQ(plane.indices.size(), 6u * size_t(n) * size_t(n)) << n;
    expect_outward_ccw(plane);
  }
}

TEST(GeometryPlane, PositionsAndTexcoordsFollowTheFormula) {
  const glm::vec2 size(3.0f, 0.5f);
  const int n = 10;
  Mesh plane;
  std::string error;
  ASSERT_TRUE(make_plane(size, n, &plane, &error)) << error;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const size_t v = grid_index(n, i, j);
      const double x = (double(i) / n - 0.5) * size.x, y = (double(j) / n - 0.5) * size.y;
      expect_near(position(plane, v), {x, y, 0}, kTolerance, "position");
      EXPECT_EQ(normal(plane, v), glm::dvec3(0, 0, 1));
      EXPECT_EQ(plane.texcoords[2 * v], float(x / size.x + 0.5));
      EXPECT_EQ(plane.texcoords[2 * v + 1], float(y / size.y + 0.5));
    }
  }
  EXPECT_EQ(texcoord(plane, grid_index(n, 0, 0)), glm::dvec2(0, 0));
  EXPECT_EQ(texcoord(plane, grid_index(n, n, n)), glm::dvec2(1, 1));
  EXPECT_EQ(texcoord(plane, grid_index(n, n / 2, n / 2)), glm::dvec2(0.5, 0.5));
  expect_near(position(plane, grid_index(n, n, 0)), {1.5, -0.25, 0}, 0, "corner +x -y");
}

TEST(GeometryPlane, RejectsBadParameters) {
  const float nan = std::nanf(""), inf = INFINITY;
  const std::vector<std::pair<glm::vec2, int>> bad = {
      {{0, 1}, 4},
      {{1, -1}, 4},
      {{nan, 1}, 4},
      {{1, inf}, 4},
      {{1, 1}, 0},
      {{1, 1}, -3},
      {{1, 1}, kMaxSegments + 1},
      {{1, 1}, kMaxSegments},  // 4097^2 vertices exceed 2^24
  };
  for (const auto& [size, n] : bad) {
    Mesh untouched;
    untouched.indices = {7};
    std::string error;
    EXPECT_FALSE(make_plane(size, n, &untouched, &error)) << size.x << " " << size.y << " " << n;
    EXPECT_THAT(error, HasSubstr("make_plane: "));
    EXPECT_EQ(untouched.indices, std::vector<uint32_t>{7});
  }
}

TEST(GeometrySphere, CountsPerTessellation) {
  for (auto [slices, stacks] : {std::pair{3, 2}, {4, 3}, {8, 4}, {17, 9}, {64, 32}}) {
    const Mesh mesh = sphere(1.0f, slices, stacks);
    expect_well_formed(mesh);
    EXPECT_EQ(mesh.vertex_count(), size_t(slices + 1) * size_t(stacks + 1));
    // The pole cells keep one triangle each.
    EXPECT_EQ(mesh.indices.size(), 3u * 2u * size_t(slices) * size_t(stacks - 1));
    expect_outward_ccw(mesh);
  }
}

TEST(GeometrySphere, VerticesLieOnTheSphereAndFollowTheFormula) {
  const float radius = 1.75f;
  const int slices = 24, stacks = 12;
  const Mesh mesh = sphere(radius, slices, stacks);
  for (int j = 0; j <= stacks; ++j) {
    for (int i = 0; i <= slices; ++i) {
      const size_t v = grid_index(slices, i, j);
      const glm::dvec3 p = position(mesh, v), n = normal(mesh, v);
      EXPECT_NEAR(glm::length(p), radius, kTolerance * radius);
      EXPECT_NEAR(glm::length(n), 1.0, kTolerance);
      expect_near(n, p / double(radius), kTolerance, "normal is p/r");
      const double u = double(i) / slices, vv = double(j) / stacks;
      const double theta = kPi * vv, phi = 2 * kPi * u;
      expect_near(
          n, {std::sin(theta) * std::cos(phi), -std::cos(theta), -std::sin(theta) * std::sin(phi)},
          kTolerance, "normal formula");
      EXPECT_EQ(mesh.texcoords[2 * v], float(u));
      EXPECT_EQ(mesh.texcoords[2 * v + 1], float(vv));
    }
  }
}

TEST(GeometrySphere, TexcoordsAtKnownPoints) {
  const int slices = 16, stacks = 8;
  const Mesh mesh = sphere(2.0f, slices, stacks);
  // +X on the equator is where the seam starts: u = 0.
  const size_t plus_x = grid_index(slices, 0, stacks / 2);
  expect_near(position(mesh, plus_x), {2, 0, 0}, kTolerance, "+X");
  EXPECT_EQ(texcoord(mesh, plus_x), glm::dvec2(0.0, 0.5));
  // The seam's other copy sits at the same point with u = 1.
  const size_t seam = grid_index(slices, slices, stacks / 2);
  expect_near(position(mesh, seam), {2, 0, 0}, kTolerance, "seam");
  EXPECT_EQ(texcoord(mesh, seam), glm::dvec2(1.0, 0.5));
  // u = 1/4 turns from +X towards -Z.
  expect_near(position(mesh, grid_index(slices, slices / 4, stacks / 2)), {0, 0, -2}, kTolerance,
              "-Z");
  for (int i = 0; i <= slices; ++i) {
    expect_near(position(mesh, grid_index(slices, i, stacks)), {0, 2, 0}, kTolerance, "north pole");
    EXPECT_EQ(mesh.texcoords[2 * grid_index(slices, i, stacks) + 1], 1.0f);
    expect_near(position(mesh, grid_index(slices, i, 0)), {0, -2, 0}, kTolerance, "south pole");
    EXPECT_EQ(mesh.texcoords[2 * grid_index(slices, i, 0) + 1], 0.0f);
  }
}

// Bit-identical copies, so that welding by position sees one point per seam or pole.
void expect_same_point(const Mesh& m, size_t a, size_t b) {
  EXPECT_EQ(position(m, a), position(m, b)) << a << " vs " << b;
  EXPECT_EQ(normal(m, a), normal(m, b)) << a << " vs " << b;
}

TEST(GeometrySphere, SeamAndPoleCopiesCoincide) {
  const int slices = 12, stacks = 6;
  const Mesh mesh = sphere(1.25f, slices, stacks);
  for (int j = 0; j <= stacks; ++j) {
    expect_same_point(mesh, grid_index(slices, 0, j), grid_index(slices, slices, j));
  }
  for (int i = 0; i <= slices; ++i) {
    expect_same_point(mesh, grid_index(slices, 0, 0), grid_index(slices, i, 0));
    expect_same_point(mesh, grid_index(slices, 0, stacks), grid_index(slices, i, stacks));
  }
  EXPECT_EQ(position(mesh, grid_index(slices, 0, stacks)), glm::dvec3(0, 1.25, 0));
  EXPECT_EQ(normal(mesh, grid_index(slices, 0, 0)), glm::dvec3(0, -1, 0));
}

TEST(GeometrySphere, EnclosesItsVolume) {
  const Mesh mesh = sphere(1.0f, 256, 128);
  const double exact = 4.0 / 3.0 * kPi;
  EXPECT_GT(enclosed_volume(mesh), 0.99 * exact);
  EXPECT_LT(enclosed_volume(mesh), exact);  // inscribed polyhedron
}

TEST(GeometrySphere, RejectsBadParameters) {
  struct Case {
    float radius;
    int slices, stacks;
  };
  for (const Case& c :
       {Case{0, 8, 4}, Case{-1, 8, 4}, Case{std::nanf(""), 8, 4}, Case{INFINITY, 8, 4},
        Case{1, 2, 4}, Case{1, 8, 1}, Case{1, kMaxSegments + 1, 4}, Case{1, 8, kMaxSegments + 1},
        Case{1, kMaxSegments, kMaxSegments}}) {
    Mesh untouched;
    std::string error;
    EXPECT_FALSE(make_uv_sphere(c.radius, c.slices, c.stacks, &untouched, &error))
        << c.radius << " " << c.slices << " " << c.stacks;
    EXPECT_THAT(error, HasSubstr("make_uv_sphere: "));
    EXPECT_EQ(untouched.vertex_count(), 0u);
  }
  std::string error;
  Mesh mesh;
  EXPECT_FALSE(make_uv_sphere(1, 8, 0, &mesh, &error));
  EXPECT_EQ(error, "make_uv_sphere: stacks must be in [2, 4096] (got 0)");
}

TEST(GeometryTorus, CountsPerTessellation) {
  for (auto [rings, tubes] : {std::pair{3, 3}, {4, 8}, {32, 16}, {7, 5}}) {
    const Mesh mesh = torus(1.0f, 0.25f, rings, tubes);
    expect_well_formed(mesh);
    EXPECT_EQ(mesh.vertex_count(), size_t(rings + 1) * size_t(tubes + 1));
    EXPECT_EQ(mesh.indices.size(), 6u * size_t(rings) * size_t(tubes));
    expect_outward_ccw(mesh);
  }
}

TEST(GeometryTorus, VerticesLieOnTheTorusAndFollowTheFormula) {
  const double big_r = 2.0, small_r = 0.6;
  const int rings = 20, tubes = 12;
  const Mesh mesh = torus(float(big_r), float(small_r), rings, tubes);
  for (int j = 0; j <= tubes; ++j) {
    for (int i = 0; i <= rings; ++i) {
      const size_t v = grid_index(rings, i, j);
      const glm::dvec3 p = position(mesh, v), n = normal(mesh, v);
      const double ring_distance = std::hypot(p.x, p.z) - big_r;
      EXPECT_NEAR(std::hypot(ring_distance, p.y), small_r, kTolerance);
      EXPECT_NEAR(glm::length(n), 1.0, kTolerance);
      // The normal points from the tube's centre circle to the point.
      const glm::dvec3 centre = big_r * glm::normalize(glm::dvec3(p.x, 0, p.z));
      expect_near(n, (p - centre) / small_r, 4 * kTolerance, "normal from tube centre");
      const double u = double(i) / rings, vv = double(j) / tubes;
      const double phi = 2 * kPi * u, psi = 2 * kPi * vv;
      expect_near(n, {std::cos(psi) * std::cos(phi), std::sin(psi), -std::cos(psi) * std::sin(phi)},
                  kTolerance, "normal formula");
      EXPECT_EQ(mesh.texcoords[2 * v], float(u));
      EXPECT_EQ(mesh.texcoords[2 * v + 1], float(vv));
    }
  }
}

TEST(GeometryTorus, KnownPoints) {
  const int rings = 8, tubes = 8;
  const Mesh mesh = torus(2.0f, 0.5f, rings, tubes);
  const size_t outer = grid_index(rings, 0, 0);  // outer equator on +X
  expect_near(position(mesh, outer), {2.5, 0, 0}, kTolerance, "outer equator");
  expect_near(normal(mesh, outer), {1, 0, 0}, kTolerance, "outer normal");
  EXPECT_EQ(texcoord(mesh, outer), glm::dvec2(0, 0));
  const size_t top = grid_index(rings, 0, tubes / 4);
  expect_near(position(mesh, top), {2, 0.5, 0}, kTolerance, "top");
  expect_near(normal(mesh, top), {0, 1, 0}, kTolerance, "top normal");
  const size_t inner = grid_index(rings, 0, tubes / 2);
  expect_near(position(mesh, inner), {1.5, 0, 0}, kTolerance, "inner equator");
  expect_near(normal(mesh, inner), {-1, 0, 0}, kTolerance, "inner normal");
  EXPECT_EQ(texcoord(mesh, inner), glm::dvec2(0, 0.5));
  const size_t quarter = grid_index(rings, rings / 4, 0);
  expect_near(position(mesh, quarter), {0, 0, -2.5}, kTolerance, "u = 1/4 on -Z");
  EXPECT_EQ(texcoord(mesh, quarter), glm::dvec2(0.25, 0));
}

TEST(GeometryTorus, SeamCopiesCoincide) {
  const int rings = 9, tubes = 7;
  const Mesh mesh = torus(1.0f, 0.3f, rings, tubes);
  for (int j = 0; j <= tubes; ++j) {
    expect_same_point(mesh, grid_index(rings, 0, j), grid_index(rings, rings, j));
  }
  for (int i = 0; i <= rings; ++i) {
    expect_same_point(mesh, grid_index(rings, i, 0), grid_index(rings, i, tubes));
  }
}

TEST(GeometryTorus, EnclosesItsVolume) {
  const Mesh mesh = torus(1.0f, 0.25f, 256, 128);
  const double exact = 2 * kPi * kPi * 1.0 * 0.25 * 0.25;
  EXPECT_NEAR(enclosed_volume(mesh), exact, 0.01 * exact);
}

TEST(GeometryTorus, RejectsBadParameters) {
  struct Case {
    float major, minor;
    int rings, tubes;
  };
  for (const Case& c :
       {Case{1, 1, 8, 8}, Case{1, 2, 8, 8}, Case{1, 0, 8, 8}, Case{0, -1, 8, 8},
        Case{std::nanf(""), 0.5f, 8, 8}, Case{1, std::nanf(""), 8, 8}, Case{INFINITY, 1, 8, 8},
        Case{3e38f, 1e38f, 8, 8}, Case{1, 0.5f, 2, 8}, Case{1, 0.5f, 8, 2},
        Case{1, 0.5f, kMaxSegments + 1, 8}, Case{1, 0.5f, kMaxSegments, kMaxSegments}}) {
    Mesh untouched;
    std::string error;
    EXPECT_FALSE(make_torus(c.major, c.minor, c.rings, c.tubes, &untouched, &error))
        << c.major << " " << c.minor << " " << c.rings << " " << c.tubes;
    EXPECT_THAT(error, HasSubstr("make_torus: "));
    EXPECT_EQ(untouched.vertex_count(), 0u);
  }
  std::string error;
  Mesh mesh;
  EXPECT_FALSE(make_torus(1, 1.5f, 8, 8, &mesh, &error));
  EXPECT_EQ(error, "make_torus: minor_radius (1.5) must be less than major_radius (1)");
}

}  // namespace
}  // namespace fragcheck::mesh
