// Float literals are binary32 values (GLSL ES 3.00 §4.1.4: "If the value of the floating point
// number is too large (small) to be stored as a single precision value, it is converted to
// positive (negative) infinity"), also where glslang folds constant expressions in double
// (frontend/source_locate.h, binary32_literals).
#include <gtest/gtest.h>

#include <cmath>

#include "frontend/frontend.h"
#include "frontend/source_locate.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

std::array<float, 4> run(const std::string& body) {
  const std::string fs = "#version 300 es\nprecision highp float;\nuniform float u;\nout vec4 o;\nvoid main() {\n" + body + "\n}\n";
  testing::DrawSpec spec;
  spec.width = spec.height = 2;
  testing::RenderOutput out = testing::render(fs, spec, testing::kPassthroughVS300);
  EXPECT_TRUE(out.ok) << out.log;
  return out.ok ? testing::pixel(out, 0, 0) : std::array<float, 4>{};
}

TEST(FloatLiterals, TooLargeIsInfinityEvenWhereGlslangFolds) {
  // isinf(1.0e40) and the comparison are folded by glslang before fragcheck sees them.
  auto c = run("o = vec4(isinf(1.0e40) ? 1.0 : 0.0, -1.0e40 < -3.0e38 ? 1.0 : 0.0, 2.0e38 * 10.0 > 3.4e38 ? 1.0 : 0.0, 0.0);\n"
               "float f = 1.0e40; o.w = isinf(f) && f > 0.0 ? 1.0 : 0.0;");
  EXPECT_EQ(c[0], 1.0f);  // infinity
  EXPECT_EQ(c[1], 1.0f);  // negative infinity
  EXPECT_EQ(c[2], 1.0f);  // an in-range literal is unchanged
  EXPECT_EQ(c[3], 1.0f);
  EXPECT_TRUE(std::isinf(run("o = vec4(1.0e40);")[0]));
  EXPECT_EQ(run("o = vec4(isinf(3.4e38) ? 1.0 : 0.0);")[0], 0.0f);  // FLT_MAX's neighbourhood is finite
}

TEST(FloatLiterals, TooSmallIsZero) {
  auto c = run("o = vec4(1.0e-50 == 0.0 ? 1.0 : 0.0, 1.0e-50 * 1.0e30, 1.0e-40 > 0.0 ? 1.0 : 0.0, 1.0);");
  EXPECT_EQ(c[0], 1.0f);
  EXPECT_EQ(c[1], 0.0f);
  EXPECT_EQ(c[2], 1.0f);  // 1e-40 is a binary32 subnormal, not zero
}

TEST(FloatLiterals, TheRewriteKeepsEveryColumn) {
  std::vector<frontend::Binary32Literal> found;
  const std::string src =
      "// 1.0e40 in a comment stays\nfloat a = 1.0e40 + b1e40 + 0x1e40 + 1e-60f + 1.5;\n/* 2e99 */ float c = .5e-70;\n";
  const std::string out = frontend::binary32_literals(src, &found);
  EXPECT_EQ(out.size(), src.size());
  EXPECT_EQ(out, "// 1.0e40 in a comment stays\nfloat a = 9e9999 + b1e40 + 0x1e40 + 0.000f + 1.5;\n/* 2e99 */ float c = 0.0000;\n");
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].at.line, 2);
  EXPECT_EQ(found[0].at.column, 11);
  EXPECT_TRUE(found[0].rewritten);
  // An error after a rewritten literal on the same line is still reported at its column.
  frontend::StageResult r = frontend::compile_stage(
      {"#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { o = vec4(1.0e40 + undeclared_x); }\n", "t.frag"},
      ir::Stage::kFragment, {});
  ASSERT_FALSE(r.ok);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].line, 4);
  EXPECT_EQ(r.diagnostics[0].column, 33);
}

TEST(FloatLiterals, AFourCharacterOverflowIsWarnedAbout) {
  // "1e39" has no same-length form that overflows double: it is said, with its place.
  frontend::StageResult r = frontend::compile_stage(
      {"#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { o = vec4(1e39); }\n", "t.frag"},
      ir::Stage::kFragment, {});
  ASSERT_TRUE(r.ok);
  bool warned = false;
  for (const Diagnostic& d : r.diagnostics)
    warned = warned || (d.severity == Severity::kWarning && d.line == 4 && d.column == 24 &&
                        d.message.find("1e39 is beyond binary32") != std::string::npos);
  EXPECT_TRUE(warned) << format_diagnostics(r.diagnostics);
  // Not folded, it still reaches the evaluator as infinity.
  EXPECT_TRUE(std::isinf(run("o = vec4(1e39);")[0]));
}

}  // namespace
}  // namespace fragcheck
