// Undefined-operation findings (--ub, ir/passes/ub_checks.cpp): one shader per operation GLSL ES
// leaves undefined, each with the line and column the finding must name (the user's call or
// operator, not the lowered op), the wording, and the pixel count over an 8x8 quad whose
// v_uv runs over (0, 1). Helper lanes never count, --ub off compiles no checks, --ub error
// fails the draw.
#include <gtest/gtest.h>

#include "interp/uniforms.h"
#include "ir/print.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

struct Case {
  const char* line;     // the shader's line 5, the one under test
  const char* what;     // the finding's wording
  int column;           // where on line 5 the finding points
  bool every_pixel;     // the condition holds on all 64 pixels (else on some)
};

const char* kHeader = "precision highp float;\nvarying vec2 v_uv;\nuniform float zero;\n";

std::string shader(const Case& c) {
  return std::string(kHeader) + "void main() { float r = 0.0; int k = int(v_uv.x * 4.0);\n" + c.line +
         "\n  gl_FragColor = vec4(r); }\n";
}

const Diagnostic* finding(const testing::RenderOutput& out, const std::string& what) {
  for (const Diagnostic& d : out.diagnostics)
    if (d.message.find("undefined: " + what) == 0) return &d;
  return nullptr;
}

class UndefinedFindings : public ::testing::TestWithParam<Case> {};

TEST_P(UndefinedFindings, NamedAtTheUsersCallWithItsPixels) {
  const Case& c = GetParam();
  testing::DrawSpec spec;
  spec.ub = ir::UbPolicy::kWarn;
  testing::RenderOutput out = testing::render(shader(c), spec);
  ASSERT_TRUE(out.ok) << out.log;
  const Diagnostic* d = finding(out, c.what);
  ASSERT_NE(d, nullptr) << "no finding \"" << c.what << "\"; got:\n" << format_diagnostics(out.diagnostics);
  EXPECT_EQ(d->severity, Severity::kWarning);
  EXPECT_EQ(d->file, "test.frag");
  EXPECT_EQ(d->line, 5);
  EXPECT_EQ(d->column, c.column) << d->str();
  if (c.every_pixel) EXPECT_NE(d->message.find("(64 pixels, first at (0, 0))"), std::string::npos) << d->message;
  else EXPECT_EQ(d->message.find("(64 pixels"), std::string::npos) << d->message;

  spec.ub = ir::UbPolicy::kError;
  testing::RenderOutput failed = testing::render(shader(c), spec);
  EXPECT_FALSE(failed.ok);
  EXPECT_NE(failed.log.find("error: undefined: " + std::string(c.what)), std::string::npos) << failed.log;

  spec.ub = ir::UbPolicy::kOff;
  testing::RenderOutput off = testing::render(shader(c), spec);
  ASSERT_TRUE(off.ok) << off.log;
  EXPECT_EQ(finding(off, c.what), nullptr);
}

// Line 5 of each shader; columns count from 1. v_uv.x and v_uv.y run over (0, 1); `zero` is 0.
INSTANTIATE_TEST_SUITE_P(
    EveryListedOperation, UndefinedFindings,
    ::testing::Values(
        Case{"  r = pow(v_uv.x - 2.0, 2.0);", "pow(x, y) with x < 0", 7, true},
        Case{"  r = pow(zero, -1.0);", "pow(x, y) with x == 0 and y <= 0", 7, true},
        Case{"  r = log(v_uv.x - 0.5);", "log(x) with x <= 0", 7, false},
        Case{"  r = log2(-v_uv.y);", "log2(x) with x <= 0", 7, true},
        Case{"  r = sqrt(v_uv.x - 0.5);", "sqrt(x) with x < 0", 7, false},
        Case{"  r = inversesqrt(zero);", "inversesqrt(x) with x <= 0", 7, true},
        Case{"  r = normalize(vec2(zero, zero)).x;", "normalize(x) of a zero-length vector", 7, true},
        Case{"  r = 1.0 / zero;", "x / y with y == 0", 11, true},
        Case{"  r = float(k / int(zero));", "x / y with y == 0", 15, true},
        Case{"  r = asin(v_uv.x * 4.0);", "asin(x) with |x| > 1", 7, false},
        Case{"  r = acos(-1.5 - v_uv.y);", "acos(x) with |x| > 1", 7, true},
        Case{"  r = atan(zero, zero);", "atan(y, x) with x == 0 and y == 0", 7, true},
        Case{"  r = smoothstep(1.0, 0.5, v_uv.x);", "smoothstep(edge0, edge1, x) with edge0 >= edge1", 7, true},
        Case{"  r = clamp(v_uv.x, 1.0, 0.0);", "clamp(x, minVal, maxVal) with minVal > maxVal", 7, true},
        Case{"  r = mod(v_uv.x, zero);", "mod(x, y) with y == 0", 7, true},
        Case{"  r = exp(v_uv.x * 200.0);", "exp(...) overflowed to infinity from finite arguments", 7, false},
        Case{"  r = (v_uv.x + 1.0) * 3e38;", "x * y overflowed to infinity from finite operands", 22, false},
        // uninitialised reads point at the statement that reads: here the assignment's '='
        Case{"  float s; if (v_uv.x > 0.5) s = 1.0; r = s;", "a read of 's' before anything was written to it", 41, false},
        Case{"  vec2 w; w.x = 1.0; r = w.y;", "a read of 'w' before anything was written to it", 24, true}));

TEST(UndefinedFindingsExtra, HelperLanesDoNotCount) {
  // One triangle covering the lower-left half of a 2x2 target: its quad has helper lanes,
  // where the shader also runs (for derivatives) but whose pow must not be reported.
  testing::DrawSpec spec;
  spec.width = spec.height = 2;
  spec.ub = ir::UbPolicy::kWarn;
  spec.positions = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1};
  testing::RenderOutput out = testing::render("#extension GL_OES_standard_derivatives : enable\n" + std::string(kHeader) + "void main() {\n  float d = dFdx(v_uv.x);\n"
                                              "  float r = 0.0;\nr = pow(zero - 1.0, 2.0) + d;\n  gl_FragColor = vec4(r); }\n",
                                              spec);
  ASSERT_TRUE(out.ok) << out.log;
  const Diagnostic* d = finding(out, "pow(x, y) with x < 0");
  ASSERT_NE(d, nullptr) << format_diagnostics(out.diagnostics);
  // Exactly the covered pixels (the shader writes 1 there; the rest keeps the clear colour 0),
  // fewer than the quad's four lanes.
  int covered = 0;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) covered += testing::pixel(out, x, y)[0] != 0.0f;
  ASSERT_GT(covered, 0);
  ASSERT_LT(covered, 4);
  EXPECT_NE(d->message.find("(" + std::to_string(covered) + (covered == 1 ? " pixel," : " pixels,")), std::string::npos)
      << d->message;
}

TEST(UndefinedFindingsExtra, LiteralCallsGlslangFoldsAreReportedFromTheText) {
  testing::DrawSpec spec;
  spec.ub = ir::UbPolicy::kWarn;
  testing::RenderOutput out =
      testing::render(std::string(kHeader) + "void main() {\n\n\n  gl_FragColor = vec4(pow(-0.5, 2.0)); }\n", spec);
  ASSERT_TRUE(out.ok) << out.log;
  const Diagnostic* d = finding(out, "pow(x, y) with x < 0 (literal arguments");
  ASSERT_NE(d, nullptr) << format_diagnostics(out.diagnostics);
  EXPECT_EQ(d->line, 7);
  EXPECT_EQ(d->column, 23);
  spec.ub = ir::UbPolicy::kError;
  testing::RenderOutput failed =
      testing::render(std::string(kHeader) + "void main() {\n\n\n  gl_FragColor = vec4(pow(-0.5, 2.0)); }\n", spec);
  EXPECT_FALSE(failed.ok);
  EXPECT_NE(failed.log.find("test.frag:7:23: error: undefined: pow(x, y) with x < 0"), std::string::npos) << failed.log;
}

TEST(UndefinedFindingsExtra, EsMinReportsValuesBeyondTheSpecsMinimumRanges) {
  // 150^2 = 22500: inside binary16 (65504), outside ES mediump's minimum range (2^14); 300^2
  // overflows binary16 under both policies; lowp holds (-2, 2) at the least.
  const std::string fs = "precision mediump float;\nvarying vec2 v_uv;\nuniform float big;\nvoid main() {\n"
                         "  float sq = big * big;\n  lowp float l = big * 0.1;\n  float o = sq * 4.0;\n"
                         "  gl_FragColor = vec4(sq * 1e-5, l, o * 1e-5, 1.0); }\n";
  auto run = [&](ir::PrecisionPolicy p) {
    testing::DrawSpec spec;
    spec.ub = ir::UbPolicy::kWarn;
    spec.precision = p;
    spec.uniforms = [](interp::UniformStore& s) { s.set("big", {150.0}); };
    testing::RenderOutput out = testing::render(fs, spec);
    EXPECT_TRUE(out.ok) << out.log;
    return out;
  };
  testing::RenderOutput es_min = run(ir::PrecisionPolicy::kEsMin);
  const Diagnostic* range = finding(es_min, "a mediump value outside the minimum range (-2^14, 2^14) in x * y");
  ASSERT_NE(range, nullptr) << format_diagnostics(es_min.diagnostics);
  EXPECT_EQ(range->line, 5);
  EXPECT_NE(finding(es_min, "a lowp value outside the minimum range (-2, 2)"), nullptr)
      << format_diagnostics(es_min.diagnostics);
  // sq * 4 = 90000 overflows binary16 under es-min and fp16 alike
  EXPECT_NE(finding(es_min, "a mediump value overflowed binary16 (beyond 65504) in x * y"), nullptr)
      << format_diagnostics(es_min.diagnostics);
  testing::RenderOutput fp16 = run(ir::PrecisionPolicy::kFp16);
  EXPECT_EQ(finding(fp16, "a mediump value outside the minimum range"), nullptr) << format_diagnostics(fp16.diagnostics);
  EXPECT_NE(finding(fp16, "a mediump value overflowed binary16"), nullptr) << format_diagnostics(fp16.diagnostics);
  testing::RenderOutput fp32 = run(ir::PrecisionPolicy::kFp32);
  EXPECT_TRUE(fp32.diagnostics.empty()) << format_diagnostics(fp32.diagnostics);
}

TEST(UndefinedFindingsExtra, TheMapMarksExactlyThePixelsWhereAnOperationWasUndefined) {
  // log(v_uv.x - 0.5) is undefined left of the middle column: on an 8x8 quad, the 4 columns
  // whose centres have v_uv.x < 0.5.
  std::vector<uint8_t> map;
  testing::DrawSpec spec;
  spec.ub = ir::UbPolicy::kWarn;
  spec.finding_map = &map;
  spec.threads = 2;
  testing::RenderOutput out = testing::render(
      std::string(kHeader) + "void main() {\n  gl_FragColor = vec4(log(v_uv.x - 0.5)); }\n", spec);
  ASSERT_TRUE(out.ok) << out.log;
  ASSERT_EQ(map.size(), 64u);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(map[size_t(y * 8 + x)], x < 4 ? 1 : 0) << x << "," << y;
}

TEST(UndefinedFindingsExtra, WellDefinedShadersHaveNoFindings) {
  testing::DrawSpec spec;
  spec.ub = ir::UbPolicy::kWarn;
  testing::RenderOutput out = testing::render(
      std::string(kHeader) +
          "void main() {\n  vec3 n = normalize(vec3(v_uv, 1.0));\n  float s = pow(max(n.z, 0.0) + 0.5, 8.0);\n"
          "  gl_FragColor = vec4(sqrt(v_uv.x) + log(v_uv.y + 1.0) + s + smoothstep(0.0, 1.0, v_uv.x) +\n"
          "                      refract(n, vec3(0.0, 0.0, 1.0), 1.5).x); }\n",
      spec);
  ASSERT_TRUE(out.ok) << out.log;
  EXPECT_TRUE(out.diagnostics.empty()) << format_diagnostics(out.diagnostics);
}

}  // namespace
}  // namespace fragcheck
