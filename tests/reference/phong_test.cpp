// The analytic Phong oracle against values worked out by hand: a surface point at the origin
// of the plane z = 0 (normal +Z, deliberately not unit length), lights and eyes placed so that
// every angle is a known one.
#include "reference/phong/phong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fragcheck::reference {
namespace {

constexpr double kTolerance = 1e-14;
const SurfaceSample kOrigin{glm::dvec3(0.0), glm::dvec3(0.0, 0.0, 3.0), glm::dvec2(0.5)};

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

Light point_light(glm::dvec3 position, glm::dvec3 diffuse, glm::dvec3 specular) {
  Light light;
  light.position = position;
  light.diffuse = diffuse;
  light.specular = specular;
  return light;
}

void expect_rgb(glm::dvec4 actual, glm::dvec3 expected, double tolerance = kTolerance) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << "channel " << c;
}

TEST(PhongTest, LightStraightAboveGivesKdTimesId) {
  PhongModel model;
  model.material.kd = glm::dvec3(0.2, 0.4, 0.6);
  model.material.alpha = 0.5;
  model.lights = {point_light(glm::dvec3(0, 0, 5), glm::dvec3(1.0, 0.5, 0.25), glm::dvec3(1))};
  const glm::dvec4 color = shade(model, kOrigin, glm::dvec3(0, 3, 4));
  expect_rgb(color, glm::dvec3(0.2, 0.2, 0.15));
  EXPECT_EQ(color.a, 0.5);
}

TEST(PhongTest, DiffuseFollowsTheCosineOfTheIncidence) {
  PhongModel model;
  model.material.kd = glm::dvec3(1);
  model.lights = {point_light(glm::dvec3(0, 5 * std::sin(radians(60)), 5 * std::cos(radians(60))),
                              glm::dvec3(1), glm::dvec3(1))};
  expect_rgb(shade(model, kOrigin, glm::dvec3(0, 0, 1)), glm::dvec3(0.5));
}

// Light straight above, so R = N; the eye 60° off the normal: R·V = cos 60° = 1/2, and the
// half vector is 30° off the normal: N·H = cos 30°.
PhongModel specular_only(bool blinn, double shininess) {
  PhongModel model;
  model.material.ks = glm::dvec3(1.0, 0.5, 2.0);
  model.material.shininess = shininess;
  model.blinn = blinn;
  model.lights = {point_light(glm::dvec3(0, 0, 7), glm::dvec3(1), glm::dvec3(0.8, 0.6, 0.4))};
  return model;
}
const glm::dvec3 kEyeAt60Degrees(10 * std::sin(radians(60)), 0, 10 * std::cos(radians(60)));

TEST(PhongTest, PhongSpecularAtAKnownAngle) {
  const glm::dvec3 ks_is(0.8, 0.3, 0.8);
  expect_rgb(shade(specular_only(false, 2), kOrigin, kEyeAt60Degrees), 0.25 * ks_is);
  expect_rgb(shade(specular_only(false, 1), kOrigin, kEyeAt60Degrees), 0.5 * ks_is);
  expect_rgb(shade(specular_only(false, 8), kOrigin, kEyeAt60Degrees), ks_is / 256.0);
}

TEST(PhongTest, BlinnUsesTheHalfVector) {
  const glm::dvec3 ks_is(0.8, 0.3, 0.8);
  // (cos 30°)² = 3/4 against Phong's (cos 60°)² = 1/4: Blinn's highlight is wider for one n.
  expect_rgb(shade(specular_only(true, 2), kOrigin, kEyeAt60Degrees), 0.75 * ks_is);
  // On the mirror direction both give the full highlight.
  const glm::dvec3 above(0, 0, 3);
  expect_rgb(shade(specular_only(true, 20), kOrigin, above), ks_is);
  expect_rgb(shade(specular_only(false, 20), kOrigin, above), ks_is);
}

TEST(PhongTest, AttenuationScalesEveryTermOfAPointLight) {
  PhongModel model;
  model.material.kd = glm::dvec3(1);
  model.material.ka = glm::dvec3(0.5);
  Light light = point_light(glm::dvec3(0, 0, 2), glm::dvec3(1), glm::dvec3(1));
  light.ambient = glm::dvec3(0.3);
  light.c1 = 1;
  light.c2 = 0.5;
  light.c3 = 0.25;  // d = 2: 1 / (1 + 1 + 1)
  model.lights = {light};
  expect_rgb(shade(model, kOrigin, glm::dvec3(0, 0, 1)), glm::dvec3((0.5 * 0.3 + 1.0) / 3.0));
}

TEST(PhongTest, SpotLightInsideAndOutsideItsCutoff) {
  PhongModel model;
  model.material.kd = glm::dvec3(1);
  Light spot = point_light(glm::dvec3(0, 0, 5), glm::dvec3(1), glm::dvec3(1));
  spot.type = Light::Type::kSpot;
  spot.direction = glm::dvec3(0, 0, -2);  // the axis need not be unit length
  spot.spot_cutoff_deg = 30;
  spot.spot_exponent = 2;
  model.lights = {spot};
  const glm::dvec3 eye(0, 0, 1);

  expect_rgb(shade(model, kOrigin, eye), glm::dvec3(1));  // on the axis
  // 20° off the axis: N·L = cos 20°, spot factor cos² 20°.
  SurfaceSample inside = kOrigin;
  inside.position = glm::dvec3(5 * std::tan(radians(20)), 0, 0);
  const double c20 = std::cos(radians(20));
  expect_rgb(shade(model, inside, eye), glm::dvec3(c20 * c20 * c20));
  // 40° off the axis is outside the 30° cone.
  SurfaceSample outside = kOrigin;
  outside.position = glm::dvec3(5 * std::tan(radians(40)), 0, 0);
  expect_rgb(shade(model, outside, eye), glm::dvec3(0));
  // The spot factor scales the light's ambient term too.
  model.material.ka = glm::dvec3(1);
  model.lights[0].ambient = glm::dvec3(0.5);
  expect_rgb(shade(model, outside, eye), glm::dvec3(0));
  // A cutoff of 180° is no cone at all: a point light.
  model.lights[0].spot_cutoff_deg = 180;
  const double c40 = std::cos(radians(40));
  expect_rgb(shade(model, outside, eye), glm::dvec3(0.5 + c40));
}

TEST(PhongTest, DirectionalLightHasNoPositionAndNoAttenuation) {
  PhongModel model;
  model.material.kd = glm::dvec3(1, 0.5, 0.25);
  Light sun;
  sun.type = Light::Type::kDirectional;
  sun.direction = glm::dvec3(0, 0, -2);     // travelling down onto the plane
  sun.c2 = 10;                              // ignored
  sun.position = glm::dvec3(100, 0, -100);  // ignored
  model.lights = {sun};
  expect_rgb(shade(model, kOrigin, glm::dvec3(0, 0, 1)), glm::dvec3(1, 0.5, 0.25));
  model.lights[0].direction = glm::dvec3(-1, 0, -1);  // 45° incidence
  expect_rgb(shade(model, kOrigin, glm::dvec3(0, 0, 1)), glm::dvec3(1, 0.5, 0.25) / std::sqrt(2.0));
  model.lights[0].direction = glm::dvec3(0, 0, 1);  // from below
  expect_rgb(shade(model, kOrigin, glm::dvec3(0, 0, 1)), glm::dvec3(0));
}

TEST(PhongTest, AbsentTermsContributeNothing) {
  Light light = point_light(glm::dvec3(0, 0, 4), glm::dvec3(0.5), glm::dvec3(0.7));
  light.ambient = glm::dvec3(0.4);
  const glm::dvec3 eye(0, 0, 2);  // on the mirror direction: a specular term would show
  PhongModel model;
  model.lights = {light};
  model.global_ambient = glm::dvec3(0.9);

  EXPECT_EQ(shade(model, kOrigin, eye), glm::dvec4(0, 0, 0, 1));  // no coefficients at all
  model.material.kd = glm::dvec3(0.6);
  expect_rgb(shade(model, kOrigin, eye), glm::dvec3(0.3));  // diffuse only
  model.material.kd.reset();
  model.material.emissive = glm::dvec3(0.1, 0.2, 0.3);
  expect_rgb(shade(model, kOrigin, eye), glm::dvec3(0.1, 0.2, 0.3));  // emissive only
  model.material.emissive.reset();
  model.material.ks = glm::dvec3(1);
  model.material.shininess = 5;
  expect_rgb(shade(model, kOrigin, eye), glm::dvec3(0.7));  // specular only
  model.material.ks.reset();
  model.material.ka = glm::dvec3(0.5);
  expect_rgb(shade(model, kOrigin, eye), glm::dvec3(0.5 * 0.9 + 0.5 * 0.4));  // ambient only
}

TEST(PhongTest, AllTermsTogether) {
  PhongModel model;
  model.material.emissive = glm::dvec3(0.05);
  model.material.ka = glm::dvec3(0.2);
  model.material.kd = glm::dvec3(0.5);
  model.material.ks = glm::dvec3(0.25);
  model.material.shininess = 2;
  model.global_ambient = glm::dvec3(0.5);
  Light light = point_light(glm::dvec3(0, 0, 7), glm::dvec3(1), glm::dvec3(1));
  light.ambient = glm::dvec3(0.1);
  model.lights = {light};
  expect_rgb(shade(model, kOrigin, kEyeAt60Degrees),
             glm::dvec3(0.05 + 0.2 * 0.5 + 0.2 * 0.1 + 0.5 + 0.25 * 0.25));
}

TEST(PhongTest, NoSpecularWhereTheSurfaceFacesAwayFromTheLight) {
  PhongModel model;
  model.material.ks = glm::dvec3(1);
  model.material.shininess = 1;
  model.lights = {point_light(glm::dvec3(-10, 0, -1), glm::dvec3(1), glm::dvec3(1))};  // below
  const glm::dvec3 l = glm::normalize(glm::dvec3(-10, 0, -1));
  const glm::dvec3 n(0, 0, 1);

  // Phong: R·V is positive for this eye, yet N·L < 0.
  const glm::dvec3 phong_eye(20, 0, 1);
  const glm::dvec3 r = 2.0 * glm::dot(n, l) * n - l;
  ASSERT_GT(glm::dot(r, glm::normalize(phong_eye)), 0.5);
  expect_rgb(shade(model, kOrigin, phong_eye), glm::dvec3(0));

  // Blinn: N·H is positive for this eye, yet N·L < 0.
  model.blinn = true;
  const glm::dvec3 blinn_eye(0, 0, 10);
  ASSERT_GT(glm::dot(n, glm::normalize(l + glm::normalize(blinn_eye))), 0.1);
  expect_rgb(shade(model, kOrigin, blinn_eye), glm::dvec3(0));
}

TEST(PhongTest, ZeroShininessMeansZeroToTheZeroIsOne) {
  PhongModel model;
  model.material.ks = glm::dvec3(0.5);
  model.lights = {point_light(glm::dvec3(5, 0, 5), glm::dvec3(1), glm::dvec3(1))};  // N·L > 0
  // R = normalize(-1, 0, 1) points away from this eye: max(R·V, 0) = 0.
  const glm::dvec3 eye(10, 0, 0.1);
  model.material.shininess = 0;
  expect_rgb(shade(model, kOrigin, eye), glm::dvec3(0.5));
  model.material.shininess = 1;
  expect_rgb(shade(model, kOrigin, eye), glm::dvec3(0));
  // Still gated on N·L: nothing from a light below.
  model.material.shininess = 0;
  model.lights[0].position = glm::dvec3(5, 0, -5);
  expect_rgb(shade(model, kOrigin, eye), glm::dvec3(0));
}

TEST(PhongTest, TextureServesAsKd) {
  // 2x2 texels; texcoord (0.75, 0.25) is the centre of texel (1, 0).
  const Texture2D texture{
      {TextureLevel{2, 2, {255, 0, 0, 255, 51, 102, 204, 255, 0, 255, 0, 255, 0, 0, 255, 255}}}};
  PhongModel model;
  model.material.diffuse_texture = &texture;
  model.material.diffuse_sampler =
      SamplerParams{Filter::kNearest, Filter::kNearest, Wrap::kClampToEdge, Wrap::kClampToEdge};
  model.lights = {point_light(glm::dvec3(0, 0, 5), glm::dvec3(1, 0.5, 1), glm::dvec3(1))};
  SurfaceSample sample = kOrigin;
  sample.texcoord = glm::dvec2(0.75, 0.25);
  expect_rgb(shade(model, sample, glm::dvec3(0, 0, 1)), glm::dvec3(0.2, 0.2, 0.8));
  model.material.kd = glm::dvec3(0.5, 2.0, 0.25);  // multiplies the texel
  expect_rgb(shade(model, sample, glm::dvec3(0, 0, 1)), glm::dvec3(0.1, 0.4, 0.2));
}

TEST(PhongTest, LightsAddUpUnclamped) {
  PhongModel model;
  model.material.kd = glm::dvec3(1);
  model.lights = {point_light(glm::dvec3(0, 0, 5), glm::dvec3(1), glm::dvec3(1)),
                  point_light(glm::dvec3(0, 0, 1), glm::dvec3(0.75), glm::dvec3(1))};
  expect_rgb(shade(model, kOrigin, glm::dvec3(0, 0, 1)), glm::dvec3(1.75));
}

TEST(PhongTest, TwoSidedLightsTheSideFacingTheEye) {
  PhongModel model;
  model.material.kd = glm::dvec3(1);
  model.lights = {point_light(glm::dvec3(0, 0, -5), glm::dvec3(1), glm::dvec3(1))};
  const glm::dvec3 eye_below(0, 1, -5);
  expect_rgb(shade(model, kOrigin, eye_below), glm::dvec3(0));  // N faces away from the light
  model.two_sided = true;
  expect_rgb(shade(model, kOrigin, eye_below), glm::dvec3(1));
  // Seen from above, two-sided changes nothing.
  expect_rgb(shade(model, kOrigin, glm::dvec3(0, 1, 5)), glm::dvec3(0));
}

TEST(PhongTest, RejectsNegativeExponents) {
  PhongModel model;
  model.material.ks = glm::dvec3(1);
  model.material.shininess = -1;
  EXPECT_THROW(shade(model, kOrigin, glm::dvec3(0, 0, 1)), std::invalid_argument);
  model.material.shininess = 1;
  Light spot;
  spot.type = Light::Type::kSpot;
  spot.spot_exponent = -2;
  model.lights = {spot};
  EXPECT_THROW(shade(model, kOrigin, glm::dvec3(0, 0, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace fragcheck::reference
