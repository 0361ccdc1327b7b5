// The scene file's stiff-case generators (scene/load_stiff.cpp, docs/scene-format.md): each
// moves the camera, the lights and the model as documented, the picture of exact arithmetic
// is kept where it says so, and bad values are errors naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "compare/metrics.h"
#include "engines/evaluator_engine.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"

namespace fragcheck {
namespace {

namespace fs = std::filesystem;

std::string scene_text(const std::string& stiff, const std::string& camera =
                                                      R"("camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0], "fovy": 40, "near": 1, "far": 10})") {
  return R"({
  "width": 24, "height": 24,
  "vertex_shader": ")" + std::string(FRAGCHECK_SOURCE_DIR) + R"(/examples/phong/phong.vert",
  "fragment_shader": ")" + std::string(FRAGCHECK_SOURCE_DIR) + R"(/examples/phong/phong.frag",
  )" + camera + R"(,
  "geometry": {"type": "sphere", "radius": 1, "tessellation": 16, "attributes": {"texcoord": null}},
  "lights": [{"position": [2, 3, 4], "attenuation": [1, 0, 0]}],
  "material": {"ambient": [0.1, 0.1, 0.1], "diffuse": [0.8, 0.5, 0.2], "specular": [0.5, 0.5, 0.5], "shininess": 16},
  "uniforms": {
    "u_model": "model", "u_view_projection": "view_projection", "u_normal_matrix": "normal_matrix",
    "u_eye": "eye_position", "u_ambient_light": "ambient_light",
    "u_light_pos": "light[0].position", "u_light_diffuse": "light[0].diffuse",
    "u_light_specular": "light[0].specular", "u_attenuation": "light[0].attenuation",
    "u_ka": "material.ambient", "u_kd": "material.diffuse", "u_ks": "material.specular",
    "u_shininess": "material.shininess"
  })" + (stiff.empty() ? std::string() : ",\n  \"stiff\": " + stiff) + R"(
})";
}

bool load(const std::string& text, scene::Scene* out, Diagnostics* diags) {
  const fs::path path = fs::path(::testing::TempDir()) /
                        ("fragcheck_stiff_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".json");
  std::ofstream(path.string(), std::ios::binary) << text;
  bool ok = scene::load_scene(path.string(), out, diags);
  fs::remove(path);
  return ok;
}

scene::Scene loaded(const std::string& stiff) {
  scene::Scene s;
  Diagnostics d;
  EXPECT_TRUE(load(scene_text(stiff), &s, &d)) << format_diagnostics(d);
  return s;
}

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tol) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol) << k;
}

TEST(StiffCases, WorldOffsetMovesEverythingTogether) {
  scene::Scene s = loaded(R"({"world_offset": [1e6, -5, 2]})");
  const glm::dvec3 o(1e6, -5, 2);
  expect_near(s.camera.eye, glm::dvec3(0, 0, 4) + o, 0);
  expect_near(s.camera.target, o, 0);
  expect_near(s.lights[0].position, glm::dvec3(2, 3, 4) + o, 0);
  expect_near(glm::dvec3(s.model[3]), o, 0);
  // The view of the moved world is the old view: a model point lands where it did.
  scene::Scene base = loaded("");
  const glm::dvec4 p(0.3, 0.4, 0.5, 1);
  const glm::dvec4 a = s.camera.projection * s.camera.view * s.model * p;
  const glm::dvec4 b = base.camera.projection * base.camera.view * base.model * p;
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[k] / a[3], b[k] / b[3], 1e-9);
}

TEST(StiffCases, LightAngleIsMeasuredFromTheFacingNormal) {
  for (double deg : {0.0, 45.0, 89.99}) {
    scene::Scene s = loaded("{\"light_angle\": " + std::to_string(deg) + "}");
    const glm::dvec3 l = s.lights[0].position - s.camera.target;
    EXPECT_NEAR(glm::length(l), std::sqrt(4.0 + 9.0 + 16.0), 1e-12);  // the distance is kept
    const double angle = glm::degrees(std::atan2(l.y, l.z));  // acos is ill-conditioned near 0
    EXPECT_NEAR(angle, deg, 1e-9);
    EXPECT_GE(l.y, 0.0);  // turned towards the camera's up
    EXPECT_NEAR(l.x, 0.0, 1e-12);
  }
}

TEST(StiffCases, ViewAngleTurnsTheEyeAboutTheTarget) {
  scene::Scene s = loaded(R"({"view_angle": 80})");
  const glm::dvec3 e = s.camera.eye - s.camera.target;
  EXPECT_NEAR(glm::length(e), 4.0, 1e-12);
  EXPECT_NEAR(glm::degrees(std::atan2(e.x, e.z)), 80.0, 1e-9);
  EXPECT_NEAR(e.y, 0.0, 1e-12);  // about the up axis
  expect_near(s.lights[0].position, glm::dvec3(2, 3, 4), 0);
}

TEST(StiffCases, LightDistanceKeepsTheDirection) {
  for (double d : {1e-4, 1e6}) {
    scene::Scene s = loaded("{\"light_distance\": " + std::to_string(d) + "}");
    expect_near(s.lights[0].position, glm::normalize(glm::dvec3(2, 3, 4)) * d, d * 1e-12);
  }
}

TEST(StiffCases, WorldScaleKeepsTheExactPicture) {
  // Scaled about the target, near and far included: clip-space positions are unchanged (to
  // rounding in double), so the fp64 render of the scaled scene is the fp64 render of the
  // base scene, while binary32 sees subnormal positions.
  scene::Scene s = loaded(R"({"world_scale": 1e-38})");
  scene::Scene base = loaded("");
  EXPECT_NEAR(s.camera.near, 1e-38, 1e-50);
  const glm::dvec4 p(0.3, 0.4, 0.5, 1);
  const glm::dvec4 a = s.camera.projection * s.camera.view * s.model * p;
  const glm::dvec4 b = base.camera.projection * base.camera.view * base.model * p;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k] / a[3], b[k] / b[3], 1e-9);
  expect_near(s.lights[0].position, glm::dvec3(2e-38, 3e-38, 4e-38), 1e-50);
}

TEST(StiffCases, TheGeneratorsReachTheRenderedImage) {
  // An offset of 1000 changes no pixel of a binary64 render beyond rounding, and moves the
  // binary32 one measurably (the point of the generator).
  auto render = [](const std::string& stiff, ir::PrecisionPolicy p) {
    scene::Scene s = loaded(stiff);
    s.precision = p;
    scene::PreparedScene prepared;
    Diagnostics d;
    EXPECT_TRUE(scene::prepare_scene(s, &prepared, &d)) << format_diagnostics(d);
    engines::EngineRun run = engines::run_interpreter(s, prepared, 1, nullptr);
    EXPECT_TRUE(run.ok) << run.error;
    return run.image;
  };
  compare::Tolerance tol;
  compare::CompareReport moved64 = compare::compare_images(render(R"({"world_offset": [1000, 0, 0]})", ir::PrecisionPolicy::kFp64),
                                                           render("", ir::PrecisionPolicy::kFp64), tol);
  compare::CompareReport moved32 = compare::compare_images(render(R"({"world_offset": [1000, 0, 0]})", ir::PrecisionPolicy::kFp32),
                                                           render("", ir::PrecisionPolicy::kFp64), tol);
  EXPECT_LT(moved64.max_abs, 1e-3);
  EXPECT_GT(moved32.rmse, 4 * moved64.rmse);
}

TEST(StiffCases, BadGeneratorsAreErrorsNamingTheField) {
  struct Case {
    std::string stiff, camera, message;
  };
  const std::string cam = R"("camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0]})";
  const std::vector<Case> cases = {
      {R"({"light_angle": 90})", cam, "stiff.light_angle must be in [0, 90) degrees"},
      {R"({"view_angle": -1})", cam, "stiff.view_angle must be in [0, 90) degrees"},
      {R"({"light_distance": 0})", cam, "light_distance"},
      {R"({"world_scale": -2})", cam, "world_scale"},
      {R"({"world_offset": [1, 2]})", cam, "world_offset"},
      {R"({"grazing": 1})", cam, "unknown stiff generator 'grazing'"},
      {R"([1])", cam, "stiff must be an object"},
      {R"({"world_offset": [1, 0, 0]})",
       R"("camera": {"view": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,-4,1], "projection": [1,0,0,0, 0,1,0,0, 0,0,-1,-1, 0,0,-0.2,0]})",
       "needs the look-at form"},
  };
  for (const Case& c : cases) {
    scene::Scene s;
    Diagnostics d;
    EXPECT_FALSE(load(scene_text(c.stiff, c.camera), &s, &d)) << c.stiff;
    const std::string text = format_diagnostics(d);
    EXPECT_NE(text.find(c.message), std::string::npos) << c.stiff << ": " << text;
    EXPECT_NE(text.find(".json:"), std::string::npos) << text;  // file and line
  }
}

}  // namespace
}  // namespace fragcheck
