// End-to-end tests of the piglit runner on small inline .shader_test files (frontend and
// renderer included).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "conformance/piglit/runner.h"

namespace fragcheck::conformance {
namespace {

/// Writes `text` to a fresh file below a temporary ".../tests/" folder and runs it.
CaseResult run_text(const std::string& text, const std::string& name = "t.shader_test") {
  static std::atomic<int> counter{0};
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("fragcheck_piglit_" + std::to_string(::getpid()) + "_" + std::to_string(counter++)) /
      "tests";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  CaseResult r = run_piglit_file(path.string(), RunOptions{});
  std::filesystem::remove_all(dir.parent_path());
  return r;
}

const char* kEsGreen =
    "[require]\n"
    "GL ES >= 2.0\n"
    "GLSL ES >= 1.00\n"
    "\n"
    "[vertex shader passthrough]\n"
    "\n"
    "[fragment shader]\n"
    "precision mediump float;\n"
    "uniform vec4 color;\n"
    "void main() { gl_FragColor = color; }\n"
    "\n"
    "[test]\n";

const char* kDesktopColor =
    "[require]\n"
    "GLSL >= 1.10\n"
    "\n"
    "[vertex shader]\n"
    "void main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }\n"
    "\n"
    "[fragment shader]\n"
    "uniform vec4 color;\n"
    "void main() { gl_FragColor = color; }\n"
    "\n"
    "[test]\n";

TEST(PiglitRunner, SolidColorPassesAndNamesTheCase) {
  const CaseResult r = run_text(std::string(kEsGreen) +
                                    "uniform vec4 color 0.0 1.0 0.0 1.0\n"
                                    "draw rect -1 -1 2 2\n"
                                    "probe all rgba 0.0 1.0 0.0 1.0\n",
                                "green.shader_test");
  EXPECT_EQ(r.outcome, Outcome::kPass) << r.reason;
  EXPECT_EQ(r.suite, "piglit");
  EXPECT_EQ(r.name, "green.shader_test");
}

TEST(PiglitRunner, FailureNamesLineExpectedAndObserved) {
  const CaseResult r = run_text(std::string(kEsGreen) +  // commands start at line 13
                                "uniform vec4 color 0.0 1.0 0.0 1.0\n"
                                "draw rect -1 -1 2 2\n"
                                "probe rgba 12 40 1 0 0 1\n"
                                "probe all rgba 0 1 0 1\n");
  EXPECT_EQ(r.outcome, Outcome::kFail);
  EXPECT_EQ(r.reason.rfind("line 15: probe at (12,40) expected (1,0,0,1) observed (0,1,0,1)", 0),
            0u)
      << r.reason;
}

TEST(PiglitRunner, LastNonPassLineWins) {
  // A FAIL followed by a WARN ends as WARN, which is reported as a pass with the warning.
  const CaseResult r = run_text(std::string(kEsGreen) +
                                "uniform vec4 color 0.0 1.0 0.0 1.0\n"
                                "draw rect -1 -1 2 2\n"
                                "probe all rgba 1 0 0 1\n"
                                "probe warn all rgba 0 0 1 1\n");
  EXPECT_EQ(r.outcome, Outcome::kPass);
  EXPECT_EQ(r.reason.rfind("WARN: line 15:", 0), 0u) << r.reason;
}

TEST(PiglitRunner, UnknownCommandFailsUnsupportedSkips) {
  CaseResult r = run_text(std::string(kEsGreen) + "frobnicate\nprobe all rgba 0 0 0 0\n");
  EXPECT_EQ(r.outcome, Outcome::kFail);
  EXPECT_NE(r.reason.find("unknown command"), std::string::npos) << r.reason;
  r = run_text(std::string(kEsGreen) + "probe depth 0 0 1\n");
  EXPECT_EQ(r.outcome, Outcome::kSkip) << r.reason;
  r = run_text(std::string(kEsGreen) + "ortho\n");  // desktop-only helper
  EXPECT_EQ(r.outcome, Outcome::kSkip) << r.reason;
}

TEST(PiglitRunner, MissingUniformFails) {
  const CaseResult r = run_text(std::string(kEsGreen) + "uniform vec4 nothere 1 1 1 1\n");
  EXPECT_EQ(r.outcome, Outcome::kFail);
  EXPECT_NE(r.reason.find("nothere"), std::string::npos) << r.reason;
}

TEST(PiglitRunner, RequirementsSkip) {
  const CaseResult r = run_text(
      "[require]\nGLSL >= 1.50\n[vertex shader passthrough]\n[fragment shader]\n"
      "void main() {}\n[test]\n");
  EXPECT_EQ(r.outcome, Outcome::kSkip);
  EXPECT_NE(r.reason.find("GLSL 1.50"), std::string::npos) << r.reason;
  const CaseResult g = run_text(
      "[require]\nGLSL >= 1.10\n[geometry shader]\nvoid main() {}\n[fragment shader]\n"
      "void main() {}\n[test]\n");
  EXPECT_EQ(g.outcome, Outcome::kSkip) << g.reason;
}

TEST(PiglitRunner, LinkErrorLine) {
  const std::string prog =
      "[require]\nGLSL >= 1.10\n"
      "[vertex shader]\nvoid main() { gl_Position = gl_Vertex; }\n"
      "[fragment shader]\nvarying vec4 never_written;\n"
      "void main() { gl_FragColor = never_written; }\n[test]\n";
  EXPECT_EQ(run_text(prog + "link error\n").outcome, Outcome::kPass);
  EXPECT_EQ(run_text(prog).outcome, Outcome::kFail);
  const CaseResult ok = run_text(std::string(kEsGreen) + "link error\n");
  EXPECT_EQ(ok.outcome, Outcome::kFail);
  EXPECT_NE(ok.reason.find("link error expected"), std::string::npos) << ok.reason;
}

TEST(PiglitRunner, ClearUsesOnlyTheMarkedBits) {
  // A bare `clear` clears nothing until `clear color` marked the colour buffer.
  const CaseResult r = run_text(std::string(kDesktopColor) +
                                "uniform vec4 color 0 1 0 1\n"
                                "draw rect -1 -1 2 2\n"
                                "clear\n"
                                "probe all rgb 0 1 0\n"
                                "clear color 1 0 0 1\n"
                                "clear\n"
                                "probe all rgb 1 0 0\n");
  EXPECT_EQ(r.outcome, Outcome::kPass) << r.reason;
}

TEST(PiglitRunner, OrthoFeedsGlVertexInWindowPixels) {
  const CaseResult r = run_text(std::string(kDesktopColor) +
                                "clear color 0 0 0 0\n"
                                "clear\n"
                                "ortho\n"
                                "uniform vec4 color 0 1 0 1\n"
                                "draw rect 10 10 10 10\n"
                                "probe rgb 15 15 0 1 0\n"
                                "probe rect rgba (10, 10, 10, 10) (0, 1, 0, 1)\n"
                                "probe rgb 9 15 0 0 0\n"
                                "probe rgb 20 20 0 0 0\n");
  EXPECT_EQ(r.outcome, Outcome::kPass) << r.reason;
}

TEST(PiglitRunner, RectProbesCompareBytesOnDesktopOnly) {
  // 124/255 against an expected 0.5: |124 - 127| = 3 passes the desktop byte compare, but
  // |0.486 - 0.5| > 0.01 fails single-pixel probes and GLES rect probes.
  const std::string set =
      "uniform vec4 color 0.48627451 0.48627451 0.48627451 1\n"
      "draw rect -1 -1 2 2\n";
  EXPECT_EQ(run_text(std::string(kDesktopColor) + set + "probe all rgb 0.5 0.5 0.5\n").outcome,
            Outcome::kPass);
  EXPECT_EQ(run_text(std::string(kDesktopColor) + set + "probe rgb 1 1 0.5 0.5 0.5\n").outcome,
            Outcome::kFail);
  EXPECT_EQ(run_text(std::string(kEsGreen) + set + "probe all rgb 0.5 0.5 0.5\n").outcome,
            Outcome::kFail);
}

TEST(PiglitRunner, RgbwTextureQuadrants) {
  const CaseResult r = run_text(
      "[require]\nGLSL >= 1.10\n"
      "[vertex shader]\nvarying vec2 tc;\n"
      "void main() { gl_Position = gl_Vertex; tc = gl_MultiTexCoord0.xy; }\n"
      "[fragment shader]\nuniform sampler2D tex;\nvarying vec2 tc;\n"
      "void main() { gl_FragColor = texture2D(tex, tc); }\n"
      "[test]\n"
      "uniform int tex 0\n"
      "texture rgbw 0 (8, 8)\n"
      "draw rect tex -1 -1 2 2 0 0 1 1\n"
      "relative probe rgba (0.25, 0.25) (1, 0, 0, 1)\n"
      "relative probe rgba (0.75, 0.25) (0, 1, 0, 1)\n"
      "relative probe rgba (0.25, 0.75) (0, 0, 1, 1)\n"
      "relative probe rgba (0.75, 0.75) (1, 1, 1, 1)\n");
  EXPECT_EQ(r.outcome, Outcome::kPass) << r.reason;
}

TEST(PiglitRunner, MipmapFilterOnOneLevelIsIncomplete) {
  const CaseResult r = run_text(
      "[require]\nGLSL >= 1.10\n[vertex shader passthrough]\n[fragment shader]\n"
      "uniform sampler2D tex;\n"
      "void main() { gl_FragColor = texture2D(tex, vec2(0.25, 0.25)); }\n"
      "[test]\nuniform int tex 0\ntexture rgbw 0 (8, 8)\n"
      "texparameter 2D min linear_mipmap_linear\n"
      "draw rect -1 -1 2 2\nprobe all rgba 0 0 0 1\n");
  EXPECT_EQ(r.outcome, Outcome::kPass) << r.reason;
}

TEST(PiglitRunner, DrawArraysUsesVertexData) {
  const std::string head =
      "[require]\nGL ES >= 2.0\nGLSL ES >= 1.00\n"
      "[vertex shader]\nattribute vec4 vertex;\nvoid main() { gl_Position = vertex; }\n"
      "[fragment shader]\nprecision mediump float;\n"
      "void main() { gl_FragColor = vec4(0.0, 0.0, 1.0, 1.0); }\n"
      "[vertex data]\nvertex/float/2\n-1 -1\n 1 -1\n 1 1\n-1 1\n[test]\n";
  CaseResult r = run_text(head + "draw arrays GL_TRIANGLE_FAN 0 4\nprobe all rgba 0 0 1 1\n");
  EXPECT_EQ(r.outcome, Outcome::kPass) << r.reason;
  r = run_text(head + "draw arrays GL_TRIANGLE_FAN 0 5\n");  // past the 4 rows
  EXPECT_EQ(r.outcome, Outcome::kFail);
  r = run_text(head + "draw arrays GL_POINTS 0 4\n");
  EXPECT_EQ(r.outcome, Outcome::kSkip) << r.reason;
}

TEST(PiglitRunner, CheckerboardUploadRoundsOnDesktopTruncatesOnGles) {
  const std::string fs =
      "uniform sampler2D tex;\n"
      "void main() { gl_FragColor = texture2D(tex, vec2(0.25, 0.25)); }\n";
  const std::string cmds =
      "[test]\nuniform int tex 0\n"
      "texture checkerboard 0 0 (4, 4) (0.5, 0.5, 0.5, 1) (0, 0, 0, 1)\n"
      "draw rect -1 -1 2 2\ntolerance 0.001 0.001 0.001 0.001\n";
  const CaseResult desk =
      run_text("[require]\nGLSL >= 1.10\n[vertex shader passthrough]\n[fragment shader]\n" + fs +
               cmds + "probe rgb 1 1 0.501961 0.501961 0.501961\n");
  EXPECT_EQ(desk.outcome, Outcome::kPass) << desk.reason;
  const CaseResult es = run_text(
      "[require]\nGL ES >= 2.0\nGLSL ES >= 1.00\n[vertex shader passthrough]\n"
      "[fragment shader]\nprecision mediump float;\n" +
      fs + cmds + "probe rgb 1 1 0.498039 0.498039 0.498039\n");
  EXPECT_EQ(es.outcome, Outcome::kPass) << es.reason;
}

TEST(PiglitRunner, FragmentOnlyDesktopFileUsesFixedFunctionVertexStage) {
  const CaseResult r = run_text(
      "[require]\nGLSL >= 1.10\n[fragment shader]\n"
      "void main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 0.0); }\n"
      "[test]\ndraw rect -1 -1 2 2\nrelative probe rgba (0.5, 0.5) (0.0, 1.0, 0.0, 0.0)\n");
  EXPECT_EQ(r.outcome, Outcome::kPass) << r.reason;
}

TEST(PiglitRunner, UnreadableFileFails) {
  const CaseResult r = run_piglit_file("/nonexistent/tests/x.shader_test", RunOptions{});
  EXPECT_EQ(r.outcome, Outcome::kFail);
  EXPECT_EQ(r.name, "x.shader_test");
}

}  // namespace
}  // namespace fragcheck::conformance
