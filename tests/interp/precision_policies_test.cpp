// The precision policies (ir/passes/lower_precision.cpp) against the GLSL ES precision rules,
// one rule a test: default precision, explicit qualifiers, the operation's precision from its
// operands, constants, built-ins, uniforms and inputs read at their precision, integer widths.
// Each shader writes a highp ES 3.00 output (a mediump one would round the answer itself), and
// the expected values are worked out by hand from binary16 and the spec's minimum formats.
#include <gtest/gtest.h>

#include <cmath>

#include "interp/uniforms.h"
#include "ir/passes/passes.h"
#include "ir/print.h"
#include "ir/semantics.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

using ir::PrecisionPolicy;
namespace sem = ir::sem;

constexpr float kThird = 1.0f / 3.0f;
// binary16 values, by hand: 1/3 = 0x3555 = 0.333251953125, 0.1 = 0x2e66, sqrt(2) = 0x3da8.
constexpr float kThirdHalf = 0.333251953125f;
constexpr float kTenthHalf = 0.0999755859375f;
constexpr float kSqrt2Half = 1.4140625f;

std::array<float, 4> run(const std::string& body, PrecisionPolicy p, std::function<void(interp::UniformStore&)> u,
                         const std::string& prologue = "precision mediump float;\nprecision mediump int;\n") {
  std::string fs = "#version 300 es\n" + prologue +
                   "uniform highp float u;\nuniform highp float v;\nuniform mediump float um;\n"
                   "uniform highp int ui;\nlayout(location = 0) out highp vec4 o;\nvoid main() {\n  o = vec4(0.0);\n" +
                   body + "\n}\n";
  testing::DrawSpec spec;
  spec.width = spec.height = 2;
  spec.precision = p;
  spec.uniforms = std::move(u);
  testing::RenderOutput out = testing::render(fs, spec, testing::kPassthroughVS300);
  EXPECT_TRUE(out.ok) << out.log;
  if (!out.ok) return {};
  return testing::pixel(out, 0, 0);
}

auto uniforms(double u, double v = 0, double um = 0, int ui = 0) {
  return [=](interp::UniformStore& s) {
    s.set("u", {u});
    s.set("v", {v});
    s.set("um", {um});
    s.set("ui", {double(ui)});
  };
}

TEST(PrecisionPolicies, Fp32LeavesEveryValueBinary32) {
  auto c = run("float m = u; o.x = m; o.y = m * 0.1; o.z = sqrt(u * 6.0);", PrecisionPolicy::kFp32, uniforms(kThird));
  EXPECT_EQ(c[0], kThird);
  EXPECT_EQ(c[1], kThird * 0.1f);
  EXPECT_EQ(c[2], std::sqrt(kThird * 6.0f));
}

TEST(PrecisionPolicies, DefaultPrecisionAppliesToUnqualifiedVariables) {
  // precision mediump float: the local m is mediump, so storing u in it rounds to binary16.
  EXPECT_EQ(run("float m = u; o.x = m;", PrecisionPolicy::kFp16, uniforms(kThird))[0], kThirdHalf);
  EXPECT_EQ(run("float m = u; o.x = m;", PrecisionPolicy::kEsMin, uniforms(kThird))[0], kThirdHalf);
  // ... and under a highp default nothing rounds.
  EXPECT_EQ(run("float m = u; o.x = m;", PrecisionPolicy::kFp16, uniforms(kThird), "precision highp float;\n")[0],
            kThird);
}

TEST(PrecisionPolicies, AnExplicitQualifierWinsOverTheDefault) {
  EXPECT_EQ(run("highp float h = u; o.x = h;", PrecisionPolicy::kFp16, uniforms(kThird))[0], kThird);
}

TEST(PrecisionPolicies, AnOperationRunsAtItsHighestOperandPrecision) {
  // mediump a times highp b is a highp multiply of a's binary16 value.
  auto c = run("mediump float a = u; highp float b = v; o.x = a * b;", PrecisionPolicy::kFp16, uniforms(kThird, 3.0));
  EXPECT_EQ(c[0], kThirdHalf * 3.0f);
  // Two mediump operands: the product is mediump even when a highp variable receives it.
  c = run("mediump float a = u; mediump float b = v; highp float r = a * b; o.x = r;", PrecisionPolicy::kFp16,
          uniforms(kThird, 3.0));
  EXPECT_EQ(c[0], sem::FQuantHalf(kThirdHalf * 3.0f));
  EXPECT_EQ(c[0], 1.0f);  // 0.999755859375 rounds to 1 in binary16 (ties to even)
}

TEST(PrecisionPolicies, AConstantTakesTheOperationsPrecision) {
  // 0.1 has no precision of its own: in a mediump multiply it is binary16's 0.1.
  auto c = run("mediump float a = u; highp float r = a * 0.1; o.x = r; highp float h = u; o.y = h * 0.1;",
               PrecisionPolicy::kFp16, uniforms(1.0));
  EXPECT_EQ(c[0], kTenthHalf);
  EXPECT_EQ(c[1], 0.1f);  // the same literal in a highp multiply
}

TEST(PrecisionPolicies, BuiltinsTakeTheirArgumentsPrecision) {
  auto c = run("mediump float a = u; highp float r = sqrt(a); o.x = r; o.y = sqrt(u);", PrecisionPolicy::kFp16,
               uniforms(2.0));
  EXPECT_EQ(c[0], kSqrt2Half);
  EXPECT_EQ(c[1], std::sqrt(2.0f));
}

TEST(PrecisionPolicies, UniformsAreReadAtTheirDeclaredPrecision) {
  // um is a mediump uniform: even a highp multiply (by the highp v) sees its binary16 value.
  auto c = run("highp float h = um * v; o.x = h;", PrecisionPolicy::kFp16, uniforms(0, 3.0, kThird));
  EXPECT_EQ(c[0], kThirdHalf * 3.0f);
  EXPECT_EQ(run("highp float h = um * v; o.x = h;", PrecisionPolicy::kFp32, uniforms(0, 3.0, kThird))[0],
            kThird * 3.0f);
  // By a constant the multiply itself is mediump, so its product is rounded as well.
  EXPECT_EQ(run("highp float h = um * 3.0; o.x = h;", PrecisionPolicy::kFp16, uniforms(0, 0, kThird))[0], 1.0f);
}

TEST(PrecisionPolicies, MediumFloatOverflowsToInfinityUnderFp16) {
  // 300 squared is 90000, past binary16's 65504: the mediump product is infinite.
  auto c = run("mediump float a = u; highp float r = a * a; o.x = r;", PrecisionPolicy::kFp16, uniforms(300.0));
  EXPECT_TRUE(std::isinf(c[0]));
  EXPECT_EQ(run("mediump float a = u; highp float r = a * a; o.x = r;", PrecisionPolicy::kFp32, uniforms(300.0))[0],
            90000.0f);
}

TEST(PrecisionPolicies, LowpIsFixedPointUnderEsMinAndBinary16UnderFp16) {
  auto body = "lowp float l = u; o.x = l;";
  EXPECT_EQ(run(body, PrecisionPolicy::kEsMin, uniforms(kThird))[0], 85.0f / 256.0f);
  EXPECT_EQ(run(body, PrecisionPolicy::kFp16, uniforms(kThird))[0], kThirdHalf);
  EXPECT_EQ(run(body, PrecisionPolicy::kEsMin, uniforms(5.0))[0], 2.0f);  // saturates at the range's end
}

TEST(PrecisionPolicies, MediumIntsWrapAtSixteenBitsInEs300) {
  // precision mediump int: ui * ui = 90000 wraps to 90000 - 65536.
  auto body = "int k = ui * ui; o.x = float(k);";
  EXPECT_EQ(run(body, PrecisionPolicy::kFp16, uniforms(0, 0, 0, 300))[0], 24464.0f);
  EXPECT_EQ(run(body, PrecisionPolicy::kEsMin, uniforms(0, 0, 0, 300))[0], 24464.0f);
  EXPECT_EQ(run(body, PrecisionPolicy::kFp32, uniforms(0, 0, 0, 300))[0], 90000.0f);
  EXPECT_EQ(run("highp int k = ui * ui; o.x = float(k);", PrecisionPolicy::kFp16, uniforms(0, 0, 0, 300))[0],
            90000.0f);
}

TEST(PrecisionPolicies, EsMinIntsFollowTheShadersVersion) {
  // GLSL ES 1.00 mediump int: (-2^10, 2^10), kept in 11 bits; 1100 wraps to 1100 - 2048.
  const std::string fs = R"(precision mediump float;
uniform int ui;
void main() {
  int k = ui + 100;
  gl_FragColor = vec4(float(k) / 2048.0 + 0.5, 0.0, 0.0, 1.0);
})";
  for (PrecisionPolicy p : {PrecisionPolicy::kFp32, PrecisionPolicy::kEsMin, PrecisionPolicy::kFp16}) {
    testing::DrawSpec spec;
    spec.width = spec.height = 2;
    spec.precision = p;
    spec.uniforms = [](interp::UniformStore& s) { s.set("ui", {1000.0}); };
    testing::RenderOutput out = testing::render(fs, spec);
    ASSERT_TRUE(out.ok) << out.log;
    float expected = p == PrecisionPolicy::kEsMin ? -948.0f : 1100.0f;
    EXPECT_EQ(testing::pixel(out, 0, 0)[0], sem::FQuantHalf(expected / 2048.0f + 0.5f))
        << ir::precision_policy_name(p);
  }
}

TEST(PrecisionPolicies, VertexShadersDefaultToHighp) {
  // Unqualified floats in a vertex shader are highp: fp16 changes nothing there.
  frontend::CompileOptions o;
  o.precision = PrecisionPolicy::kFp16;
  frontend::StageResult r = frontend::compile_stage(
      {"attribute vec4 p; varying vec4 c; void main() { c = p * 0.1; gl_Position = p; }", "t.vert"},
      ir::Stage::kVertex, o);
  ASSERT_TRUE(r.ok);
  std::string dump = ir::print_module(r.module);
  EXPECT_EQ(dump.find("fquant16"), std::string::npos) << dump;
}

TEST(PrecisionPolicies, DesktopGlslHasNoPrecisionsToLower) {
  frontend::CompileOptions o;
  o.precision = PrecisionPolicy::kEsMin;
  frontend::StageResult r = frontend::compile_stage(
      {"#version 120\nuniform float u; void main() { gl_FragColor = vec4(u * 0.1); }", "t.frag"},
      ir::Stage::kFragment, o);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(ir::print_module(r.module).find("fquant"), std::string::npos);
}

TEST(PrecisionPolicies, PolicyNamesRoundTrip) {
  for (PrecisionPolicy p : {PrecisionPolicy::kFp32, PrecisionPolicy::kFp16, PrecisionPolicy::kEsMin,
                            PrecisionPolicy::kFp64})
    EXPECT_EQ(ir::parse_precision_policy(ir::precision_policy_name(p)), p);
  EXPECT_FALSE(ir::parse_precision_policy("half"));
  EXPECT_EQ(ir::precision_policy_names(), "fp32, fp16, es-min, fp64");
}

}  // namespace
}  // namespace fragcheck
