// Tests for the piglit .shader_test parser and [require] evaluation (no engine involved).
#include "conformance/piglit/parser.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <string>

#include "conformance/piglit/require.h"

namespace fragcheck::conformance::piglit {
namespace {

using Kind = Command::Kind;

Command cmd(const std::string& line) { return parse_command(line, 7); }

TEST(PiglitNumbers, StrtofHexReadsRawBits) {
  const char* end = nullptr;
  EXPECT_EQ(strtof_hex("0x3f800000", &end), 1.0f);
  EXPECT_EQ(*end, '\0');
  const float nan = strtof_hex("  0x7fc00001", &end);
  EXPECT_EQ(std::bit_cast<uint32_t>(nan), 0x7fc00001u);
  EXPECT_EQ(strtof_hex("-2.5", &end), -2.5f);
  EXPECT_TRUE(std::isinf(strtof_hex("inf", &end)));
  EXPECT_TRUE(std::isinf(strtof_hex("1e39", &end)));  // strtod then narrowed to float
}

TEST(PiglitNumbers, ParseIntsIsBaseZeroAndUintsWrap) {
  int32_t i[4] = {};
  EXPECT_EQ(parse_ints("010 0x10 -3 7", i, 4), 4);
  EXPECT_EQ(i[0], 8);  // leading 0 = octal
  EXPECT_EQ(i[1], 16);
  EXPECT_EQ(i[2], -3);
  EXPECT_EQ(i[3], 7);
  uint32_t u[2] = {};
  EXPECT_EQ(parse_uints("-1 0xffffffff", u, 2), 2);
  EXPECT_EQ(u[0], 4294967295u);
  EXPECT_EQ(u[1], 4294967295u);
}

TEST(PiglitNumbers, ParseFloatsStopsAtText) {
  float f[4] = {};
  EXPECT_EQ(parse_floats("1 2 3", f, 4), 3);
  EXPECT_EQ(parse_floats("1.5,2", f, 4), 1);
  // Upstream quirk: blanks followed by text count as one more 0.
  EXPECT_EQ(parse_floats("1 2 # comment", f, 4), 3);
  EXPECT_EQ(f[2], 0.0f);
}

TEST(PiglitNumbers, ScanMatchesLikeSscanf) {
  std::vector<double> n;
  std::vector<std::string> w;
  EXPECT_EQ(scan("relative probe rgb (0.5,0.25) ( 1 , 0, 0 )",
                 "relative probe rgb ( %f , %f ) ( %f , %f , %f )", &n),
            5);
  EXPECT_EQ(n[1], 0.25);
  n.clear();
  EXPECT_EQ(scan("draw arrays GL_TRIANGLE_FAN 0 4", "draw arrays %31s %d %d", &n, &w), 3);
  EXPECT_EQ(w[0], "GL_TRIANGLE_FAN");
  n.clear();
  EXPECT_EQ(scan("probe rect rgb (1, 2, 3, 4) (1, 0, 0)", "probe rect rgba ( %d", &n), 0);
}

TEST(PiglitParser, SplitsSections) {
  const std::string text =
      "# comment before\n"
      "[require]\n"
      "GLSL >= 1.10\n"
      "\n"
      "[vertex shader]\n"
      "void main() { gl_Position = gl_Vertex; }\n"
      "\n"
      "[fragment shader]\n"
      "// keep me\n"
      "void main() { gl_FragColor = vec4(1); }\n"
      "\n"
      "[test]\n"
      "  draw rect -1 -1 2 2\n"
      "# a comment\n"
      "\n"
      "probe all rgba 1 1 1 1\n";
  const ShaderTest t = parse_shader_test(text, "x.shader_test");
  ASSERT_TRUE(t.errors.empty());
  ASSERT_EQ(t.shaders.size(), 2u);
  EXPECT_EQ(t.shaders[0].stage, ShaderStage::kVertex);
  EXPECT_EQ(t.shaders[0].line, 5);
  EXPECT_EQ(t.shaders[0].text, "void main() { gl_Position = gl_Vertex; }\n\n");
  EXPECT_EQ(t.shaders[1].stage, ShaderStage::kFragment);
  EXPECT_EQ(t.shaders[1].text, "// keep me\nvoid main() { gl_FragColor = vec4(1); }\n\n");
  ASSERT_EQ(t.requirements.size(), 1u);
  EXPECT_EQ(t.requirements[0].kind, Requirement::Kind::kGlslVersion);
  EXPECT_EQ(t.requirements[0].version, 110);
  EXPECT_TRUE(t.has_test);
  EXPECT_EQ(t.test_line, 12);
  ASSERT_EQ(t.commands.size(), 2u);
  EXPECT_EQ(t.commands[0].kind, Kind::kDrawRect);
  EXPECT_EQ(t.commands[0].line, 13);
  EXPECT_EQ(t.commands[1].kind, Kind::kProbe);
  EXPECT_EQ(t.commands[1].line, 16);
}

TEST(PiglitParser, PassthroughIgnoresBodyAndUsesRunnerText) {
  const ShaderTest t = parse_shader_test(
      "[require]\nGLSL >= 1.10\n[vertex shader passthrough]\nignored text\n[fragment shader]\n"
      "void main() {}\n",
      "p.shader_test");
  ASSERT_EQ(t.shaders.size(), 2u);
  EXPECT_TRUE(t.shaders[0].passthrough);
  EXPECT_EQ(t.shaders[0].text,
            "#if __VERSION__ >= 130\n"
            "in vec4 piglit_vertex;\n"
            "#else\n"
            "attribute vec4 piglit_vertex;\n"
            "#endif\n"
            "void main() { gl_Position = piglit_vertex; }\n");
  EXPECT_FALSE(t.has_test);
}

TEST(PiglitParser, VersionInjection) {
  EXPECT_EQ(inject_version("void main(){}\n", 110, false), "#version 110\nvoid main(){}\n");
  EXPECT_EQ(inject_version("x", 100, true), "#version 100\nx");
  EXPECT_EQ(inject_version("x", 300, true), "#version 300 es\nx");
  EXPECT_EQ(inject_version("x", 130, false), "#version 130\nx");
  // Any "#version " substring, even in a comment, suppresses the injection.
  EXPECT_EQ(inject_version("// #version 120\nx", 110, false), "// #version 120\nx");
  // ... but "#version" without the space does not.
  EXPECT_EQ(inject_version("//#version\nx", 110, false), "#version 110\n//#version\nx");
}

TEST(PiglitParser, UnknownSectionIsAnError) {
  const ShaderTest t =
      parse_shader_test("[require]\nGLSL >= 1.10\n[fragment shadr]\nfoo\n", "u.shader_test");
  ASSERT_EQ(t.errors.size(), 1u);
  EXPECT_EQ(t.errors[0].line, 3);
  EXPECT_EQ(t.error_string(0).rfind("u.shader_test:3: unknown section", 0), 0u);
}

TEST(PiglitParser, MissingRequireIsAnError) {
  const ShaderTest t = parse_shader_test("[fragment shader]\nvoid main(){}\n[test]\n", "m");
  ASSERT_FALSE(t.errors.empty());
  EXPECT_EQ(t.errors[0].message, "[require] section missing");
}

TEST(PiglitParser, UnsupportedSectionsAreRecorded) {
  const ShaderTest t = parse_shader_test(
      "[require]\nGLSL >= 1.50\n[geometry shader]\nvoid main(){}\n[vertex shader spirv]\n; x\n"
      "[fragment shader]\nvoid main(){}\n",
      "g");
  EXPECT_TRUE(t.errors.empty());
  ASSERT_EQ(t.unsupported_sections.size(), 1u);  // SPIR-V text is ignored in GLSL mode
  EXPECT_EQ(t.unsupported_sections[0].header, "[geometry shader]");
  EXPECT_EQ(t.unsupported_sections[0].line, 3);
  EXPECT_EQ(t.shaders.size(), 1u);
}

TEST(PiglitParser, VertexDataWithHexFloatsAndLegacyCount) {
  const ShaderTest t = parse_shader_test(
      "[require]\nGLSL >= 1.30\n[vertex data]\n"
      "piglit_vertex/float/vec3 color/float/2 idx/int/int\n"
      "-1 -1 0   0x3f800000 0.5  010 # comment\n"
      "\n"
      " 1 -1 0   0 1           -2\n",
      "v");
  ASSERT_TRUE(t.errors.empty()) << t.error_string(0);
  ASSERT_TRUE(t.vertex_data.has_value());
  const VertexData& vd = *t.vertex_data;
  EXPECT_TRUE(vd.unsupported.empty());
  EXPECT_EQ(vd.rows, 2u);
  ASSERT_EQ(vd.columns.size(), 3u);
  EXPECT_EQ(vd.columns[0].components, 3);
  EXPECT_EQ(vd.columns[1].components, 2);
  EXPECT_FALSE(vd.columns[1].integer);
  EXPECT_EQ(vd.columns[1].data, (std::vector<float>{1.0f, 0.5f, 0, 1}));
  EXPECT_TRUE(vd.columns[2].integer);
  EXPECT_EQ(vd.columns[2].data, (std::vector<float>{8, -2}));
}

TEST(PiglitParser, VertexDataErrors) {
  auto parse = [](const std::string& body) {
    return parse_shader_test("[require]\nGLSL >= 1.10\n[vertex data]\n" + body, "v");
  };
  EXPECT_FALSE(parse("\npiglit_vertex/float/2\n1 1\n").errors.empty());  // header must be first
  EXPECT_FALSE(parse("piglit_vertex/float/2\n1\n").errors.empty());      // short row
  EXPECT_FALSE(parse("piglit_vertex/flot/2\n1 1\n").errors.empty());     // bad GL type
  EXPECT_FALSE(parse("piglit_vertex/float/5\n1 1\n").errors.empty());    // bad count
  EXPECT_FALSE(parse("piglit_vertex/float/mat4/0\n1 2 3 4\n").vertex_data->unsupported.empty());
  EXPECT_FALSE(parse("0/float/2\n1 1\n").vertex_data->unsupported.empty());
}

TEST(PiglitCommands, UniformScalarsAndVectors) {
  Command c = cmd("uniform float f 0x40000000");
  ASSERT_EQ(c.kind, Kind::kUniform);
  EXPECT_EQ(c.uniform.name, "f");
  EXPECT_EQ(c.uniform.base, UniformCommand::Base::kFloat);
  EXPECT_EQ(c.uniform.values, (std::vector<double>{2.0}));

  c = cmd("uniform int i 010");
  ASSERT_EQ(c.kind, Kind::kUniform);
  EXPECT_EQ(c.uniform.base, UniformCommand::Base::kInt);
  EXPECT_EQ(c.uniform.values, (std::vector<double>{8}));

  c = cmd("uniform uint u -1");
  ASSERT_EQ(c.kind, Kind::kUniform);
  EXPECT_EQ(c.uniform.base, UniformCommand::Base::kUint);
  EXPECT_EQ(c.uniform.values, (std::vector<double>{4294967295.0}));

  c = cmd("uniform vec3 arr[2] 1 2.5 -3");
  ASSERT_EQ(c.kind, Kind::kUniform);
  EXPECT_EQ(c.uniform.name, "arr[2]");
  EXPECT_EQ(c.uniform.rows, 3);
  EXPECT_EQ(c.uniform.values, (std::vector<double>{1, 2.5, -3}));

  c = cmd("uniform ivec2 s.f 0x10 -2");
  ASSERT_EQ(c.kind, Kind::kUniform);
  EXPECT_EQ(c.uniform.base, UniformCommand::Base::kInt);
  EXPECT_EQ(c.uniform.values, (std::vector<double>{16, -2}));

  c = cmd("uniform uvec4 v 1 2 3 0xffffffff");
  ASSERT_EQ(c.kind, Kind::kUniform);
  EXPECT_EQ(c.uniform.base, UniformCommand::Base::kUint);
  EXPECT_EQ(c.uniform.values.back(), 4294967295.0);

  c = cmd("uniform vec2 v 0.1 0.2");
  EXPECT_EQ(c.uniform.values[0], static_cast<double>(0.1f));  // binary32, as glUniform2fv gets
}

TEST(PiglitCommands, UniformMatricesAreColumnMajor) {
  Command c = cmd("uniform mat2x3 m 1 2 3 4 5 6");
  ASSERT_EQ(c.kind, Kind::kUniform);
  EXPECT_EQ(c.uniform.columns, 2);
  EXPECT_EQ(c.uniform.rows, 3);
  EXPECT_EQ(c.uniform.values, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  c = cmd("uniform mat4 m 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1");
  EXPECT_EQ(c.uniform.columns, 4);
  EXPECT_EQ(c.uniform.rows, 4);
  EXPECT_EQ(c.uniform.count(), 16);
  c = cmd("uniform mat3x4 m 1 2 3 4 5 6 7 8 9 10 11 12");
  EXPECT_EQ(c.uniform.columns, 3);
  EXPECT_EQ(c.uniform.rows, 4);
  c = cmd("uniform mat3 m 1 2 3 4 5 6 7 8 9");
  EXPECT_EQ(c.uniform.columns, 3);
  EXPECT_EQ(c.uniform.rows, 3);
}

TEST(PiglitCommands, UniformTypeErrorsAndUnsupported) {
  EXPECT_EQ(cmd("uniform bool b 1").kind, Kind::kMalformed);  // no bool type upstream
  EXPECT_EQ(cmd("uniform sampler2D s 0").kind, Kind::kMalformed);
  EXPECT_EQ(cmd("uniform vec5 v 1").kind, Kind::kMalformed);
  EXPECT_EQ(cmd("uniform mat5 m 1").kind, Kind::kMalformed);
  EXPECT_EQ(cmd("uniform float").kind, Kind::kMalformed);
  EXPECT_EQ(cmd("uniform int64_t x 1").kind, Kind::kUnsupported);
  EXPECT_EQ(cmd("uniform double x 1").kind, Kind::kUnsupported);
  EXPECT_EQ(cmd("uniform dmat4 x 1").kind, Kind::kUnsupported);
  EXPECT_EQ(cmd("uniform vec4 3 1 2 3 4").kind, Kind::kUnsupported);  // explicit location
  const Command shortc = cmd("uniform vec4 v 1 2 3");
  EXPECT_EQ(shortc.kind, Kind::kUniform);
  EXPECT_FALSE(shortc.note.empty());
  EXPECT_EQ(shortc.uniform.values, (std::vector<double>{1, 2, 3, 0}));
}

TEST(PiglitCommands, Probes) {
  Command c = cmd("probe rgba 1.9 2 0 1 0 1");
  ASSERT_EQ(c.kind, Kind::kProbe);
  EXPECT_EQ(c.probe.region, ProbeCommand::Region::kPixel);
  EXPECT_FALSE(c.probe.relative);
  EXPECT_TRUE(c.probe.rgba);
  EXPECT_EQ(c.probe.coords[0], 1.9f);
  EXPECT_EQ(c.probe.expected[3], 1.0f);

  c = cmd("probe rgb 3 4 0.5 0.25 0");
  EXPECT_FALSE(c.probe.rgba);
  EXPECT_EQ(c.probe.channels(), 3);
  EXPECT_EQ(c.probe.expected[1], 0.25f);

  c = cmd("relative probe rgba (0.5, 0.5) (0.0, 1.0, 0.0, 0.0)");
  ASSERT_EQ(c.kind, Kind::kProbe);
  EXPECT_TRUE(c.probe.relative);
  EXPECT_EQ(c.probe.region, ProbeCommand::Region::kPixel);
  EXPECT_EQ(c.probe.expected[1], 1.0f);

  // A space in a sscanf format matches any whitespace, including none.
  c = cmd("relative probe rgb(0.25,0.75)(1,0,0)");
  ASSERT_EQ(c.kind, Kind::kProbe);
  EXPECT_EQ(c.probe.coords[1], 0.75f);

  c = cmd("probe rect rgba ( 241, 0,  9, 250) (1.00, 1.00, 0.0, 1.0)");
  ASSERT_EQ(c.kind, Kind::kProbe);
  EXPECT_EQ(c.probe.region, ProbeCommand::Region::kRect);
  EXPECT_EQ(c.probe.coords[0], 241.0f);
  EXPECT_EQ(c.probe.coords[3], 250.0f);

  c = cmd("relative probe rect rgb (0.0, 0.0, 0.5, 0.5) (0.0, 1.0, 0.0)");
  ASSERT_EQ(c.kind, Kind::kProbe);
  EXPECT_TRUE(c.probe.relative);
  EXPECT_FALSE(c.probe.rgba);
  EXPECT_EQ(c.probe.coords[2], 0.5f);

  c = cmd("relative probe rect rgba (0.1, 0.2, 0.3, 0.4) (1, 0, 0, 1)");
  ASSERT_EQ(c.kind, Kind::kProbe);
  EXPECT_TRUE(c.probe.rgba);

  c = cmd("probe all rgba 0.0 1.0 0.0 1.0");
  EXPECT_EQ(c.probe.region, ProbeCommand::Region::kAll);
  EXPECT_TRUE(c.probe.rgba);
  c = cmd("probe all rgb 0 1 0");
  EXPECT_EQ(c.probe.region, ProbeCommand::Region::kAll);
  EXPECT_FALSE(c.probe.rgba);
  c = cmd("probe warn all rgba 0 1 0 1");
  EXPECT_TRUE(c.probe.warn);

  // There is no non-relative `probe rect rgb`: an unknown command, as upstream.
  EXPECT_EQ(cmd("probe rect rgb (0, 0, 1, 1) (0, 1, 0)").kind, Kind::kUnknown);
  EXPECT_EQ(cmd("probe rect rgba int (0, 0, 1, 1) (0, 1, 0, 1)").kind, Kind::kUnsupported);
  EXPECT_EQ(cmd("probe depth 1 1 0.5").kind, Kind::kUnsupported);
}

TEST(PiglitCommands, Tolerance) {
  Command c = cmd("tolerance 0.05 0.05 0.05 0.05");
  ASSERT_EQ(c.kind, Kind::kTolerance);
  EXPECT_EQ(c.float_count, 4);
  EXPECT_EQ(c.f[3], 0.05f);
  c = cmd("tolerance 0.2");
  EXPECT_EQ(c.float_count, 1);
}

TEST(PiglitCommands, DrawClearOrthoTextureAndState) {
  Command c = cmd("clear color 0.5 0 0 1");
  ASSERT_EQ(c.kind, Kind::kClearColor);
  EXPECT_EQ(c.f[0], 0.5f);
  EXPECT_EQ(cmd("clear depth 0.25").kind, Kind::kClearDepth);
  EXPECT_EQ(cmd("clear").kind, Kind::kClear);

  c = cmd("draw rect -1 -1 2 2");
  ASSERT_EQ(c.kind, Kind::kDrawRect);
  EXPECT_EQ(c.rect_mode, Command::RectMode::kNdc);
  EXPECT_EQ(c.f[2], 2.0f);
  c = cmd("draw rect ortho 0 0 10 20");
  EXPECT_EQ(c.rect_mode, Command::RectMode::kOrtho);
  c = cmd("draw rect tex -1 -1 2 2 0 0 1 1");
  EXPECT_EQ(c.rect_mode, Command::RectMode::kTex);
  EXPECT_EQ(c.f[6], 1.0f);
  EXPECT_EQ(cmd("draw rect patch -1 -1 2 2").kind, Kind::kUnsupported);
  EXPECT_EQ(cmd("draw instanced rect 4 -1 -1 2 2").kind, Kind::kUnsupported);

  c = cmd("draw arrays GL_TRIANGLE_FAN 0 4");
  ASSERT_EQ(c.kind, Kind::kDrawArrays);
  EXPECT_EQ(c.word, "GL_TRIANGLE_FAN");
  EXPECT_EQ(c.ints[1], 4);

  c = cmd("ortho");
  EXPECT_EQ(c.kind, Kind::kOrtho);
  EXPECT_FALSE(c.has_args);
  c = cmd("ortho 0 1 0 1");
  EXPECT_TRUE(c.has_args);

  c = cmd("texture rgbw 1 (8, 4)");
  ASSERT_EQ(c.kind, Kind::kTextureRgbw);
  EXPECT_EQ(c.ints[0], 1);
  EXPECT_EQ(c.ints[2], 4);
  EXPECT_TRUE(c.word.empty());
  c = cmd("texture rgbw 0 (8, 8) GL_RGBA8");
  EXPECT_EQ(c.word, "GL_RGBA8");
  EXPECT_EQ(cmd("texture rgbw 0 (8)").kind, Kind::kMalformed);
  EXPECT_EQ(cmd("texture rgbw 1D 0").kind, Kind::kUnsupported);
  c = cmd("texture checkerboard 0 0 (8, 8) (0.01, 0.0, 0.0, 0.0) (1, 0.5, 0.0, 1.0)");
  ASSERT_EQ(c.kind, Kind::kTextureCheckerboard);
  EXPECT_EQ(c.ints[2], 8);
  EXPECT_EQ(c.color1[0], 0.01f);
  EXPECT_EQ(c.color2[1], 0.5f);

  c = cmd("texparameter 2D min linear_mipmap_linear");
  ASSERT_EQ(c.kind, Kind::kTexParameter);
  EXPECT_EQ(c.word, "2D");
  EXPECT_EQ(c.word2, "min");
  EXPECT_EQ(c.word3, "linear_mipmap_linear");

  EXPECT_EQ(cmd("link error").kind, Kind::kLinkError);
  EXPECT_EQ(cmd("link success").kind, Kind::kLinkSuccess);
  c = cmd("enable GL_DEPTH_TEST");
  EXPECT_EQ(c.kind, Kind::kEnable);
  EXPECT_EQ(c.word, "GL_DEPTH_TEST");
  EXPECT_EQ(cmd("disable GL_BLEND").kind, Kind::kDisable);
  EXPECT_EQ(cmd("enable depth").kind, Kind::kMalformed);
  c = cmd("depthfunc GL_LEQUAL");
  EXPECT_EQ(c.kind, Kind::kDepthFunc);
  EXPECT_EQ(c.word, "GL_LEQUAL");
  EXPECT_EQ(cmd("shade model smooth").kind, Kind::kNoop);
}

TEST(PiglitCommands, KnownButUnsupportedVersusUnknown) {
  EXPECT_EQ(cmd("fb tex 2d 0").kind, Kind::kUnsupported);
  EXPECT_EQ(cmd("frustum -1 1 -1 1 1 10").kind, Kind::kUnsupported);
  EXPECT_EQ(cmd("ssbo 0 16").kind, Kind::kUnsupported);
  EXPECT_EQ(cmd("texture miptree 0").kind, Kind::kUnsupported);
  EXPECT_EQ(cmd("draw elements GL_TRIANGLES 6 0").kind, Kind::kUnsupported);
  const Command u = cmd("frobnicate 1 2 3");
  EXPECT_EQ(u.kind, Kind::kUnknown);
  EXPECT_NE(u.message.find("frobnicate"), std::string::npos);
  EXPECT_EQ(u.line, 7);
}

TEST(PiglitRequire, ParsesAndChoosesContext) {
  const ShaderTest t = parse_shader_test(
      "[require]\nGL ES >= 2.0\nGLSL ES >= 1.00\nSIZE 20 30\ndepthbuffer\n"
      "GL_OES_standard_derivatives\n# comment\n[test]\n",
      "r");
  ASSERT_EQ(t.requirements.size(), 5u);
  EXPECT_TRUE(t.requirements[0].es);
  EXPECT_EQ(t.requirements[0].version, 20);
  EXPECT_EQ(t.requirements[1].version, 100);
  TestConfig cfg;
  const RequireResult r = check_requirements(t, &cfg);
  EXPECT_EQ(r.status, RequireResult::Status::kOk) << r.reason;
  EXPECT_TRUE(cfg.es);
  EXPECT_EQ(cfg.width, 20);
  EXPECT_EQ(cfg.height, 30);
  EXPECT_TRUE(cfg.depth_buffer);
  EXPECT_EQ(cfg.glsl_version, 100);
  EXPECT_TRUE(cfg.glsl_es);
}

RequireResult require(const std::string& lines, TestConfig* cfg = nullptr) {
  TestConfig local;
  return check_requirements(parse_shader_test("[require]\n" + lines + "[test]\n", "r"),
                            cfg ? cfg : &local);
}

TEST(PiglitRequire, Outcomes) {
  using S = RequireResult::Status;
  TestConfig cfg;
  EXPECT_EQ(require("GLSL >= 1.20\n", &cfg).status, S::kOk);
  EXPECT_FALSE(cfg.es);
  EXPECT_EQ(cfg.width, 250);
  EXPECT_EQ(cfg.height, 250);
  EXPECT_EQ(require("GLSL >= 1.30\nGL >= 3.0\n").status, S::kOk);
  EXPECT_EQ(require("GLSL >= 1.40\n").status, S::kSkip);
  EXPECT_EQ(require("GL >= 3.1\n").status, S::kSkip);
  EXPECT_EQ(require("GL ES >= 3.0\nGLSL ES >= 3.00\n").status, S::kOk);
  EXPECT_EQ(require("GL ES >= 3.1\nGLSL ES >= 3.10\n").status, S::kSkip);
  EXPECT_EQ(require("GL ES >= 2.0\nGLSL >= 1.10\n").status, S::kSkip);  // ES flag differs
  EXPECT_EQ(require("GLSL ES >= 1.00\n").status, S::kFail);             // GLSL ES without a GL line
  EXPECT_EQ(require("GLSL <= 1.10\n").status, S::kFail);                // only >= is allowed
  EXPECT_EQ(require("GLSL >= 1.10 # x\n").status, S::kFail);            // trailing text
  EXPECT_EQ(require("GL_ARB_texture_rectangle\n").status, S::kSkip);
  EXPECT_EQ(require("!GL_ARB_texture_rectangle\n").status, S::kOk);
  EXPECT_EQ(require("!GL_ARB_draw_buffers\n").status, S::kSkip);
  EXPECT_EQ(require("GL_MAX_FRAGMENT_UNIFORM_COMPONENTS >= 4097\n").status, S::kSkip);
  EXPECT_EQ(require("GL_MAX_FRAGMENT_UNIFORM_COMPONENTS >= 1024\n").status, S::kOk);
  EXPECT_EQ(require("INT GL_MAX_TEXTURE_IMAGE_UNITS >= 16\n").status, S::kOk);
  EXPECT_EQ(require("INT GL_MAX_SAMPLES >= 4\n").status, S::kSkip);
  EXPECT_EQ(require("SSO ENABLED\n").status, S::kSkip);
  EXPECT_EQ(require("SPIRV ONLY\n").status, S::kSkip);
  EXPECT_EQ(require("SPIRV YES\nGLSL >= 1.10\n").status, S::kOk);
  EXPECT_EQ(require("SPIRV MAYBE\n").status, S::kFail);
  // parse_comparison_op's bug: "!=" is ">", so GL != 3.0 on a 3.0 context is false.
  EXPECT_EQ(require("GL != 3.0\n").status, S::kSkip);
  EXPECT_EQ(require("ARB_fragment_program\n").status, S::kOk);  // silently ignored
  // The first failing line decides.
  const RequireResult r = require("GLSL >= 1.10\nGL_ARB_foo\nGLSL <= 1.10\n");
  EXPECT_EQ(r.status, S::kSkip);
  EXPECT_EQ(r.line, 3);
}

// Every .shader_test file of the shared piglit subset parses without structural errors and
// without commands this parser does not recognise.
TEST(PiglitCorpus, AllSharedFilesParse) {
  const std::filesystem::path root =
      std::filesystem::path(FRAGCHECK_SHARED_DIR) / "conformance" / "piglit" / "tests";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "no piglit suite at " << root;
  int files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".shader_test") continue;
    ++files;
    const ShaderTest t = load_shader_test(e.path().string());
    EXPECT_TRUE(t.errors.empty()) << t.error_string(0);
    EXPECT_TRUE(t.has_require) << t.path;
    EXPECT_FALSE(t.shaders.empty()) << t.path;
    for (const auto& r : t.requirements)
      EXPECT_NE(r.kind, Requirement::Kind::kMalformed)
          << t.path << ":" << r.line << ": " << r.message;
    for (const auto& c : t.commands)
      EXPECT_TRUE(c.kind != Kind::kUnknown && c.kind != Kind::kMalformed)
          << t.path << ":" << c.line << ": " << c.message;
  }
  EXPECT_GT(files, 0);
}

}  // namespace
}  // namespace fragcheck::conformance::piglit
