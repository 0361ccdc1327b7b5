// The texture conformance set's machinery (conformance/texture_cases): case files expand into the
// named variants with their overrides, bad case files give errors naming the field, and the
// runner's verdicts can fail: a texture_case that describes another lookup than the shader
// makes, or a completeness case whose texture is not what it says, fails against the
// reference sampler. The Mesa engines are left out (mesa = false): their agreement is covered
// by running the set itself (ctest texture_conformance).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "compare/metrics.h"
#include "engines/evaluator_engine.h"
#include "scene/prepared_scene.h"
#include "scene/scene.h"
#include "conformance/texture_cases/run_cases.h"

namespace fragcheck::conformance::texture_cases {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class CaseDir {
 public:
  CaseDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("fragcheck_texcase_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("t.vert",
          "#version 300 es\nin vec4 position; in vec2 texcoord; uniform vec2 u_scale; out vec2 v_tc;\n"
          "out float v_sel;\n"
          "void main() { v_tc = texcoord * u_scale - vec2(0.3, 0.2); v_sel = texcoord.x; gl_Position = position; }\n");
    write("t.frag",
          "#version 300 es\nprecision highp float; uniform highp sampler2D s; in vec2 v_tc; out vec4 o;\n"
          "void main() { o = texture(s, v_tc); }\n");
    write("bias.frag",
          "#version 300 es\nprecision highp float; uniform highp sampler2D s; in vec2 v_tc; out vec4 o;\n"
          "void main() { o = texture(s, v_tc, 1.5); }\n");
    write("if.frag",
          "#version 300 es\nprecision highp float; uniform highp sampler2D s; uniform float u_lods[2];\n"
          "in vec2 v_tc; in float v_sel; out vec4 o;\n"
          "void main() { if (v_sel < 0.4) o = textureLod(s, v_tc, u_lods[0]); else o = textureLod(s, v_tc, u_lods[1]); }\n");
  }
  ~CaseDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

 private:
  fs::path dir_;
};

/// A case file around the scene below, with `extra` merged in at the top level.
std::string case_text(const json& texture_case, const json& extra = json::object(),
                      const std::string& frag = "t.frag") {
  json j;
  j["texture_case"] = texture_case;
  j["scene"] = {{"width", 16},
                {"height", 16},
                {"vertex_shader", "t.vert"},
                {"fragment_shader", frag},
                {"geometry", {{"type", "fullscreen_quad"}}},
                {"uniforms", {{"u_scale", {3.0, 3.0}}}},
                {"samplers",
                 {{"s",
                   {{"pattern", {{"kind", "noise"}, {"width", 16}, {"height", 16}, {"seed", 3}}},
                    {"min_filter", "linear_mipmap_linear"},
                    {"mag_filter", "linear"}}}}}};
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  return j.dump(1);
}

const json kPlainLookup = {{"sampler", "s"}, {"lookup", {{"coord", "v_tc"}}}};

std::vector<TextureCaseRow> run(const std::string& file) {
  TextureRunOptions o;
  o.mesa = false;
  std::vector<TextureCaseRow> rows;
  run_texture_case_files({file}, o, &rows);
  return rows;
}

TEST(TextureCase, SetDottedCreatesReplacesIndexesAndRemoves) {
  json j = {{"a", {{"b", 1}}}, {"list", {1, 2, 3}}};
  std::string err;
  ASSERT_TRUE(set_dotted(&j, "a.c.d", 5, &err)) << err;
  EXPECT_EQ(j["a"]["c"]["d"], 5);
  ASSERT_TRUE(set_dotted(&j, "list.1", "x", &err)) << err;
  EXPECT_EQ(j["list"][1], "x");
  ASSERT_TRUE(set_dotted(&j, "a.b", nullptr, &err)) << err;
  EXPECT_FALSE(j["a"].contains("b"));
  EXPECT_FALSE(set_dotted(&j, "list.7", 1, &err));
  EXPECT_NE(err.find("list.7"), std::string::npos);
  EXPECT_FALSE(set_dotted(&j, "a..b", 1, &err));
  EXPECT_FALSE(set_dotted(&j, "a.c.d.e", 1, &err));  // below a number
}

TEST(TextureCase, ExpandsTheMatrixInFileOrderWithExcludesAndRules) {
  CaseDir d;
  // Dimension order as written (not alphabetical), the last dimension fastest.
  std::string text = R"({
    "texture_case": {"sampler": "s", "lookup": {"coord": "v_tc"}},
    "scene": {"width": 8, "height": 8, "samplers": {"s": {"min_filter": "linear"}}},
    "variants": {
      "wrap": {"repeat": {"samplers.s.wrap_s": "repeat"}, "clamp": {"samplers.s.wrap_s": "clamp_to_edge"}},
      "filter": {"nearest": {"samplers.s.min_filter": "nearest"}, "linear": {}, "lml": {"samplers.s.min_filter": "linear_mipmap_linear"}}
    },
    "exclude": [{"wrap": "clamp", "filter": ["nearest", "lml"]}],
    "rules": [{"match": {"filter": "lml"}, "set": {"texture_case.softpipe_differs": "because", "width": 4}}]
  })";
  std::string file = d.write("m.json", text);
  std::vector<TextureCase> cases;
  std::string err;
  ASSERT_TRUE(expand_texture_case_file(file, &cases, &err)) << err;
  std::vector<std::string> names;
  for (const TextureCase& c : cases) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"m.wrap=repeat.filter=nearest", "m.wrap=repeat.filter=linear",
                                             "m.wrap=repeat.filter=lml", "m.wrap=clamp.filter=linear"}));
  EXPECT_EQ(cases[0].scene["samplers"]["s"]["min_filter"], "nearest");
  EXPECT_EQ(cases[1].scene["samplers"]["s"]["min_filter"], "linear");
  EXPECT_EQ(cases[3].scene["samplers"]["s"]["wrap_s"], "clamp_to_edge");
  EXPECT_EQ(cases[2].scene["width"], 4);
  EXPECT_EQ(cases[2].spec.softpipe_differs, "because");
  EXPECT_EQ(cases[1].spec.softpipe_differs, "");
  EXPECT_EQ(cases[1].scene["width"], 8);
}

TEST(TextureCase, BadCaseFilesNameTheField) {
  CaseDir d;
  struct Bad {
    json texture_case;
    const char* needle;
  };
  const Bad bad[] = {
      {{{"sampler", "s"}}, "exactly one of"},
      {{{"sampler", "s"}, {"lookup", {{"coord", "v_tc"}}}, {"lookups", json::array()}}, "exactly one of"},
      {{{"sampler", "s"}, {"lookup", {{"coord", "v_tc"}, {"function", "trilinear"}}}}, "texture_case.lookup.function"},
      {{{"sampler", "s"}, {"lookup", {{"coord", "v_tc"}, {"function", "bias"}}}}, "needs \"bias\""},
      {{{"sampler", "s"}, {"lookup", {{"coord", "v_tc"}, {"offset", {1, 20}}}}}, "offset"},
      {{{"sampler", "s"}, {"lookup", {{"coord", "v_tc"}, {"speed", 1}}}}, "unknown field 'speed'"},
      {{{"sampler", "s"}, {"lookup", {{"texcoord", "v_tc"}}}}, "coord"},
      {{{"sampler", "s"}, {"target", "4d"}, {"lookup", {{"coord", "v_tc"}}}}, "target"},
      {{{"sampler", "s"}, {"expect", "maybe"}, {"lookup", {{"coord", "v_tc"}}}}, "expect"},
  };
  for (const Bad& b : bad) {
    std::string file = d.write("bad.json", case_text(b.texture_case));
    std::vector<TextureCase> cases;
    std::string err;
    EXPECT_FALSE(expand_texture_case_file(file, &cases, &err)) << b.texture_case.dump();
    EXPECT_NE(err.find(b.needle), std::string::npos) << err;
    EXPECT_NE(err.find("bad.json"), std::string::npos) << err;
  }
  std::vector<TextureCase> cases;
  std::string err;
  EXPECT_FALSE(expand_texture_case_file(d.write("v.json", case_text(kPlainLookup, {{"variants", {{"x", {{"a.b", json::object()}}}}}})),
                                        &cases, &err));
  EXPECT_NE(err.find("may not contain '.'"), std::string::npos) << err;
  EXPECT_FALSE(expand_texture_case_file(d.write("nope.json", "{\"scene\": {}}"), &cases, &err));
  EXPECT_FALSE(expand_texture_case_file(d.write("x", "") + ".missing.json", &cases, &err));
  EXPECT_NE(err.find("cannot read"), std::string::npos) << err;
}

TEST(TextureCase, InterpreterMatchesTheReferenceOnMinifiedTrilinear) {
  CaseDir d;
  std::vector<TextureCaseRow> rows = run(d.write("ok.json", case_text(kPlainLookup)));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].outcome, conformance::Outcome::kPass) << rows[0].reason;
  EXPECT_EQ(rows[0].reference.compared, 256u);
  EXPECT_EQ(rows[0].reference.rejected, 0u);
  EXPECT_TRUE(rows[0].engines.empty());
}

TEST(TextureCase, AWrongLookupDescriptionFails) {
  // The shader biases by 1.5 but the case says implicit: the reference samples another level.
  CaseDir d;
  std::vector<TextureCaseRow> rows = run(d.write("wrong.json", case_text(kPlainLookup, json::object(), "bias.frag")));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].outcome, conformance::Outcome::kFail);
  EXPECT_GT(rows[0].reference.rejected, 0u);
  EXPECT_NE(rows[0].reason.find("texture-reference"), std::string::npos) << rows[0].reason;
  // Described correctly it passes.
  json right = {{"sampler", "s"}, {"lookup", {{"coord", "v_tc"}, {"function", "bias"}, {"bias", 1.5}}}};
  rows = run(d.write("right.json", case_text(right, json::object(), "bias.frag")));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].outcome, conformance::Outcome::kPass) << rows[0].reason;
}

TEST(TextureCase, ConditionsPickTheLookupPerPixel) {
  CaseDir d;
  json two = {{"sampler", "s"},
              {"lookups",
               {{{"coord", "v_tc"}, {"function", "lod"}, {"lod", "u_lods[0]"}, {"when", {{"input", "v_sel"}, {"lt", 0.4}}}},
                {{"coord", "v_tc"}, {"function", "lod"}, {"lod", "u_lods[1]"}}}}};
  std::string text = case_text(two, json::object(), "if.frag");
  json j = json::parse(text);
  j["scene"]["uniforms"]["u_lods"] = {0.2, 2.6};
  std::vector<TextureCaseRow> rows = run(d.write("if.json", j.dump()));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].outcome, conformance::Outcome::kPass) << rows[0].reason;
  // Swapping the conditions' lookups must fail: the branches sample different levels.
  j["texture_case"]["lookups"][0]["lod"] = "u_lods[1]";
  j["texture_case"]["lookups"][1]["lod"] = "u_lods[0]";
  rows = run(d.write("swapped.json", j.dump()));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].outcome, conformance::Outcome::kFail);
}

TEST(TextureCase, ExpectChecksCompleteness) {
  CaseDir d;
  json incomplete = kPlainLookup;
  incomplete["expect"] = "incomplete";
  // A full generated chain: complete, so "incomplete" is wrong.
  std::vector<TextureCaseRow> rows = run(d.write("e.json", case_text(incomplete)));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].outcome, conformance::Outcome::kFail);
  EXPECT_NE(rows[0].reason.find("texture_case.expect"), std::string::npos) << rows[0].reason;
  // base_level past the chain (ES 3.0 §3.8.13): incomplete, sampled as (0,0,0,1) by both.
  json j = json::parse(case_text(incomplete));
  j["scene"]["samplers"]["s"]["base_level"] = 9;
  rows = run(d.write("past.json", j.dump()));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].outcome, conformance::Outcome::kPass) << rows[0].reason;
}

TEST(TextureCase, TheVerifierJudgesPixelsOnATexelBoundary) {
  // NEAREST with u = s * 16 exactly on a texel edge at every pixel (offset half a pixel): the
  // texel on either side is an admissible result (a coordinate within fp32 rounding reaches
  // it), any other colour is not.
  CaseDir d;
  json j = json::parse(case_text(kPlainLookup));
  j["scene"]["uniforms"]["u_scale"] = {1.0, 1.0};
  j["scene"]["samplers"]["s"]["min_filter"] = "nearest";
  j["scene"]["samplers"]["s"]["mag_filter"] = "nearest";
  d.write("edge.vert",
          "#version 300 es\nin vec4 position; in vec2 texcoord; out vec2 v_tc;\n"
          "void main() { v_tc = texcoord + vec2(0.03125, 0.0); gl_Position = position; }\n");
  j["scene"]["vertex_shader"] = "edge.vert";
  j["scene"].erase("uniforms");
  std::string file = d.write("edge.json", j.dump());
  engines::TextureCaseSpec spec;
  std::string err;
  ASSERT_TRUE(parse_texture_case_spec(j["texture_case"], &spec, &err)) << err;
  scene::Scene scene;
  Diagnostics diags;
  ASSERT_TRUE(scene::load_scene_json(file, j["scene"].dump(), j["scene"], &scene, &diags));
  scene::PreparedScene prepared;
  ASSERT_TRUE(scene::prepare_scene(scene, &prepared, &diags));
  interp::FragmentCapture capture;
  capture.inputs = engines::texture_capture_inputs(spec);
  engines::EngineRun in = engines::run_interpreter(scene, prepared, 1, &capture);
  ASSERT_TRUE(in.ok) << in.error;
  engines::EngineRun ref = engines::run_texture_reference(scene, prepared, spec, capture);
  ASSERT_TRUE(ref.ok) << ref.error;
  engines::ReferenceJudgement same = engines::judge_against_reference(scene, prepared, spec, capture, in.image, ref.image);
  EXPECT_EQ(same.within, same.compared);
  // Pixel (5, 3) reads texel 6 (u = 6 exactly); give it texel 5, pixel (4, 3)'s lookup.
  auto put = [](compare::EngineImage* img, size_t to, const float* rgba) {
    for (int k = 0; k < 4; ++k) {
      img->rgba[to * 4 + size_t(k)] = rgba[k];
      img->rgba8[to * 4 + size_t(k)] = uint8_t(std::lround(rgba[k] * 255.0f));
    }
  };
  const size_t p = 3 * 16 + 5;
  compare::EngineImage other_side = in.image;
  put(&other_side, p, &ref.image.rgba[(p - 1) * 4]);
  int steps = 0;
  for (int k = 0; k < 4; ++k) steps = std::max(steps, std::abs(int(ref.image.rgba8[p * 4 + size_t(k)]) - int(ref.image.rgba8[(p - 1) * 4 + size_t(k)])));
  ASSERT_GT(steps, 1) << "the noise texels next to each other should differ";
  engines::ReferenceJudgement b = engines::judge_against_reference(scene, prepared, spec, capture, other_side, ref.image);
  EXPECT_EQ(b.boundary, 1u);
  EXPECT_EQ(b.rejected, 0u);
  // Two texels away is not admissible.
  compare::EngineImage wrong = in.image;
  put(&wrong, p, &ref.image.rgba[(p + 2) * 4]);
  engines::ReferenceJudgement w = engines::judge_against_reference(scene, prepared, spec, capture, wrong, ref.image);
  EXPECT_EQ(w.rejected, 1u);
  EXPECT_NE(w.first_rejected.find("pixel (5,3)"), std::string::npos) << w.first_rejected;
}

TEST(TextureCase, ResultsTableHasARowPerCase) {
  CaseDir d;
  std::string file = d.write("t.json", case_text(kPlainLookup, {{"variants", {{"scale", {{"a", json::object()}, {"b", {{"uniforms.u_scale", {0.5, 0.5}}}}}}}}}));
  std::vector<TextureCaseRow> rows = run(file);
  ASSERT_EQ(rows.size(), 2u);
  std::string err;
  std::string md = (fs::path(::testing::TempDir()) / "fragcheck_texcase_table.md").string();
  ASSERT_TRUE(write_texture_results(md, rows, &err)) << err;
  std::ifstream in(md);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("| t.scale=a | pass |"), std::string::npos) << all;
  EXPECT_NE(all.find("| t.scale=b | pass |"), std::string::npos) << all;
  std::string js = (fs::path(::testing::TempDir()) / "fragcheck_texcase_table.json").string();
  ASSERT_TRUE(write_texture_results(js, rows, &err)) << err;
  std::ifstream jin(js);
  json parsed = json::parse(jin);
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_EQ(parsed[1]["case"], "t.scale=b");
  EXPECT_EQ(parsed[1]["reference"]["rejected"], 0);
  fs::remove(md);
  fs::remove(js);
}

}  // namespace
}  // namespace fragcheck::conformance::texture_cases
