// The scene file's world: camera, model transform, lights, material, derived uniform bindings
// and generated geometry, checked through what the engines receive; the interpreter's input
// capture; and the Phong oracle engines against the interpreter on the bundled examples.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "compare/metrics.h"
#include "engines/evaluator_engine.h"
#include "engines/gl_engine.h"
#include "engines/phong_engine.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"
#include "reference/mesa/osmesa_renderer.h"

namespace fragcheck {
namespace {

namespace fs = std::filesystem;

class WorldDir {
 public:
  WorldDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("fragcheck_world_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~WorldDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream((dir_ / name).string(), std::ios::binary) << text;
    return (dir_ / name).string();
  }

 private:
  fs::path dir_;
};

const char* kVS = R"(#version 100
uniform mat4 u_mvp;
uniform mat4 u_model;
uniform mat3 u_nm;
attribute vec3 position;
attribute vec3 normal;
varying vec3 v_worldpos;
varying vec3 v_normal;
void main() {
  v_worldpos = (u_model * vec4(position, 1.0)).xyz;
  v_normal = u_nm * normal;
  gl_Position = u_mvp * vec4(position, 1.0);
}
)";
const char* kFS = R"(#version 100
precision highp float;
uniform vec3 u_light;
uniform vec3 u_kd;
varying vec3 v_worldpos;
varying vec3 v_normal;
void main() {
  vec3 n = normalize(v_normal);
  vec3 l = normalize(u_light - v_worldpos);
  gl_FragColor = vec4(u_kd * max(dot(n, l), 0.0), 1.0);
}
)";

std::string world_scene(const std::string& geometry, const std::string& uniforms_extra = "") {
  return R"({
  "width": 32, "height": 32,
  "vertex_shader": "w.vert", "fragment_shader": "w.frag",
  "depth_test": true, "cull": "back",
  "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fovy": 40, "near": 1, "far": 10},
  "model": {"translate": [0.1, 0, 0], "rotate": [30, 0, 1, 0], "scale": 0.9},
  "geometry": )" + geometry + R"(,
  "lights": [{"position": [2, 3, 4], "diffuse": [1, 1, 1]}],
  "material": {"diffuse": [0.8, 0.5, 0.2]},
  "uniforms": {"u_mvp": "model_view_projection", "u_model": "model", "u_nm": "normal_matrix",
               "u_light": "light[0].position", "u_kd": "material.diffuse")" + uniforms_extra + R"(}
})";
}

struct Loaded {
  bool ok = false;
  scene::Scene scene;
  scene::PreparedScene prepared;
  Diagnostics diags;
};

void load(const WorldDir& dir, const std::string& scene_text, Loaded* out) {
  dir.write("w.vert", kVS);
  dir.write("w.frag", kFS);
  std::string path = dir.write("scene.json", scene_text);
  out->ok = scene::load_scene(path, &out->scene, &out->diags) &&
            scene::prepare_scene(out->scene, &out->prepared, &out->diags);
}

const scene::PreparedUniform* find(const scene::PreparedScene& p, const std::string& name) {
  for (const auto& u : p.uniforms)
    if (u.name == name) return &u;
  return nullptr;
}

TEST(SceneWorld, CameraModelAndBindingsReachTheUniforms) {
  WorldDir dir;
  Loaded l;
  load(dir, world_scene(R"({"type": "sphere", "radius": 1, "tessellation": 16})"), &l);
  ASSERT_TRUE(l.ok) << format_diagnostics(l.diags);
  glm::dmat4 view = glm::lookAt(glm::dvec3(0, 0, 4), glm::dvec3(0), glm::dvec3(0, 1, 0));
  glm::dmat4 proj = glm::perspective(glm::radians(40.0), 1.0, 1.0, 10.0);
  glm::dmat4 model = glm::translate(glm::dmat4(1), glm::dvec3(0.1, 0, 0)) *
                     glm::rotate(glm::dmat4(1), glm::radians(30.0), glm::dvec3(0, 1, 0)) *
                     glm::scale(glm::dmat4(1), glm::dvec3(0.9));
  glm::dmat4 mvp = proj * view * model;
  const auto* u = find(l.prepared, "u_mvp");
  ASSERT_NE(u, nullptr);
  ASSERT_EQ(u->values.size(), 16u);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(u->values[size_t(c * 4 + r)], mvp[c][r], 1e-12);
  const auto* nm = find(l.prepared, "u_nm");
  ASSERT_NE(nm, nullptr);
  ASSERT_EQ(nm->values.size(), 9u);
  // A rotation with uniform scale: the normal matrix is the rotation divided by the scale.
  EXPECT_NEAR(nm->values[0], std::cos(glm::radians(30.0)) / 0.9, 1e-12);
  const auto* light = find(l.prepared, "u_light");
  ASSERT_NE(light, nullptr);
  EXPECT_EQ(light->values, (std::vector<double>{2, 3, 4}));
  EXPECT_EQ(l.scene.camera.eye, glm::dvec3(0, 0, 4));
  EXPECT_EQ(l.scene.shape.kind, scene::AnalyticShape::Kind::kSphere);
  // 16 slices x 8 stacks, the two pole rows' degenerate triangles left out.
  EXPECT_EQ(l.scene.indices.size() / 3, size_t(16 * 8 * 2 - 2 * 16));
}

TEST(SceneWorld, BindingErrorsNameTheField) {
  WorldDir dir;
  {
    Loaded l;  // a vec3 uniform bound to a matrix
    std::string s = world_scene(R"({"type": "sphere"})");
    s.replace(s.find("\"u_light\": \"light[0].position\""), 30, "\"u_light\": \"model\"          ");
    load(dir, s, &l);
    EXPECT_FALSE(l.ok);
    EXPECT_NE(format_diagnostics(l.diags).find("uniform 'u_light' is vec3 but 'model' gives 16 float(s)"),
              std::string::npos)
        << format_diagnostics(l.diags);
  }
  {
    Loaded l;  // light index out of range
    std::string s = world_scene(R"({"type": "sphere"})");
    s.replace(s.find("light[0].position"), 17, "light[3].position");
    load(dir, s, &l);
    EXPECT_FALSE(l.ok);
    EXPECT_NE(format_diagnostics(l.diags).find("names light 3 but the scene has 1 light(s)"), std::string::npos)
        << format_diagnostics(l.diags);
    EXPECT_NE(format_diagnostics(l.diags).find("scene.json:"), std::string::npos);
  }
  {
    Loaded l;  // an unknown binding
    std::string s = world_scene(R"({"type": "sphere"})");
    s.replace(s.find("\"model_view_projection\""), 23, "\"model_view_projektion\"");
    load(dir, s, &l);
    EXPECT_FALSE(l.ok);
    EXPECT_NE(format_diagnostics(l.diags).find("unknown binding 'model_view_projektion'"), std::string::npos);
  }
  {
    Loaded l;  // a uniform the shaders do not have: a warning, and the scene still prepares
    load(dir, world_scene(R"({"type": "sphere"})", R"(, "u_missing": [1, 2])"), &l);
    EXPECT_TRUE(l.ok) << format_diagnostics(l.diags);
    EXPECT_NE(format_diagnostics(l.diags).find("warning: uniform 'u_missing' is not declared"), std::string::npos);
  }
}

TEST(SceneWorld, BadWorldFieldsAreErrors) {
  WorldDir dir;
  struct Case {
    std::string from, to, message;
  } cases[] = {
      {R"("fovy": 40)", R"("fovy": 190)", "camera.fovy must be below 180"},
      {R"("far": 10)", R"("far": 0.5)", "camera.far must be greater than camera.near"},
      {R"("scale": 0.9)", R"("scale": "big")", "'scale' must be 3 finite numbers"},
      {R"("rotate": [30, 0, 1, 0])", R"("rotate": [30, 0, 0, 0])", "non-zero axis"},
      {R"("diffuse": [1, 1, 1])", R"("diffuse": [1, 1])", "'diffuse' must be 3 finite numbers"},
      {R"("position": [2, 3, 4])", R"("position": [2, 3, 4], "type": "laser")", "point, directional or spot"},
  };
  for (const Case& c : cases) {
    Loaded l;
    std::string s = world_scene(R"({"type": "sphere"})");
    size_t at = s.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    s.replace(at, c.from.size(), c.to);
    load(dir, s, &l);
    EXPECT_FALSE(l.ok) << c.to;
    EXPECT_NE(format_diagnostics(l.diags).find(c.message), std::string::npos)
        << c.to << "\n" << format_diagnostics(l.diags);
  }
}

TEST(SceneWorld, GeneratedGeometryErrors) {
  WorldDir dir;
  for (auto [geometry, message] : std::vector<std::pair<std::string, std::string>>{
           {R"({"type": "sphere", "radius": -1})", "'radius' is -1; it must be positive"},
           {R"({"type": "sphere", "tessellation": 2})", "'tessellation' is 2"},
           {R"({"type": "torus", "major_radius": 0.2, "minor_radius": 0.5})", "geometry (torus)"},
           {R"({"type": "obj", "file": "missing.obj"})", "missing.obj"},
           {R"({"type": "cube"})", "unknown geometry type 'cube'"},
       }) {
    Loaded l;
    load(dir, world_scene(geometry), &l);
    EXPECT_FALSE(l.ok) << geometry;
    EXPECT_NE(format_diagnostics(l.diags).find(message), std::string::npos)
        << geometry << "\n" << format_diagnostics(l.diags);
  }
  Loaded l;  // an OBJ with a bad index names its file and line
  dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  load(dir, world_scene(R"({"type": "obj", "file": "bad.obj"})"), &l);
  EXPECT_FALSE(l.ok);
  EXPECT_NE(format_diagnostics(l.diags).find("bad.obj:4"), std::string::npos) << format_diagnostics(l.diags);
}

TEST(SceneWorld, ObjMeshRendersWithSmoothNormals) {
  WorldDir dir;
  dir.write("quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
  Loaded l;
  load(dir, world_scene(R"({"type": "obj", "file": "quad.obj"})"), &l);
  ASSERT_TRUE(l.ok) << format_diagnostics(l.diags);
  EXPECT_EQ(l.scene.indices.size(), 6u);
  engines::EngineRun r = engines::run_interpreter(l.scene, l.prepared, 1, nullptr);
  ASSERT_TRUE(r.ok) << r.error;
  size_t covered = 0;
  for (uint8_t c : r.image.covered) covered += c;
  EXPECT_GT(covered, 100u);
}

TEST(SceneWorld, CaptureRecordsTheInputsTheShaderReceived) {
  WorldDir dir;
  Loaded l;
  load(dir, world_scene(R"({"type": "sphere", "tessellation": 16})"), &l);
  ASSERT_TRUE(l.ok) << format_diagnostics(l.diags);
  interp::FragmentCapture cap;
  cap.inputs = {"v_worldpos", "v_normal"};
  engines::EngineRun r = engines::run_interpreter(l.scene, l.prepared, 1, &cap);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(cap.stride, 6u);
  EXPECT_EQ(cap.covered, r.image.covered);
  // Every captured position lies on (the tessellation of) the transformed unit sphere.
  glm::dvec3 centre(0.1, 0, 0);
  size_t n = 0;
  for (int y = 0; y < cap.height; ++y)
    for (int x = 0; x < cap.width; ++x) {
      if (!cap.covered[size_t(y) * cap.width + x]) continue;
      const float* p = cap.at(x, y);
      double d = glm::length(glm::dvec3(p[0], p[1], p[2]) - centre);
      EXPECT_LE(d, 0.9 + 1e-5);
      EXPECT_GE(d, 0.9 * std::cos(M_PI / 8) - 1e-5);  // the deepest chord of a 16-segment sphere
      ++n;
    }
  EXPECT_GT(n, 200u);
  // An input the shader does not read cannot be captured: the draw says so.
  interp::FragmentCapture bad;
  bad.inputs = {"v_texcoord"};
  interp::Framebuffer fb;
  interp::DrawResult d = engines::draw_with_interpreter(l.scene, l.prepared, 1, &bad, &fb);
  EXPECT_FALSE(d.ok);
  EXPECT_NE(format_diagnostics(d.diagnostics).find("'v_texcoord' is not read"), std::string::npos);
}

TEST(SceneWorld, PhongOracleOnInterpolatedInputsMatchesTheInterpreter) {
  WorldDir dir;
  Loaded l;
  load(dir, world_scene(R"({"type": "sphere", "tessellation": 24})"), &l);
  ASSERT_TRUE(l.ok) << format_diagnostics(l.diags);
  interp::FragmentCapture cap;
  cap.inputs = engines::phong_capture_inputs(l.scene);
  engines::EngineRun interp = engines::run_interpreter(l.scene, l.prepared, 1, &cap);
  ASSERT_TRUE(interp.ok);
  engines::EngineRun phong = engines::run_phong_interpolated(l.scene, l.prepared, cap);
  ASSERT_TRUE(phong.ok) << phong.error;
  compare::Tolerance tol;
  tol.abs = 1e-5;
  compare::CompareReport c = compare::compare_images(interp.image, phong.image, tol);
  EXPECT_GT(c.compared, 300u);
  EXPECT_EQ(c.only_test + c.only_reference, 0u);
  EXPECT_LT(c.max_abs, 1e-5);
  EXPECT_EQ(c.over_tolerance, 0u);
  // The ray-cast mode sees the true sphere: close, but the tessellation shows at the rim.
  engines::EngineRun ray = engines::run_phong_raycast(l.scene, l.prepared);
  ASSERT_TRUE(ray.ok) << ray.error;
  compare::CompareReport cr = compare::compare_images(interp.image, ray.image, compare::Tolerance{});
  EXPECT_GT(cr.compared, 300u);
  EXPECT_LT(cr.rmse, 0.05);
  EXPECT_GT(cr.max_abs, 1e-4);  // not identical: the oracle is not the engine
}

TEST(SceneWorld, BundledPhongExamplesMatchTheOracleInFloat) {
  for (const char* name : {"phong", "textured-sphere"}) {
    scene::Scene scene;
    scene::PreparedScene prepared;
    Diagnostics diags;
    std::string path = std::string(FRAGCHECK_SOURCE_DIR) + "/examples/" + name + "/scene.json";
    ASSERT_TRUE(scene::load_scene(path, &scene, &diags)) << format_diagnostics(diags);
    ASSERT_TRUE(scene::prepare_scene(scene, &prepared, &diags)) << format_diagnostics(diags);
    interp::FragmentCapture cap;
    cap.inputs = engines::phong_capture_inputs(scene);
    engines::EngineRun interp = engines::run_interpreter(scene, prepared, 1, &cap);
    ASSERT_TRUE(interp.ok) << interp.error;
    engines::EngineRun phong = engines::run_phong_interpolated(scene, prepared, cap);
    ASSERT_TRUE(phong.ok) << phong.error;
    compare::CompareReport c = compare::compare_images(interp.image, phong.image, compare::Tolerance{});
    EXPECT_LT(c.max_abs, 1e-5) << name;
    EXPECT_EQ(c.max_rgba8_steps <= 1, true) << name;
  }
}

/// The bar for the bundled examples: the interpreter's RGBA8 output within one step of
/// softpipe's (an fp32 GL implementation) on at least 99.9 % of the pixels both cover.
TEST(SceneWorld, BundledExamplesAgreeWithSoftpipe) {
  reference::OsmesaOptions o;
  o.driver = reference::OsmesaOptions::Driver::kSoftpipe;
  o.worker_path = FRAGCHECK_MESA_WORKER;
  o.timeout_seconds = 120;
  auto softpipe = reference::make_osmesa_renderer(o);
  for (const char* name : {"phong", "gouraud", "textured-sphere"}) {
    scene::Scene scene;
    scene::PreparedScene prepared;
    Diagnostics diags;
    std::string path = std::string(FRAGCHECK_SOURCE_DIR) + "/examples/" + name + "/scene.json";
    ASSERT_TRUE(scene::load_scene(path, &scene, &diags)) << format_diagnostics(diags);
    ASSERT_TRUE(scene::prepare_scene(scene, &prepared, &diags)) << format_diagnostics(diags);
    engines::EngineRun interp = engines::run_interpreter(scene, prepared, 1, nullptr);
    ASSERT_TRUE(interp.ok) << interp.error;
    engines::EngineRun mesa = engines::run_gl(*softpipe, scene, prepared);
    ASSERT_TRUE(mesa.ok) << mesa.error;
    compare::CompareReport c = compare::compare_images(interp.image, mesa.image, compare::Tolerance{});
    EXPECT_GT(c.compared, 20000u) << name;
    EXPECT_GE(1.0 - c.fraction_over, 0.999) << name << ": " << compare::summary_line(c);
    // Both rasterize by GL's rules: only a handful of pixels on shared edges may differ.
    EXPECT_LT(c.only_test + c.only_reference, c.compared / 1000 + 5) << name;
  }
}

}  // namespace
}  // namespace fragcheck
