// Hostile and broken scene files: each gets a diagnostic naming the scene file and the line
// of the offending field, never a crash or an uncaught exception; harmless oddities (a
// uniform the shaders do not have) are warnings and the render goes on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engines/evaluator_engine.h"
#include "engines/gl_engine.h"
#include "engines/phong_engine.h"
#include "scene/scene.h"

namespace fragcheck {
namespace {

namespace fs = std::filesystem;

/// A fresh directory per test under the gtest temp dir, removed afterwards.
class SceneDir {
 public:
  SceneDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("fragcheck_scene_" + std::string(info->test_suite_name()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~SceneDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  fs::path dir_;
};

const char* kVS = R"(attribute vec4 position;
attribute vec2 texcoord;
varying vec2 v_uv;
void main() { v_uv = texcoord; gl_Position = position; }
)";
const char* kFS = R"(precision mediump float;
uniform vec4 tint;
varying vec2 v_uv;
void main() { gl_FragColor = tint; }
)";
const char* kTexFS = R"(precision mediump float;
uniform sampler2D s_tex0;
varying vec2 v_uv;
void main() { gl_FragColor = texture2D(s_tex0, v_uv); }
)";

std::string checker() { return std::string(FRAGCHECK_SOURCE_DIR) + "/examples/seed/checker.png"; }

/// A small valid scene: a full-screen quad with a uniform colour. `extra` goes in before the
/// closing brace (start it with a comma).
std::string quad_scene(const std::string& extra = "", const std::string& fs = "shader.frag",
                       const std::string& uniforms = "\"tint\": [0.25, 0.5, 0.75, 1.0]") {
  return "{\n"
         "  \"width\": 8,\n"
         "  \"height\": 8,\n"
         "  \"vertex_shader\": \"shader.vert\",\n"
         "  \"fragment_shader\": \"" + fs + "\",\n"
         "  \"geometry\": { \"type\": \"fullscreen_quad\" },\n"
         "  \"uniforms\": { " + uniforms + " }" + extra + "\n"
         "}\n";
}

/// Load (and, when that works, render) a scene; returns whether both worked.
struct Outcome {
  bool loaded = false, rendered = false;
  Diagnostics diags;
  interp::Framebuffer fb;
  std::string log() const { return format_diagnostics(diags); }
  const Diagnostic* first(Severity s) const {
    for (const Diagnostic& d : diags)
      if (d.severity == s) return &d;
    return nullptr;
  }
};

Outcome run(const std::string& scene_path, bool render = true) {
  Outcome o;
  scene::Scene scene;
  EXPECT_NO_THROW(o.loaded = scene::load_scene(scene_path, &scene, &o.diags));
  if (!o.loaded || !render) return o;
  engines::StageTimes t;
  EXPECT_NO_THROW(o.rendered = engines::render_scene(scene, 1, &o.fb, &t, &o.diags));
  return o;
}

/// The first error: in `file`, at `line` (and `column` when non-zero), containing `text`.
void expect_error(const Outcome& o, const std::string& file, int line, const std::string& text, int column = 0) {
  const Diagnostic* e = o.first(Severity::kError);
  ASSERT_NE(e, nullptr) << "no error; diagnostics:\n" << o.log();
  EXPECT_EQ(e->file, file) << o.log();
  EXPECT_EQ(e->line, line) << o.log();
  if (column) {
    EXPECT_EQ(e->column, column) << o.log();
  }
  EXPECT_NE(e->message.find(text), std::string::npos) << "wanted \"" << text << "\" in:\n" << o.log();
}

// ---- valid scenes ---------------------------------------------------------------------------

TEST(SceneRender, SmallQuadRenders) {
  SceneDir d;
  d.write("shader.vert", kVS);
  d.write("shader.frag", kFS);
  Outcome o = run(d.write("scene.json", quad_scene()));
  ASSERT_TRUE(o.rendered) << o.log();
  EXPECT_TRUE(o.diags.empty()) << o.log();
  EXPECT_EQ(o.fb.width, 8);
  EXPECT_EQ(o.fb.pixel(3, 3)[1], 0.5f);
}

TEST(SceneRender, PrecisionFieldChoosesThePolicy) {
  // tint is a mediump uniform: 0.1 reaches the framebuffer as binary16's 0.1 under fp16.
  SceneDir d;
  d.write("shader.vert", kVS);
  d.write("shader.frag", kFS);
  const std::string tint = "\"tint\": [0.1, 0.5, 0.75, 1.0]";
  Outcome fp32 = run(d.write("fp32.json", quad_scene("", "shader.frag", tint)));
  ASSERT_TRUE(fp32.rendered) << fp32.log();
  EXPECT_EQ(fp32.fb.pixel(3, 3)[0], 0.1f);
  Outcome fp16 = run(d.write("fp16.json", quad_scene(",\n  \"precision\": \"fp16\"", "shader.frag", tint)));
  ASSERT_TRUE(fp16.rendered) << fp16.log();
  EXPECT_EQ(fp16.fb.pixel(3, 3)[0], 0.0999755859375f);
}

TEST(SceneLoad, UnknownPrecisionIsAnErrorAtItsLine) {
  SceneDir d;
  d.write("shader.vert", kVS);
  d.write("shader.frag", kFS);
  std::string path = d.write("scene.json", quad_scene(",\n  \"precision\": \"half\""));
  Outcome o = run(path, false);
  EXPECT_FALSE(o.loaded);
  expect_error(o, path, 8, "precision must be one of fp32, fp16, es-min, fp64");
}

TEST(SceneRender, SeedSceneRenders) {
  Outcome o = run(std::string(FRAGCHECK_SOURCE_DIR) + "/examples/seed/scene.json");
  ASSERT_TRUE(o.rendered) << o.log();
  EXPECT_EQ(o.first(Severity::kError), nullptr) << o.log();
}

// ---- the scene file itself ------------------------------------------------------------------

TEST(SceneLoad, MissingSceneFile) {
  SceneDir d;
  Outcome o = run(d.path("nope.json"));
  EXPECT_FALSE(o.loaded);
  expect_error(o, d.path("nope.json"), 0, "cannot read scene file");
}

TEST(SceneLoad, InvalidJsonGivesLineAndColumn) {
  SceneDir d;
  std::string p = d.write("scene.json", "{\n  \"width\": 8,\n  \"height\": 8 oops,\n  \"vertex_shader\": \"a.vert\"\n}\n");
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 3, "invalid JSON", 15);  // the 'o' of oops
}

TEST(SceneLoad, TrailingCommaIsInvalidJson) {
  SceneDir d;
  std::string p = d.write("scene.json", "{\n  \"width\": 8,\n  \"height\": 8,\n}\n");
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 4, "invalid JSON", 1);
}

TEST(SceneLoad, NaNIsInvalidJson) {
  SceneDir d;
  std::string p = d.write("scene.json", quad_scene(",\n  \"clear_color\": [NaN, 0, 0, 1]"));
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 8, "invalid JSON");
}

TEST(SceneLoad, NumberOverflowIsADiagnosticNotAnException) {
  // nlohmann::json throws out_of_range, not parse_error, for 1e400.
  SceneDir d;
  std::string p = d.write("scene.json", quad_scene(",\n  \"clear_color\": [1e400, 0, 0, 1]"));
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 8, "number overflow", 19);
}

TEST(SceneLoad, NotAnObject) {
  SceneDir d;
  std::string p = d.write("scene.json", "[1, 2, 3]\n");
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 0, "must be a JSON object");
}

TEST(SceneLoad, MissingShaderField) {
  SceneDir d;
  std::string p = d.write("scene.json", "{\n  \"width\": 8,\n  \"fragment_shader\": \"a.frag\"\n}\n");
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 0, "missing string field 'vertex_shader'");
}

TEST(SceneLoad, HugeWidthIsRefused) {
  SceneDir d;
  std::string p = d.write("scene.json", "{\n  \"width\": 100000,\n  \"height\": 8\n}\n");
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 2, "'width' is 100000; it must be in 1..16384");
}

TEST(SceneLoad, TooManyPixelsAreRefused) {
  // Each side is within the limit, the product (5 GB of framebuffer) is not.
  SceneDir d;
  std::string p = d.write("scene.json", "{\n  \"width\": 16384,\n  \"height\": 16384\n}\n");
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 2, "more than 16777216 pixels");
}

TEST(SceneLoad, NonIntegerSizesAreRefused) {
  SceneDir d;
  for (const char* v : {"1e10", "\"abc\"", "-5", "0", "12.5", "18446744073709551615"}) {
    std::string p = d.write("scene.json", std::string("{\n  \"width\": 8,\n  \"height\": ") + v + "\n}\n");
    Outcome o = run(p);
    EXPECT_FALSE(o.loaded) << v;
    expect_error(o, p, 3, "'height'");
  }
}

TEST(SceneLoad, MalformedFieldTypesNameTheirField) {
  SceneDir d;
  std::string p = d.write("scene.json", quad_scene(",\n  \"depth_test\": \"yes\""));
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 8, "malformed scene in 'depth_test'");
  p = d.write("scene.json", quad_scene(",\n  \"clear_color\": [0, \"red\", 0, 1]"));
  o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 8, "malformed scene in 'clear_color'");
}

TEST(SceneLoad, UnknownGeometryType) {
  SceneDir d;
  std::string p = d.write("scene.json", "{\n  \"vertex_shader\": \"a.vert\",\n  \"fragment_shader\": \"a.frag\",\n"
                                        "  \"geometry\": { \"type\": \"quads\" }\n}\n");
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 4, "unknown geometry type 'quads'");
}

// ---- geometry -------------------------------------------------------------------------------

std::string triangle_scene(const std::string& attributes, const std::string& indices = "") {
  return "{\n"
         "  \"width\": 8, \"height\": 8,\n"
         "  \"vertex_shader\": \"shader.vert\", \"fragment_shader\": \"shader.frag\",\n"
         "  \"uniforms\": { \"tint\": [1, 1, 1, 1] },\n"
         "  \"geometry\": {\n"
         "    \"type\": \"triangles\",\n"
         "    \"attributes\": {\n" +
         attributes +
         "\n    }" + (indices.empty() ? "" : ",\n    \"indices\": " + indices) +
         "\n  }\n}\n";
}

const char* kPositions = "      \"position\": { \"components\": 2, \"data\": [-1, -1, 1, -1, 0, 1] }";

TEST(SceneLoad, MismatchedVertexCounts) {
  SceneDir d;
  std::string p = d.write("scene.json", triangle_scene(std::string(kPositions) + ",\n"
                                                       "      \"texcoord\": { \"components\": 2, \"data\": [0, 0, 1, 0] }"));
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 9, "attribute 'texcoord' has 2 vertices, others have 3");
}

TEST(SceneLoad, ValuesNotAMultipleOfComponents) {
  SceneDir d;
  std::string p = d.write("scene.json", triangle_scene("      \"position\": { \"components\": 2, \"data\": [-1, -1, 1] }"));
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 8, "has 3 values, not a multiple of its 2 components");
}

TEST(SceneLoad, BadComponents) {
  SceneDir d;
  for (const char* c : {"0", "17", "2.5", "\"two\""}) {
    std::string p = d.write("scene.json", triangle_scene(std::string("      \"position\": { \"components\": ") + c +
                                                         ", \"data\": [-1, -1, 1, -1, 0, 1] }"));
    Outcome o = run(p);
    EXPECT_FALSE(o.loaded) << c;
    expect_error(o, p, 8, "'components'");
  }
}

TEST(SceneLoad, AttributeWithoutData) {
  SceneDir d;
  std::string p = d.write("scene.json", triangle_scene("      \"position\": { \"components\": 2 }"));
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 8, "needs a \"data\" array");
}

TEST(SceneLoad, NonNumericAndHugeAttributeValues) {
  SceneDir d;
  for (const char* v : {"\"x\"", "null", "1e39", "true"}) {
    std::string p = d.write("scene.json", triangle_scene(std::string("      \"position\": { \"components\": 2, \"data\": [-1, -1, 1, -1, 0, ") + v + "] }"));
    Outcome o = run(p);
    EXPECT_FALSE(o.loaded) << v;
    expect_error(o, p, 8, "non-numeric or non-finite");
  }
}

TEST(SceneLoad, BadIndices) {
  SceneDir d;
  struct Case {
    const char* indices;
    const char* text;
  } cases[] = {{"[0, 1, 3]", "index 3 is outside the 3 vertices"},
               {"[0, -1, 2]", "index -1 is outside"},
               {"[0, 1.5, 2]", "index 1.5 is not an integer"},
               {"[0, \"1\", 2]", "is not an integer"},
               {"[0, 1, 99999999999999999999]", "is not an integer"},
               {"[0, 1, 18446744073709551615]", "is outside the 3 vertices"},
               {"7", "indices must be an array"}};
  for (const Case& c : cases) {
    std::string p = d.write("scene.json", triangle_scene(kPositions, c.indices));
    Outcome o = run(p);
    EXPECT_FALSE(o.loaded) << c.indices;
    expect_error(o, p, 10, c.text);
  }
}

TEST(SceneRender, IndicesNotAMultipleOfThreeDrawWholeTriangles) {
  SceneDir d;
  d.write("shader.vert", kVS);
  d.write("shader.frag", kFS);
  Outcome o = run(d.write("scene.json", triangle_scene(kPositions, "[0, 1, 2, 0]")));
  EXPECT_TRUE(o.rendered) << o.log();
}

TEST(SceneRender, NaNPositionsFromTheVertexShaderDoNotCrash) {
  // JSON cannot hold NaN; a vertex shader can make one (0/0 at run time). Such triangles are
  // dropped or clipped away; the render must come back either way.
  SceneDir d;
  d.write("shader.vert", R"(attribute vec4 position;
attribute vec2 texcoord;
uniform float zero;
varying vec2 v_uv;
void main() { v_uv = texcoord; gl_Position = vec4(position.xy * (zero / zero), position.zw / zero); }
)");
  d.write("shader.frag", kFS);
  Outcome o = run(d.write("scene.json", quad_scene("", "shader.frag", "\"zero\": 0, \"tint\": [1, 1, 1, 1]")));
  EXPECT_TRUE(o.loaded) << o.log();
  // Nothing is covered: the framebuffer keeps the clear colour.
  if (o.rendered) {
    EXPECT_EQ(o.fb.pixel(4, 4)[0], 0.0f) << o.log();
  }
}

TEST(SceneRender, HugeAndInfinitePositionsDoNotCrash) {
  SceneDir d;
  d.write("shader.vert", R"(attribute vec4 position;
attribute vec2 texcoord;
uniform float big;
varying vec2 v_uv;
void main() { v_uv = texcoord; gl_Position = vec4(position.xy * big, 0.0, 1.0); }
)");
  d.write("shader.frag", kFS);
  for (const char* big : {"3e38", "1e20", "-1e30", "1e-30"}) {
    Outcome o = run(d.write("scene.json", quad_scene("", "shader.frag", std::string("\"big\": ") + big + ", \"tint\": [1, 1, 1, 1]")));
    EXPECT_TRUE(o.loaded) << big << o.log();
  }
}

// ---- shaders, uniforms, textures ------------------------------------------------------------

TEST(SceneRender, MissingShaderFile) {
  SceneDir d;
  d.write("shader.vert", kVS);
  std::string p = d.write("scene.json", quad_scene("", "missing.frag"));
  Outcome o = run(p);
  EXPECT_TRUE(o.loaded);
  EXPECT_FALSE(o.rendered);
  expect_error(o, p, 5, "cannot read fragment shader '" + d.path("missing.frag") + "'");
}

TEST(SceneRender, ShaderErrorsNameTheShaderFile) {
  SceneDir d;
  d.write("shader.vert", kVS);
  std::string fs = d.write("shader.frag", "precision mediump float;\nvoid main() {\n  gl_FragColor = vec4(missing);\n}\n");
  Outcome o = run(d.write("scene.json", quad_scene()));
  EXPECT_FALSE(o.rendered);
  expect_error(o, fs, 3, "'missing' : undeclared identifier", 23);
}

TEST(SceneRender, UnknownUniformWarnsAndRenders) {
  SceneDir d;
  d.write("shader.vert", kVS);
  d.write("shader.frag", kFS);
  std::string p = d.write("scene.json", quad_scene("", "shader.frag", "\"no_such_uniform\": 3, \"tint\": [0.25, 0.5, 0.75, 1.0]"));
  Outcome o = run(p);
  ASSERT_TRUE(o.rendered) << o.log();
  const Diagnostic* w = o.first(Severity::kWarning);
  ASSERT_NE(w, nullptr) << o.log();
  EXPECT_EQ(w->file, p);
  EXPECT_EQ(w->line, 7);
  EXPECT_NE(w->message.find("'no_such_uniform' is not declared"), std::string::npos) << o.log();
  EXPECT_EQ(o.fb.pixel(1, 1)[2], 0.75f);
}

TEST(SceneRender, WrongShapeUniformIsAnErrorNamingIt) {
  SceneDir d;
  d.write("shader.vert", kVS);
  d.write("shader.frag", kFS);
  for (const char* v : {"[1, 2, 3]", "{\"x\": 1}", "[1, 2, 3, 4, 5]", "null"}) {
    std::string p = d.write("scene.json", quad_scene("", "shader.frag", std::string("\"tint\": ") + v));
    Outcome o = run(p);
    EXPECT_FALSE(o.rendered) << v;
    expect_error(o, p, 7, "uniform 'tint' (vec4): expected 4 number(s) for vec4");
  }
  // A string is a binding to scene data (scene-format.md); an unknown one is named.
  std::string p = d.write("scene.json", quad_scene("", "shader.frag", "\"tint\": \"blue\""));
  Outcome o = run(p);
  EXPECT_FALSE(o.rendered);
  expect_error(o, p, 7, "uniform 'tint': unknown binding 'blue'");
}

std::string texture_scene(const std::string& sampler) {
  return "{\n"
         "  \"width\": 8, \"height\": 8,\n"
         "  \"vertex_shader\": \"shader.vert\", \"fragment_shader\": \"shader.frag\",\n"
         "  \"geometry\": { \"type\": \"fullscreen_quad\" },\n"
         "  \"samplers\": {\n"
         "    \"s_tex0\": " + sampler + "\n"
         "  }\n}\n";
}

TEST(SceneRender, TextureSceneRenders) {
  SceneDir d;
  d.write("shader.vert", kVS);
  d.write("shader.frag", kTexFS);
  Outcome o = run(d.write("scene.json", texture_scene("{ \"image\": \"" + checker() + "\", \"min_filter\": \"nearest\" }")));
  EXPECT_TRUE(o.rendered) << o.log();
}

TEST(SceneRender, MissingTextureImage) {
  SceneDir d;
  d.write("shader.vert", kVS);
  d.write("shader.frag", kTexFS);
  std::string p = d.write("scene.json", texture_scene("{ \"image\": \"nowhere.png\" }"));
  Outcome o = run(p);
  EXPECT_TRUE(o.loaded);
  EXPECT_FALSE(o.rendered);
  expect_error(o, p, 6, "samplers.s_tex0.image: cannot read image '" + d.path("nowhere.png") + "'");
}

TEST(SceneRender, ImageThatIsNotAnImage) {
  SceneDir d;
  d.write("shader.vert", kVS);
  d.write("shader.frag", kTexFS);
  d.write("fake.png", "this is not a PNG file at all");
  std::string p = d.write("scene.json", texture_scene("{ \"image\": \"fake.png\" }"));
  Outcome o = run(p);
  EXPECT_FALSE(o.rendered);
  expect_error(o, p, 6, "samplers.s_tex0.image: cannot");
}

TEST(SceneRender, UnusedSamplerImageIsNotLoaded) {
  // The shader never samples s_tex0: a missing image is no error.
  SceneDir d;
  d.write("shader.vert", kVS);
  d.write("shader.frag", "precision mediump float;\nuniform sampler2D s_tex0;\nvoid main() { gl_FragColor = vec4(1.0); }\n");
  Outcome o = run(d.write("scene.json", texture_scene("{ \"image\": \"nowhere.png\" }")));
  EXPECT_TRUE(o.rendered) << o.log();
}

TEST(SceneLoad, UnknownFilterAndWrapNames) {
  SceneDir d;
  struct Case {
    const char* sampler;
    int line;
    const char* text;
  } cases[] = {
      {"{ \"image\": \"a.png\",\n      \"min_filter\": \"bilinear\" }", 7, "samplers.s_tex0.min_filter: unknown filter \"bilinear\""},
      {"{ \"image\": \"a.png\",\n\n      \"mag_filter\": \"trilinear\" }", 8, "unknown filter \"trilinear\""},
      {"{ \"image\": \"a.png\",\n      \"wrap_s\": \"clamp\" }", 7, "unknown wrap mode \"clamp\" (repeat, clamp_to_edge, mirrored_repeat)"},
      {"{ \"image\": \"a.png\",\n      \"wrap_t\": 3 }", 7, "unknown wrap mode 3"},
      {"{ \"image\": \"a.png\",\n      \"min_filter\": null }", 7, "unknown filter null"},
      {"{ \"min_filter\": \"linear\" }", 6, "samplers.s_tex0: needs a texel source: one of image, faces, layers, levels or pattern"},
      {"\"checker.png\"", 6, "samplers.s_tex0: needs an object with one texel source"},
  };
  for (const Case& c : cases) {
    std::string p = d.write("scene.json", texture_scene(c.sampler));
    Outcome o = run(p);
    EXPECT_FALSE(o.loaded) << c.sampler;
    expect_error(o, p, c.line, c.text);
  }
}

TEST(SceneLoad, FilterErrorPointsAtTheRightSampler) {
  // "min_filter" occurs in both samplers: the error's line is the second one's.
  SceneDir d;
  std::string p = d.write("scene.json",
                          "{\n  \"vertex_shader\": \"a.vert\", \"fragment_shader\": \"a.frag\",\n"
                          "  \"samplers\": {\n"
                          "    \"a\": { \"image\": \"x.png\", \"min_filter\": \"linear\" },\n"
                          "    \"b\": { \"image\": \"x.png\", \"min_filter\": \"fuzzy\" }\n"
                          "  }\n}\n");
  Outcome o = run(p);
  EXPECT_FALSE(o.loaded);
  expect_error(o, p, 5, "samplers.b.min_filter: unknown filter \"fuzzy\"");
}

TEST(SceneRender, MoreSamplersThanTextureUnits) {
  // 33 sampled textures, one more than kMaxTextureUnits (glslang accepts them): the scene
  // refuses the 33rd, in name order t9, instead of writing past the unit table.
  SceneDir d;
  d.write("shader.vert", kVS);
  std::string fs = "precision mediump float;\nvarying vec2 v_uv;\n";
  std::string sum = "vec4(0.0)";
  std::string samplers;
  for (int k = 0; k < 33; ++k) {
    fs += "uniform sampler2D t" + std::to_string(k) + ";\n";
    sum += " + texture2D(t" + std::to_string(k) + ", v_uv)";
    samplers += std::string(k ? ",\n" : "") + "    \"t" + std::to_string(k) + "\": { \"image\": \"" + checker() + "\" }";
  }
  fs += "void main() { gl_FragColor = " + sum + "; }\n";
  d.write("shader.frag", fs);
  std::string p = d.write("scene.json", "{\n  \"width\": 8, \"height\": 8,\n"
                                        "  \"vertex_shader\": \"shader.vert\", \"fragment_shader\": \"shader.frag\",\n"
                                        "  \"geometry\": { \"type\": \"fullscreen_quad\" },\n"
                                        "  \"samplers\": {\n" + samplers + "\n  }\n}\n");
  Outcome o = run(p);
  EXPECT_FALSE(o.rendered);
  expect_error(o, p, 15, "more than 32 samplers are used; sampler 't9' has no texture unit");
}

TEST(SceneRender, EndlessLoopEndsWithABudgetError) {
  // The default budget (no scene setting): the render ends, with the loop's line.
  SceneDir d;
  d.write("shader.vert", kVS);
  std::string fs = d.write("shader.frag", "precision mediump float;\nuniform vec4 tint;\nvoid main() {\n"
                                          "  vec4 c = tint;\n  while (c.x >= 0.0) { c.y += 1.0; }\n"
                                          "  gl_FragColor = c;\n}\n");
  Outcome o = run(d.write("scene.json", quad_scene()));
  EXPECT_FALSE(o.rendered);
  expect_error(o, fs, 5, "endless loop?");
}

}  // namespace
}  // namespace fragcheck
