// The ray-cast mode of the Phong oracle: silhouettes against the analytic projected radius,
// hit points on the surface, normals and texcoords against the parameterizations of
// raycast.h at known points, depth conventions, facing and model transforms.
#include "reference/phong/raycast.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <stdexcept>

namespace fragcheck::reference {
namespace {

constexpr double kPi = std::numbers::pi;

double radians(double degrees) { return degrees * kPi / 180.0; }

Camera perspective_camera(glm::dvec3 eye, glm::dvec3 centre, glm::dvec3 up, int size,
                          double fovy_deg = 30, double near = 1, double far = 10) {
  return Camera{glm::lookAt(eye, centre, up), glm::perspective(radians(fovy_deg), 1.0, near, far),
                size, size};
}

Camera ortho_camera(glm::dvec3 eye, glm::dvec3 centre, glm::dvec3 up, double half_extent, int size,
                    double near = 0.1, double far = 20) {
  return Camera{glm::lookAt(eye, centre, up),
                glm::ortho(-half_extent, half_extent, -half_extent, half_extent, near, far), size,
                size};
}

AnalyticSurface sphere(double radius = 1, glm::dmat4 model = glm::dmat4(1)) {
  AnalyticSurface s;
  s.kind = AnalyticSurface::Kind::kSphere;
  s.radius = radius;
  s.model = model;
  return s;
}

AnalyticSurface torus(double major = 1, double minor = 0.25) {
  AnalyticSurface s;
  s.kind = AnalyticSurface::Kind::kTorus;
  s.major_radius = major;
  s.minor_radius = minor;
  return s;
}

AnalyticSurface plane(glm::dvec2 size = glm::dvec2(2), glm::dmat4 model = glm::dmat4(1)) {
  AnalyticSurface s;
  s.kind = AnalyticSurface::Kind::kPlane;
  s.size = size;
  s.model = model;
  return s;
}

// The parameterizations of raycast.h, written out again from their definitions.
glm::dvec3 sphere_point(double r, glm::dvec2 uv) {
  const double theta = kPi * uv.y, phi = 2 * kPi * uv.x;
  return r * glm::dvec3(std::sin(theta) * std::cos(phi), -std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
}

glm::dvec3 torus_point(double major, double minor, glm::dvec2 uv) {
  const double phi = 2 * kPi * uv.x, psi = 2 * kPi * uv.y;
  const double ring = major + minor * std::cos(psi);
  return glm::dvec3(ring * std::cos(phi), minor * std::sin(psi), -ring * std::sin(phi));
}

glm::dvec3 torus_normal(glm::dvec2 uv) {
  const double phi = 2 * kPi * uv.x, psi = 2 * kPi * uv.y;
  return glm::dvec3(std::cos(psi) * std::cos(phi), std::sin(psi), -std::cos(psi) * std::sin(phi));
}

// Distance between two texcoords on the circle: u = 0.9999999 and u = 0 are neighbours.
double circular_distance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

void expect_vec_near(glm::dvec3 actual, glm::dvec3 expected, double tolerance) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << "component " << c;
}

// Window depth of an eye-space z under glm::perspective(near, far), from GL's matrix.
double perspective_depth(double eye_z, double near, double far) {
  const double clip_z = -(far + near) / (far - near) * eye_z - 2 * far * near / (far - near);
  return 0.5 * clip_z / -eye_z + 0.5;
}

TEST(RaycastTest, SphereSilhouetteMatchesTheProjectedRadius) {
  // Eye 5 from a unit sphere: its silhouette subtends asin(1/5), i.e. tan = 1/sqrt(24).
  constexpr int kSize = 65;  // odd, so that pixel 32 is centred on the axis
  const Camera camera =
      perspective_camera(glm::dvec3(0, 0, 5), glm::dvec3(0), glm::dvec3(0, 1, 0), kSize);
  const double edge_ndc = (1 / std::sqrt(24.0)) / std::tan(radians(15));
  int last_inside = -1;
  for (int px = 0; px < kSize; ++px) {
    const double ndc = 2 * (px + 0.5) / kSize - 1;
    ASSERT_GT(std::abs(std::abs(ndc) - edge_ndc), 1e-6) << "a pixel centre on the silhouette";
    const bool inside = std::abs(ndc) < edge_ndc;
    EXPECT_EQ(cast_pixel(camera, {sphere()}, px, kSize / 2).hit, inside) << "px " << px;
    EXPECT_EQ(cast_pixel(camera, {sphere()}, kSize / 2, px).hit, inside) << "py " << px;
    if (inside) last_inside = px;
  }
  // The pixels either side of the right-hand silhouette, by name.
  ASSERT_GT(last_inside, kSize / 2);
  EXPECT_TRUE(cast_pixel(camera, {sphere()}, last_inside, kSize / 2).hit);
  EXPECT_FALSE(cast_pixel(camera, {sphere()}, last_inside + 1, kSize / 2).hit);
}

TEST(RaycastTest, SphereHitsLieOnTheSurfaceWithMatchingNormalTexcoordAndDepth) {
  constexpr int kSize = 65;
  const Camera camera =
      perspective_camera(glm::dvec3(0.5, 1.5, 4.5), glm::dvec3(0), glm::dvec3(0, 1, 0), kSize);
  int hits = 0;
  for (int py = 0; py < kSize; ++py) {
    for (int px = 0; px < kSize; ++px) {
      const RayHit hit = cast_pixel(camera, {sphere(1.5)}, px, py);
      if (!hit.hit) continue;
      ++hits;
      const glm::dvec3 p = hit.sample.position;
      EXPECT_NEAR(glm::length(p), 1.5, 1e-12);
      expect_vec_near(hit.sample.normal, p / glm::length(p), 1e-12);
      EXPECT_GE(hit.sample.texcoord.x, 0.0);
      EXPECT_LT(hit.sample.texcoord.x, 1.0);
      expect_vec_near(sphere_point(1.5, hit.sample.texcoord), p, 1e-12);
      EXPECT_GT(hit.depth, 0.0);
      EXPECT_LT(hit.depth, 1.0);
      EXPECT_TRUE(hit.front_facing);
      EXPECT_EQ(hit.surface, 0);
    }
  }
  EXPECT_GT(hits, 400);
}

TEST(RaycastTest, SphereDepthIsGlWindowDepthAndGrowsTowardTheSilhouette) {
  constexpr int kSize = 65;
  const Camera camera =
      perspective_camera(glm::dvec3(0, 0, 5), glm::dvec3(0), glm::dvec3(0, 1, 0), kSize, 30, 1, 10);
  const RayHit centre = cast_pixel(camera, {sphere()}, kSize / 2, kSize / 2);
  ASSERT_TRUE(centre.hit);
  expect_vec_near(centre.sample.position, glm::dvec3(0, 0, 1), 1e-12);
  EXPECT_NEAR(centre.depth, perspective_depth(-4, 1, 10), 1e-12);
  EXPECT_NEAR(centre.depth, 5.0 / 6.0, 1e-12);
  double previous = centre.depth;
  for (int px = kSize / 2 + 1; px < kSize; ++px) {
    const RayHit hit = cast_pixel(camera, {sphere()}, px, kSize / 2);
    if (!hit.hit) break;
    EXPECT_GT(hit.depth, previous) << "px " << px;
    previous = hit.depth;
  }
  EXPECT_EQ(cast_pixel(camera, {sphere()}, 0, 0).depth, 1.0);  // a miss keeps the cleared depth
}

TEST(RaycastTest, SphereTexcoordsAtKnownPoints) {
  constexpr int kSize = 33;
  const auto centre_hit = [&](glm::dvec3 eye, glm::dvec3 up) {
    return cast_pixel(perspective_camera(eye, glm::dvec3(0), up, kSize), {sphere()}, kSize / 2,
                      kSize / 2);
  };
  const glm::dvec3 y(0, 1, 0), z(0, 0, 1);
  struct Known {
    glm::dvec3 eye, up, point;
    double u, v;
  };
  const Known known[] = {
      {{5, 0, 0}, y, {1, 0, 0}, 0.0, 0.5},     // u = 0 faces +X
      {{0, 0, -5}, y, {0, 0, -1}, 0.25, 0.5},  // φ = π/2: -sin φ = -1 in z
      {{-5, 0, 0}, y, {-1, 0, 0}, 0.5, 0.5},  {{0, 0, 5}, y, {0, 0, 1}, 0.75, 0.5},
      {{0, 5, 0}, z, {0, 1, 0}, -1, 1.0},    // north pole (u undefined)
      {{0, -5, 0}, z, {0, -1, 0}, -1, 0.0},  // south pole
  };
  for (const Known& k : known) {
    SCOPED_TRACE(::testing::Message() << "eye " << k.eye.x << "," << k.eye.y << "," << k.eye.z);
    const RayHit hit = centre_hit(k.eye, k.up);
    ASSERT_TRUE(hit.hit);
    expect_vec_near(hit.sample.position, k.point, 1e-12);
    expect_vec_near(hit.sample.normal, k.point, 1e-12);
    if (k.u >= 0) {
      EXPECT_LT(circular_distance(hit.sample.texcoord.x, k.u), 1e-12);
    }
    EXPECT_NEAR(hit.sample.texcoord.y, k.v, 1e-12);
  }
}

TEST(RaycastTest, TorusHoleMissesAndTheTubeIsHitOnItsTop) {
  // Looking straight down the torus axis with an orthographic camera: screen x = world x,
  // screen y = -world z, 1/16 unit per pixel.
  constexpr int kSize = 64;
  const Camera camera =
      ortho_camera(glm::dvec3(0, 5, 0), glm::dvec3(0), glm::dvec3(0, 0, -1), 2.0, kSize);
  const AnalyticSurface ring = torus(1, 0.25);
  EXPECT_FALSE(cast_pixel(camera, {ring}, kSize / 2, kSize / 2).hit);  // the hole
  const int py = kSize / 2;
  const double world_z = -(-2.0 + (py + 0.5) / 16.0);
  for (int px = 0; px < kSize; ++px) {
    const double world_x = -2.0 + (px + 0.5) / 16.0;
    const double from_core = std::hypot(world_x, world_z) - 1.0;
    ASSERT_GT(std::abs(std::abs(from_core) - 0.25), 1e-6);
    const bool over_tube = std::abs(from_core) < 0.25;
    const RayHit hit = cast_pixel(camera, {ring}, px, py);
    ASSERT_EQ(hit.hit, over_tube) << "px " << px;
    if (!hit.hit) continue;
    // The top of the tube: y = sqrt(r² - (ρ - R)²).
    expect_vec_near(hit.sample.position,
                    glm::dvec3(world_x, std::sqrt(0.0625 - from_core * from_core), world_z), 1e-12);
    EXPECT_TRUE(hit.front_facing);
  }
  // Right above the core circle at x = 1: the tube's top, ψ = π/2.
  const RayHit top = cast_pixel(
      ortho_camera(glm::dvec3(1, 5, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1), 0.5, 1), {ring},
      0, 0);
  ASSERT_TRUE(top.hit);
  expect_vec_near(top.sample.position, glm::dvec3(1, 0.25, 0), 1e-12);
  expect_vec_near(top.sample.normal, glm::dvec3(0, 1, 0), 1e-12);
  EXPECT_LT(circular_distance(top.sample.texcoord.x, 0.0), 1e-12);
  EXPECT_NEAR(top.sample.texcoord.y, 0.25, 1e-12);
}

TEST(RaycastTest, TorusOuterEquator) {
  constexpr int kSize = 33;
  const AnalyticSurface ring = torus(1, 0.25);
  const RayHit from_x =
      cast_pixel(perspective_camera(glm::dvec3(5, 0, 0), glm::dvec3(0), glm::dvec3(0, 1, 0), kSize),
                 {ring}, kSize / 2, kSize / 2);
  ASSERT_TRUE(from_x.hit);
  expect_vec_near(from_x.sample.position, glm::dvec3(1.25, 0, 0), 1e-12);
  expect_vec_near(from_x.sample.normal, glm::dvec3(1, 0, 0), 1e-12);
  EXPECT_LT(circular_distance(from_x.sample.texcoord.x, 0.0), 1e-12);
  EXPECT_LT(circular_distance(from_x.sample.texcoord.y, 0.0), 1e-12);
  EXPECT_NEAR(from_x.depth, perspective_depth(-3.75, 1, 10), 1e-12);

  const RayHit from_z =
      cast_pixel(perspective_camera(glm::dvec3(0, 0, 5), glm::dvec3(0), glm::dvec3(0, 1, 0), kSize),
                 {ring}, kSize / 2, kSize / 2);
  ASSERT_TRUE(from_z.hit);
  expect_vec_near(from_z.sample.position, glm::dvec3(0, 0, 1.25), 1e-12);
  EXPECT_NEAR(from_z.sample.texcoord.x, 0.75, 1e-12);  // φ = -π/2
}

TEST(RaycastTest, TorusHitsLieOnTheSurfaceWithMatchingNormalAndTexcoord) {
  constexpr int kSize = 96;
  const double major = 1.2, minor = 0.35;
  const Camera camera =
      perspective_camera(glm::dvec3(2.5, 2.0, 3.5), glm::dvec3(0), glm::dvec3(0, 1, 0), kSize, 40);
  int hits = 0, inner_side = 0;
  for (int py = 0; py < kSize; ++py) {
    for (int px = 0; px < kSize; ++px) {
      const RayHit hit = cast_pixel(camera, {torus(major, minor)}, px, py);
      if (!hit.hit) continue;
      ++hits;
      const glm::dvec3 p = hit.sample.position;
      EXPECT_NEAR(std::hypot(std::hypot(p.x, p.z) - major, p.y), minor, 1e-12);
      expect_vec_near(torus_point(major, minor, hit.sample.texcoord), p, 1e-12);
      expect_vec_near(torus_normal(hit.sample.texcoord), hit.sample.normal, 1e-12);
      EXPECT_GE(hit.sample.texcoord.x, 0.0);
      EXPECT_LT(hit.sample.texcoord.x, 1.0);
      EXPECT_GE(hit.sample.texcoord.y, 0.0);
      EXPECT_LT(hit.sample.texcoord.y, 1.0);
      EXPECT_GT(hit.depth, 0.0);
      EXPECT_LT(hit.depth, 1.0);
      EXPECT_TRUE(hit.front_facing);
      if (std::hypot(p.x, p.z) < major) ++inner_side;  // the inner half of the ring
    }
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(inner_side, 50);
}

TEST(RaycastTest, PlaneTexcoordsAtItsCorners) {
  // Orthographic, one plane unit = 32 pixels: corner pixels are 1/64 inside each corner.
  constexpr int kSize = 64;
  const Camera camera =
      ortho_camera(glm::dvec3(0, 0, 5), glm::dvec3(0), glm::dvec3(0, 1, 0), 1.0, kSize, 0.1, 10);
  const AnalyticSurface quad = plane(glm::dvec2(2, 2));
  struct Corner {
    int px, py;
    double u, v;
  };
  for (const Corner& c :
       {Corner{0, 0, 1 / 128.0, 1 / 128.0}, Corner{63, 0, 127 / 128.0, 1 / 128.0},
        Corner{0, 63, 1 / 128.0, 127 / 128.0}, Corner{63, 63, 127 / 128.0, 127 / 128.0}}) {
    const RayHit hit = cast_pixel(camera, {quad}, c.px, c.py);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.sample.texcoord.x, c.u, 1e-15);
    EXPECT_NEAR(hit.sample.texcoord.y, c.v, 1e-15);
    expect_vec_near(hit.sample.position, glm::dvec3(2 * c.u - 1, 2 * c.v - 1, 0), 1e-15);
    expect_vec_near(hit.sample.normal, glm::dvec3(0, 0, 1), 0);
    EXPECT_TRUE(hit.front_facing);
    // glm::ortho: z_ndc = -2 z_eye / (f - n) - (f + n) / (f - n), z_eye = -5.
    EXPECT_NEAR(hit.depth, 0.5 * (10.0 / 9.9 - 10.1 / 9.9) + 0.5, 1e-15);
  }
  // A wider view: the plane's edge falls between pixels 0 and 1 of each side.
  const Camera wide =
      ortho_camera(glm::dvec3(0, 0, 5), glm::dvec3(0), glm::dvec3(0, 1, 0), 1.25, 10, 0.1, 10);
  EXPECT_FALSE(cast_pixel(wide, {quad}, 0, 5).hit);
  EXPECT_FALSE(cast_pixel(wide, {quad}, 9, 5).hit);
  EXPECT_FALSE(cast_pixel(wide, {quad}, 5, 0).hit);
  const RayHit inside = cast_pixel(wide, {quad}, 1, 1);
  ASSERT_TRUE(inside.hit);
  EXPECT_NEAR(inside.sample.texcoord.x, 0.0625, 1e-15);
  EXPECT_NEAR(inside.sample.texcoord.y, 0.0625, 1e-15);
}

TEST(RaycastTest, PlaneIsTwoSidedUnlessOneSided) {
  constexpr int kSize = 9;
  const Camera below =
      perspective_camera(glm::dvec3(0, 0, -5), glm::dvec3(0), glm::dvec3(0, 1, 0), kSize);
  AnalyticSurface quad = plane();
  const RayHit back = cast_pixel(below, {quad}, 4, 4);
  ASSERT_TRUE(back.hit);
  EXPECT_FALSE(back.front_facing);
  expect_vec_near(back.sample.normal, glm::dvec3(0, 0, 1), 0);  // the surface's, not flipped

  quad.one_sided = true;
  EXPECT_FALSE(cast_pixel(below, {quad}, 4, 4).hit);
  // A culled plane does not hide what is behind it.
  const AnalyticSurface ball = sphere(1, glm::translate(glm::dmat4(1), glm::dvec3(0, 0, 3)));
  const RayHit through = cast_pixel(below, {quad, ball}, 4, 4);
  ASSERT_TRUE(through.hit);
  EXPECT_EQ(through.surface, 1);
  expect_vec_near(through.sample.position, glm::dvec3(0, 0, 2), 1e-12);
  // From above the one-sided plane is front-facing and visible.
  const Camera above =
      perspective_camera(glm::dvec3(0, 0, 5), glm::dvec3(0), glm::dvec3(0, 1, 0), kSize);
  const RayHit front = cast_pixel(above, {quad}, 4, 4);
  ASSERT_TRUE(front.hit);
  EXPECT_TRUE(front.front_facing);
}

TEST(RaycastTest, NearestSurfaceWinsAndTiesGoToTheFirst) {
  constexpr int kSize = 33;
  const Camera camera =
      perspective_camera(glm::dvec3(0, 0, 6), glm::dvec3(0), glm::dvec3(0, 1, 0), kSize, 60);
  const AnalyticSurface floor =
      plane(glm::dvec2(20, 20), glm::translate(glm::dmat4(1), glm::dvec3(0, 0, -2)));
  const RayHit centre = cast_pixel(camera, {floor, sphere()}, kSize / 2, kSize / 2);
  ASSERT_TRUE(centre.hit);
  EXPECT_EQ(centre.surface, 1);
  const RayHit corner = cast_pixel(camera, {floor, sphere()}, 0, 0);
  ASSERT_TRUE(corner.hit);
  EXPECT_EQ(corner.surface, 0);
  EXPECT_GT(corner.depth, centre.depth);
  const RayHit behind_only = cast_pixel(camera, {floor}, kSize / 2, kSize / 2);
  EXPECT_GT(behind_only.depth, centre.depth);

  EXPECT_EQ(cast_pixel(camera, {sphere(), sphere()}, kSize / 2, kSize / 2).surface, 0);
}

TEST(RaycastTest, CameraInsideASphereSeesItsInnerSide) {
  const Camera camera =
      perspective_camera(glm::dvec3(0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), 9, 30, 0.1, 10);
  AnalyticSurface room = sphere(3);
  const RayHit hit = cast_pixel(camera, {room}, 4, 4);
  ASSERT_TRUE(hit.hit);
  EXPECT_FALSE(hit.front_facing);
  expect_vec_near(hit.sample.position, glm::dvec3(0, 0, -3), 1e-12);
  room.one_sided = true;
  EXPECT_FALSE(cast_pixel(camera, {room}, 4, 4).hit);
}

TEST(RaycastTest, ModelTransformMovesTheHit) {
  constexpr int kSize = 33;
  const glm::dvec3 centre(1, 2, -3);
  const glm::dmat4 rotation =
      glm::rotate(glm::dmat4(1), radians(40), glm::normalize(glm::dvec3(1, 1, 0)));
  const glm::dmat4 model =
      glm::translate(glm::dmat4(1), centre) * rotation * glm::scale(glm::dmat4(1), glm::dvec3(2));
  const Camera camera = perspective_camera(centre + glm::dvec3(0, 0, 10), centre,
                                           glm::dvec3(0, 1, 0), kSize, 30, 1, 20);
  const RayHit hit = cast_pixel(camera, {sphere(1, model)}, kSize / 2, kSize / 2);
  ASSERT_TRUE(hit.hit);
  expect_vec_near(hit.sample.position, centre + glm::dvec3(0, 0, 2), 1e-12);
  expect_vec_near(hit.sample.normal, glm::dvec3(0, 0, 1), 1e-12);
  // The texcoord is the one of the object-space point: undo translate, rotate and scale.
  const glm::dvec3 object = glm::dvec3(glm::transpose(rotation) * glm::dvec4(0, 0, 2, 0)) / 2.0;
  double u = std::atan2(-object.z, object.x) / (2 * kPi);
  if (u < 0) u += 1;
  EXPECT_LT(circular_distance(hit.sample.texcoord.x, u), 1e-12);
  EXPECT_NEAR(hit.sample.texcoord.y, std::acos(-object.y) / kPi, 1e-12);
  EXPECT_NEAR(hit.depth, perspective_depth(-8, 1, 20), 1e-12);
}

TEST(RaycastTest, NonUniformScaleTransformsNormalsByTheInverseTranspose) {
  // The ellipsoid x²/9 + y² + z²/0.25 = 1; its normal is the gradient (x/9, y, 4z).
  constexpr int kSize = 48;
  const glm::dmat4 model = glm::scale(glm::dmat4(1), glm::dvec3(3, 1, 0.5));
  const Camera camera =
      perspective_camera(glm::dvec3(4, 3, 6), glm::dvec3(0), glm::dvec3(0, 1, 0), kSize, 45, 1, 20);
  int hits = 0;
  for (int py = 0; py < kSize; ++py) {
    for (int px = 0; px < kSize; ++px) {
      const RayHit hit = cast_pixel(camera, {sphere(1, model)}, px, py);
      if (!hit.hit) continue;
      ++hits;
      const glm::dvec3 p = hit.sample.position;
      EXPECT_NEAR(p.x * p.x / 9 + p.y * p.y + 4 * p.z * p.z, 1.0, 1e-12);
      expect_vec_near(hit.sample.normal, glm::normalize(glm::dvec3(p.x / 9, p.y, 4 * p.z)), 1e-9);
    }
  }
  EXPECT_GT(hits, 200);
}

TEST(RaycastTest, MirroringModelFlipsFacingAsTheMeshWindingDoes) {
  const Camera above =
      perspective_camera(glm::dvec3(0, 0, 5), glm::dvec3(0), glm::dvec3(0, 1, 0), 9);
  const AnalyticSurface mirrored =
      plane(glm::dvec2(2), glm::scale(glm::dmat4(1), glm::dvec3(-1, 1, 1)));
  const RayHit hit = cast_pixel(above, {mirrored}, 4, 4);
  ASSERT_TRUE(hit.hit);
  expect_vec_near(hit.sample.normal, glm::dvec3(0, 0, 1), 0);
  EXPECT_FALSE(hit.front_facing);  // x mirrored: the mesh's triangles now wind clockwise
}

TEST(RaycastTest, FullFrameOfEverySurfaceKind) {
  // 256x256 over a plane, a sphere and a torus: the size the brief budgets well under a second.
  constexpr int kSize = 256;
  const Camera camera = perspective_camera(glm::dvec3(0, 3, 6), glm::dvec3(0), glm::dvec3(0, 1, 0),
                                           kSize, 50, 0.5, 30);
  const glm::dmat4 floor_model = glm::translate(glm::dmat4(1), glm::dvec3(0, -1, 0)) *
                                 glm::rotate(glm::dmat4(1), radians(-90), glm::dvec3(1, 0, 0));
  AnalyticSurface ring = torus(1.0, 0.3);
  ring.model = glm::translate(glm::dmat4(1), glm::dvec3(1.5, 0, 0)) *
               glm::rotate(glm::dmat4(1), radians(30), glm::dvec3(0, 0, 1));
  const std::vector<AnalyticSurface> scene{
      plane(glm::dvec2(8, 8), floor_model),
      sphere(0.8, glm::translate(glm::dmat4(1), glm::dvec3(-1.2, 0, 0))), ring};
  int counts[3] = {0, 0, 0};
  for (int py = 0; py < kSize; ++py) {
    for (int px = 0; px < kSize; ++px) {
      const RayHit hit = cast_pixel(camera, scene, px, py);
      if (!hit.hit) continue;
      ASSERT_GE(hit.surface, 0);
      ++counts[hit.surface];
      ASSERT_GE(hit.depth, 0.0);
      ASSERT_LE(hit.depth, 1.0);
      ASSERT_NEAR(glm::length(hit.sample.normal), 1.0, 1e-12);
    }
  }
  EXPECT_GT(counts[0], 1000);
  EXPECT_GT(counts[1], 1000);
  EXPECT_GT(counts[2], 1000);
}

TEST(RaycastTest, RejectsInvalidSurfacesAndCameras) {
  const Camera camera =
      perspective_camera(glm::dvec3(0, 0, 5), glm::dvec3(0), glm::dvec3(0, 1, 0), 9);
  EXPECT_THROW(cast_pixel(camera, {torus(1, 1.5)}, 4, 4), std::invalid_argument);
  EXPECT_THROW(cast_pixel(camera, {sphere(0)}, 4, 4), std::invalid_argument);
  EXPECT_THROW(cast_pixel(camera, {plane(glm::dvec2(0, 1))}, 4, 4), std::invalid_argument);
  AnalyticSurface projective = sphere();
  projective.model[0][3] = 0.5;
  EXPECT_THROW(cast_pixel(camera, {projective}, 4, 4), std::invalid_argument);
  EXPECT_THROW(cast_pixel(Camera{}, {sphere()}, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace fragcheck::reference
