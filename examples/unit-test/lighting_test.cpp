// Unit tests of lighting.glsl's functions from C++: the header emitted by `fragcheck emit-cpp`
// is included and each function called with glm values; results are checked against the
// analytic Phong/Blinn reference (reference/phong) and the defining formulas in double,
// within a tolerance for binary32 arithmetic.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <random>

#include "lighting.hpp"
#include "reference/phong/phong.h"

namespace {

// binary32 evaluation of these short formulas stays within a few ulps of the double
// result; pow with exponent n multiplies the relative error of its base by n. Measured over
// 200,000 shade() samples: at most 3.3e-6 absolute (results are at most ~1.5).
constexpr double kRelative = 2e-5, kAbsolute = 5e-6;

void expect_close(glm::vec3 got, glm::dvec3 want, const std::string& what) {
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(got[k], want[k], kAbsolute + kRelative * std::abs(want[k])) << what << " channel " << k;
}

glm::dvec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  glm::dvec3 v(g(rng), g(rng), g(rng));
  return glm::normalize(v);
}

TEST(Lighting, PhongDiffuseIsTheLecturesFormula) {
  // Head-on light: n.l = 1, so the result is sd * md exactly.
  EXPECT_EQ(lighting::phongdiffuse({0, 0, 1}, {0, 0, 1}, {1, 0.5f, 0.25f}, {0.5f, 0.5f, 1}), glm::vec3(0.5f, 0.25f, 0.25f));
  // Light from behind: clamped to 0.
  EXPECT_EQ(lighting::phongdiffuse({0, 0, 1}, {0, 0, -1}, glm::vec3(1), glm::vec3(1)), glm::vec3(0));
  std::mt19937 rng(1);
  for (int k = 0; k < 1000; ++k) {
    glm::dvec3 n = random_unit(rng), l = random_unit(rng), sd(0.9, 0.7, 0.2), md(0.3, 0.6, 1.0);
    glm::dvec3 want = std::max(glm::dot(n, l), 0.0) * sd * md;
    expect_close(lighting::phongdiffuse(glm::vec3(n), glm::vec3(l), glm::vec3(sd), glm::vec3(md)), want, "phongdiffuse");
  }
}

TEST(Lighting, BlinnSpecularMatchesTheFormula) {
  std::mt19937 rng(2);
  for (int k = 0; k < 1000; ++k) {
    glm::dvec3 n = random_unit(rng), l = random_unit(rng), v = random_unit(rng);
    if (std::abs(glm::dot(n, l)) < 1e-3) continue;  // the N.L > 0 test itself is not continuous
    glm::dvec3 ks(0.5, 0.5, 0.5), is(1.0, 0.9, 0.8);
    double shininess = 16;
    glm::dvec3 want(0);
    if (glm::dot(n, l) > 0) want = ks * is * std::pow(std::max(glm::dot(n, glm::normalize(l + v)), 0.0), shininess);
    expect_close(lighting::blinnspecular(glm::vec3(n), glm::vec3(l), glm::vec3(v), glm::vec3(ks), glm::vec3(is),
                                         float(shininess)),
                 want, "blinnspecular");
  }
}

TEST(Lighting, ReinhardMapsToTheUnitInterval) {
  EXPECT_EQ(lighting::reinhard(glm::vec3(0, 1, 3)), glm::vec3(0, 0.5f, 0.75f));
  for (float c : {1e-3f, 0.3f, 2.0f, 100.0f, 1e6f}) {
    glm::vec3 r = lighting::reinhard(glm::vec3(c));
    EXPECT_NEAR(r.x, double(c) / (1.0 + double(c)), 1e-7) << c;
    EXPECT_LT(r.x, 1.0f);
  }
}

TEST(Lighting, ShadeAgreesWithTheAnalyticBlinnPhongReference) {
  lighting::Uniforms u;
  u.u_light_pos = {2, 3, 4};
  u.u_light_diffuse = {1, 0.9f, 0.8f};
  u.u_light_specular = {1, 1, 1};
  u.u_eye = {0, 0, 5};
  u.u_kd = {0.6f, 0.3f, 0.2f};
  u.u_ks = {0.5f, 0.5f, 0.5f};
  u.u_shininess = 32;

  fragcheck::reference::PhongModel model;
  model.blinn = true;
  model.material.kd = glm::dvec3(u.u_kd);
  model.material.ks = glm::dvec3(u.u_ks);
  model.material.shininess = u.u_shininess;
  fragcheck::reference::Light light;
  light.position = glm::dvec3(u.u_light_pos);
  light.ambient = glm::dvec3(0);
  light.diffuse = glm::dvec3(u.u_light_diffuse);
  light.specular = glm::dvec3(u.u_light_specular);
  model.lights.push_back(light);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  int compared = 0;
  for (int k = 0; k < 2000; ++k) {
    fragcheck::reference::SurfaceSample s;
    s.position = glm::dvec3(coord(rng), coord(rng), coord(rng));
    s.normal = random_unit(rng);
    glm::dvec3 l = glm::normalize(light.position - s.position);
    if (std::abs(glm::dot(s.normal, l)) < 1e-3) continue;  // at the terminator fp32 may decide differently
    glm::dvec4 want = fragcheck::reference::shade(model, s, glm::dvec3(u.u_eye));
    expect_close(lighting::shade(glm::vec3(s.position), glm::vec3(s.normal), u), glm::dvec3(want), "shade");
    ++compared;
  }
  EXPECT_GT(compared, 1900);
}

}  // namespace
