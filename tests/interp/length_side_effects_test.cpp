// `.length()` of an expression with side effects: the length of a sized array is a constant, but
// the expression is still evaluated (`int c = (a = b).length();` assigns a). glslang folds the
// call and drops the expression; the frontend rewrites it to `(E, N)` first
// (frontend/source_locate.h, find_lengths_of_expressions).
#include <gtest/gtest.h>

#include "frontend/frontend.h"
#include "frontend/source_locate.h"
#include "interp/uniforms.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

std::array<float, 4> run(const std::string& functions, const std::string& body, double u = 5.0) {
  const std::string fs = "#version 300 es\nprecision highp float;\nuniform float u;\nout vec4 o;\n" + functions +
                         "void main() {\n" + body + "\n}\n";
  testing::DrawSpec spec;
  spec.width = spec.height = 2;
  spec.uniforms = [=](interp::UniformStore& s) { s.set("u", {u}); };
  testing::RenderOutput out = testing::render(fs, spec, testing::kPassthroughVS300);
  EXPECT_TRUE(out.ok) << out.log;
  return out.ok ? testing::pixel(out, 0, 0) : std::array<float, 4>{};
}

TEST(LengthSideEffects, AnAssignmentInsideIsPerformed) {
  auto c = run("", R"(
  float a[3] = float[3](0.0, 0.0, 0.0);
  float b[3] = float[3](u, 2.0, 3.0);
  int n = (a = b).length();
  o = vec4(a[0], float(n), a[2], 0.0);)");
  EXPECT_EQ(c[0], 5.0f);
  EXPECT_EQ(c[1], 3.0f);
  EXPECT_EQ(c[2], 3.0f);
}

TEST(LengthSideEffects, ConstructorsAndCallsAreEvaluated) {
  auto c = run(R"(
float counter = 0.0;
float[4] make(float x) { counter += x; return float[4](x, x, x, x); }
)",
               R"(
  int i = 0;
  int d = float[2](float(i++), 1.0).length();
  int e = make(u).length() + make(1.0).length();
  o = vec4(float(i), float(d), float(e), counter);)");
  EXPECT_EQ(c[0], 1.0f);  // i++ ran
  EXPECT_EQ(c[1], 2.0f);
  EXPECT_EQ(c[2], 8.0f);
  EXPECT_EQ(c[3], 6.0f);  // both calls ran
}

TEST(LengthSideEffects, PlainArraysAndTheirColumnsAreLeftAlone) {
  auto c = run("", R"(
  float a[5];
  o = vec4(float(a.length()), 0.0, 0.0, 1.0);)");
  EXPECT_EQ(c[0], 5.0f);
  const std::string src = "int n = a.length() + (x).length() + b[1].length();\n";
  std::vector<frontend::LengthOfExpression> found = frontend::find_lengths_of_expressions(src);
  ASSERT_EQ(found.size(), 1u);  // only the parenthesized receiver
  EXPECT_TRUE(found[0].parenthesized);
  std::string text = src;
  ASSERT_TRUE(frontend::rewrite_lengths_of_expressions(text, found, {7}));
  EXPECT_EQ(text, "int n = a.length() + (x, 7)       + b[1].length();\n");
  EXPECT_EQ(text.size(), src.size());
}

TEST(LengthSideEffects, ErrorsAfterTheRewriteKeepTheirColumns) {
  frontend::StageResult r = frontend::compile_stage(
      {"#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { float a[2]; float b[2]; int n = (a = b).length() + undeclared_y; o = vec4(0.0); }\n",
       "t.frag"},
      ir::Stage::kFragment, {});
  ASSERT_FALSE(r.ok);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].line, 4);
  EXPECT_EQ(r.diagnostics[0].column, 66) << format_diagnostics(r.diagnostics);  // undeclared_y
}

}  // namespace
}  // namespace fragcheck
