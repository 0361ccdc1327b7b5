// The fp64 policy (Executor<Fp64Policy>, interp/policy.h): every float operation in binary64,
// glibc's double libm for the built-ins, constants and the interface (uniforms, inputs,
// outputs, texture operands) in binary32. Each expected value is computed here in double the
// way the spec's operations define it, then rounded once to the binary32 output.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "frontend/frontend.h"
#include "interp/uniforms.h"
#include "ir/print.h"
#include "tests/support/render.h"

namespace fragcheck {
namespace {

using ir::PrecisionPolicy;

std::array<float, 4> run(const std::string& body, PrecisionPolicy p, double u = 0, double v = 0, int ui = 0,
                         bool optimize = true) {
  std::string fs = "#version 300 es\nprecision highp float;\nprecision highp int;\n"
                   "uniform float u;\nuniform float v;\nuniform int ui;\nin vec2 v_uv;\n"
                   "layout(location = 0) out vec4 o;\nvoid main() {\n  o = vec4(0.0);\n" +
                   body + "\n}\n";
  testing::DrawSpec spec;
  spec.width = spec.height = 2;
  spec.precision = p;
  spec.optimize = optimize;
  spec.uniforms = [=](interp::UniformStore& s) {
    s.set("u", {u});
    s.set("v", {v});
    s.set("ui", {double(ui)});
  };
  testing::RenderOutput out = testing::render(fs, spec, testing::kPassthroughVS300);
  EXPECT_TRUE(out.ok) << out.log;
  if (!out.ok) return {};
  return testing::pixel(out, 0, 0);
}

TEST(Fp64, ArithmeticKeepsWhatBinary32Loses) {
  // 1e8 + 1 is not a binary32 value (the spacing there is 8), so fp32 gives 0 and fp64 gives 1.
  const std::string body = "o.x = (u + v) - u;";
  EXPECT_EQ(run(body, PrecisionPolicy::kFp32, 1e8, 1.0)[0], 0.0f);
  EXPECT_EQ(run(body, PrecisionPolicy::kFp64, 1e8, 1.0)[0], 1.0f);
}

TEST(Fp64, ALoopAccumulatesInBinary64) {
  const std::string body = "float s = 0.0; for (int i = 0; i < ui; ++i) s += u; o.x = s - 1000.0 * u;";
  const float tenth = 0.1f;
  double s64 = 0;
  float s32 = 0;
  for (int i = 0; i < 10000; ++i) s64 += double(tenth), s32 += tenth;
  EXPECT_EQ(run(body, PrecisionPolicy::kFp64, tenth, 0, 10000)[0], float(s64 - 1000.0 * double(tenth)));
  EXPECT_EQ(run(body, PrecisionPolicy::kFp32, tenth, 0, 10000)[0], s32 - 1000.0f * tenth);
  EXPECT_NE(float(s64 - 1000.0 * double(tenth)), s32 - 1000.0f * tenth);
}

TEST(Fp64, BuiltInsUseTheDoubleLibm) {
  const float x = 1.0e6f, y = 0.7f;
  auto c = run("o = vec4(sin(u), exp(v), pow(v, 3.3), atan(u, v));", PrecisionPolicy::kFp64, x, y);
  EXPECT_EQ(c[0], float(std::sin(double(x))));
  EXPECT_EQ(c[1], float(std::exp(double(y))));
  EXPECT_EQ(c[2], float(std::pow(double(y), double(3.3f))));
  EXPECT_EQ(c[3], float(std::atan2(double(x), double(y))));
  // Derived built-ins are lowered to the same ops, so they run in binary64 too.
  c = run("o.x = length(vec3(u, v, 1.0)) - u;", PrecisionPolicy::kFp64, 3000.0f, 0.001f);
  const double len = std::sqrt(3000.0 * 3000.0 + double(0.001f) * double(0.001f) + 1.0);
  EXPECT_EQ(c[0], float(len - 3000.0));
}

TEST(Fp64, ConstantsAreTheirBinary32ValuesAndAreNotFoldedInBinary32) {
  // A literal is a float: 0.1 is binary32's 0.1, widened exactly.
  EXPECT_EQ(run("o.x = (u * 0.1 - 0.1) * 1e9;", PrecisionPolicy::kFp64, 1.0)[0], 0.0f);
  // a + 1 - a of a constant 2^24: the folder would round it in binary32 to 0; fp64 computes 1.
  const std::string body = "float a = 16777216.0; o.x = (a + 1.0) - a;";
  EXPECT_EQ(run(body, PrecisionPolicy::kFp32)[0], 0.0f);
  EXPECT_EQ(run(body, PrecisionPolicy::kFp64)[0], 1.0f);
  EXPECT_EQ(run(body, PrecisionPolicy::kFp64, 0, 0, 0, /*optimize=*/false)[0], 1.0f);
}

TEST(Fp64, BitConversionsSeeTheBinary32Encoding) {
  // floatBitsToInt of a binary64 value is the encoding of its binary32 rounding.
  auto c = run("o.x = float(floatBitsToInt(u * 3.0) - floatBitsToInt(u)); o.y = intBitsToFloat(ui);",
               PrecisionPolicy::kFp64, 1.0, 0, std::bit_cast<int32_t>(2.5f));
  EXPECT_EQ(c[0], float(std::bit_cast<int32_t>(3.0f) - std::bit_cast<int32_t>(1.0f)));
  EXPECT_EQ(c[1], 2.5f);
}

TEST(Fp64, IntegersStay32BitTwosComplement) {
  auto c = run("int k = ui * 65536; o.x = float(k); uint w = uint(ui) * 4294967295u; o.y = float(w);",
               PrecisionPolicy::kFp64, 0, 0, 65536 + 3);
  EXPECT_EQ(c[0], float(int32_t(uint32_t(65536 + 3) * 65536u)));
  EXPECT_EQ(c[1], float(uint32_t(65536 + 3) * 4294967295u));
}

TEST(Fp64, OutputsRoundOnceToBinary32) {
  // u * u / u of 1e30: binary32 overflows to inf on the way, binary64 does not.
  EXPECT_TRUE(std::isinf(run("o.x = u * u / u;", PrecisionPolicy::kFp32, 1e30)[0]));
  EXPECT_EQ(run("o.x = u * u / u;", PrecisionPolicy::kFp64, 1e30)[0], 1e30f);
  // ... but a value beyond binary32 at the output is inf there.
  EXPECT_TRUE(std::isinf(run("o.x = u * u;", PrecisionPolicy::kFp64, 1e30)[0]));
}

TEST(Fp64, InputsDerivativesAndBothStagesRunInBinary64) {
  // v_uv comes from the vertex stage (itself fp64) in binary32; the fragment stage's
  // arithmetic on it and its derivatives are binary64, rounded once at the output.
  // v_uv.x * u is a 24-bit value near 2^-12, so 4096 plus it needs 49 bits: exact in binary64,
  // rounded to binary32's step of 2^-11 there.
  const std::string body =
      "float big = v_uv.x * u + 4096.0; o.x = dFdx(big) * 1000.0; o.y = (big - 4096.0) - v_uv.x * u;";
  auto c = run(body, PrecisionPolicy::kFp64, 0.001f);
  auto c32 = run(body, PrecisionPolicy::kFp32, 0.001f);
  EXPECT_EQ(c[1], 0.0f);
  EXPECT_NE(c32[1], 0.0f);
  EXPECT_EQ(c[0], float(1000.0 * (0.5 * double(0.001f))));  // v_uv.x steps by 0.5 across the 2x2 quad
  EXPECT_NE(c[0], c32[0]);
}

TEST(Fp64, TheIrSaysTheModuleIsBinary64) {
  frontend::CompileOptions o;
  o.precision = PrecisionPolicy::kFp64;
  frontend::StageResult r = frontend::compile_stage({"void main() { gl_FragColor = vec4(1.0); }", "t.frag"},
                                                    ir::Stage::kFragment, o);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.module.binary64);
  EXPECT_NE(ir::print_module(r.module).find("binary64"), std::string::npos) << ir::print_module(r.module);
}

}  // namespace
}  // namespace fragcheck
