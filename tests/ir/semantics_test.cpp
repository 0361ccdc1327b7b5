// ir/semantics.h, the one definition of every op, against values worked out from the specs
// (IEEE 754 binary16, GLSL ES 1.00 §4.5.2 / 3.00 §4.5.1 precision tables, GLSL §8 built-ins),
// and against the C++ library functions the interpreter called before it used this table.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "ir/eval.h"
#include "ir/op.h"
#include "ir/semantics.h"

namespace fragcheck {
namespace {

namespace sem = ir::sem;
uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }
const float kInf = std::numeric_limits<float>::infinity();

TEST(Semantics, QuantHalfRoundsToNearestEvenAtTies) {
  // binary16 has 10 fraction bits: between 1 and 2 the step is 2^-10.
  const float step = std::ldexp(1.0f, -10);
  EXPECT_EQ(sem::FQuantHalf(1.0f + step / 2), 1.0f);                      // tie: to the even 1.0
  EXPECT_EQ(sem::FQuantHalf(1.0f + 3 * step / 2), 1.0f + 2 * step);       // tie: to the even 1+2^-9
  EXPECT_EQ(sem::FQuantHalf(1.0f + step / 2 + std::ldexp(1.0f, -20)), 1.0f + step);  // above the tie
  EXPECT_EQ(sem::FQuantHalf(-(1.0f + step / 2)), -1.0f);
  EXPECT_EQ(sem::FQuantHalf(0.1f), 0.0999755859375f);  // 0x2e66
  EXPECT_EQ(sem::FQuantHalf(300.0f * 300.0f), kInf);   // 90000 > 65504
}

TEST(Semantics, QuantHalfOverflowsToInfinityPastTheLastTie) {
  // The largest binary16 is 65504; values from 65520 (the tie with 2^16) round to infinity.
  EXPECT_EQ(sem::FQuantHalf(65504.0f), 65504.0f);
  EXPECT_EQ(sem::FQuantHalf(65519.0f), 65504.0f);
  EXPECT_EQ(sem::FQuantHalf(65520.0f), kInf);
  EXPECT_EQ(sem::FQuantHalf(-65520.0f), -kInf);
  EXPECT_EQ(sem::FQuantHalf(kInf), kInf);
  EXPECT_TRUE(std::isnan(sem::FQuantHalf(std::numeric_limits<float>::quiet_NaN())));
}

TEST(Semantics, QuantHalfKeepsSubnormals) {
  const float tiny = std::ldexp(1.0f, -24);  // the smallest binary16 subnormal
  EXPECT_EQ(sem::FQuantHalf(tiny), tiny);
  EXPECT_EQ(sem::FQuantHalf(3 * tiny), 3 * tiny);
  EXPECT_EQ(sem::FQuantHalf(tiny / 2), 0.0f);          // tie between 0 and 2^-24: to even (0)
  EXPECT_EQ(sem::FQuantHalf(tiny * 1.5f), 2 * tiny);   // tie between 1 and 2 steps: to even (2)
  EXPECT_EQ(sem::FQuantHalf(tiny * 0.75f), tiny);
  EXPECT_EQ(bits(sem::FQuantHalf(-tiny / 4)), bits(-0.0f));  // the sign survives underflow
  EXPECT_EQ(sem::FQuantHalf(std::ldexp(1.0f, -14)), std::ldexp(1.0f, -14));  // smallest normal
}

TEST(Semantics, QuantHalfIsTheNearestHalfForEveryHalfInterval) {
  // Every binary16 value is kept, and the midpoint between two neighbours goes to the even one.
  for (uint32_t h = 0; h < 0x7c00u; ++h) {
    float v = sem::half2f(h);
    ASSERT_EQ(bits(sem::FQuantHalf(v)), bits(v)) << h;
    float next = sem::half2f(h + 1);
    if (h + 1 < 0x7c00u) {
      float mid = v + (next - v) / 2;  // exact in binary32
      ASSERT_EQ(sem::FQuantHalf(mid), (h & 1u) ? next : v) << h;
    }
  }
}

TEST(Semantics, QuantHalfIsTheBinary16ConversionRoundTrip) {
  // The branch-free rounding against the bit conversions (f2half, half2f), on random words and
  // on every binary32 near binary16's boundaries (subnormal/normal, overflow).
  std::mt19937 rng(3);
  auto check = [](float x) {
    if (std::isnan(x)) return;
    ASSERT_EQ(bits(sem::FQuantHalf(x)), bits(sem::half2f(sem::f2half(x)))) << x;
  };
  for (int k = 0; k < 2000000; ++k) check(std::bit_cast<float>(uint32_t(rng())));
  for (float edge : {std::ldexp(1.0f, -14), std::ldexp(1.0f, -24), 65504.0f, 65520.0f, 1.0f})
    for (int d = -5000; d <= 5000; ++d) {
      check(std::bit_cast<float>(std::bit_cast<uint32_t>(edge) + uint32_t(d)));
      check(-std::bit_cast<float>(std::bit_cast<uint32_t>(edge) + uint32_t(d)));
    }
}

TEST(Semantics, QuantLowpIsFixedPointOfTheMinimumRange) {
  // lowp: range (-2, 2), absolute precision 2^-8 (ES 1.00 §4.5.2, ES 3.00 §4.5.1).
  EXPECT_EQ(sem::FQuantLowp(0.5f), 0.5f);
  EXPECT_EQ(sem::FQuantLowp(1.0f / 3.0f), 85.0f / 256.0f);
  EXPECT_EQ(sem::FQuantLowp(0.5f / 256.0f), 0.0f);          // tie: to even (0)
  EXPECT_EQ(sem::FQuantLowp(1.5f / 256.0f), 2.0f / 256.0f);  // tie: to even (2)
  EXPECT_EQ(sem::FQuantLowp(1e-5f), 0.0f);                   // no subnormals below the step
  EXPECT_EQ(sem::FQuantLowp(3.0f), 2.0f);                    // saturates
  EXPECT_EQ(sem::FQuantLowp(-kInf), -2.0f);
  EXPECT_TRUE(std::isnan(sem::FQuantLowp(std::numeric_limits<float>::quiet_NaN())));
}

TEST(Semantics, IntegerWrapKeepsTheLowBitsTwosComplement) {
  EXPECT_EQ(sem::SWrap(32767, 16), 32767);
  EXPECT_EQ(sem::SWrap(32768, 16), -32768);
  EXPECT_EQ(sem::SWrap(-32769, 16), 32767);
  EXPECT_EQ(sem::SWrap(300 * 300, 16), 24464);  // 90000 - 2^16
  EXPECT_EQ(sem::SWrap(1024, 11), -1024);                            // ES 1.00 mediump: 10 bits + sign
  EXPECT_EQ(sem::SWrap(256, 9), -256);                               // lowp: 8 bits + sign
  EXPECT_EQ(sem::SWrap(-7, 32), -7);
  EXPECT_EQ(sem::SWrap(-7, 0), -7);  // not a width: unchanged
  EXPECT_EQ(sem::UWrap(65536u + 5u, 16), 5u);
  EXPECT_EQ(sem::UWrap(511u, 9), 511u);
  EXPECT_EQ(sem::UWrap(512u, 9), 0u);
  EXPECT_EQ(sem::UWrap(0xffffffffu, 32), 0xffffffffu);
}

TEST(Semantics, BuiltinRulesFromTheSpec) {
  float nan = std::numeric_limits<float>::quiet_NaN();
  // min/max are defined as y < x ? y : x and x < y ? y : x (GLSL ES 3.00 §8.3).
  EXPECT_EQ(sem::FMin(1.0f, nan), 1.0f);
  EXPECT_TRUE(std::isnan(sem::FMin(nan, 1.0f)));
  EXPECT_EQ(sem::FMax(1.0f, nan), 1.0f);
  EXPECT_EQ(bits(sem::FSign(-0.0f)), bits(-0.0f));
  EXPECT_EQ(sem::FSign(-3.0f), -1.0f);
  EXPECT_EQ(sem::FRound(2.5f), 3.0f);
  EXPECT_EQ(sem::FRoundEven(2.5f), 2.0f);
  EXPECT_EQ(sem::FRoundEven(-3.5f), -4.0f);
  EXPECT_EQ(sem::FFract(-0.25f), 0.75f);
  EXPECT_EQ(sem::FInvSqrt(4.0f), 0.5f);
  // Conversions truncate toward zero and saturate; NaN gives 0 (docs/semantics.md).
  EXPECT_EQ(sem::F2S(-2.7f), -2);
  EXPECT_EQ(sem::F2S(1e10f), INT32_MAX);
  EXPECT_EQ(sem::F2S(nan), 0);
  EXPECT_EQ(sem::F2U(-1.0f), 0u);
  // Integer division and shifts are total (docs/semantics.md).
  EXPECT_EQ(sem::SDiv(5, 0), -1);
  EXPECT_EQ(sem::SDiv(-5, 0), 1);
  EXPECT_EQ(sem::SDiv(INT32_MIN, -1), INT32_MIN);
  EXPECT_EQ(sem::SMod(INT32_MIN, -1), 0);
  EXPECT_EQ(sem::UDiv(5u, 0u), 0xffffffffu);
  EXPECT_EQ(sem::UMod(5u, 0u), 5u);
  EXPECT_EQ(sem::Shl(1u, 33u), 2u);
  EXPECT_EQ(sem::SShr(-8, 1u), -4);
  EXPECT_EQ(sem::SAbs(INT32_MIN), INT32_MIN);
}

TEST(Semantics, LibmOpsAreTheBinary32LibraryFunctions) {
  // What the interpreter computed with std:: on floats before it called this table, and what
  // glibc's binary32 libm gives at run time; the opaque operand keeps constant folding out.
  std::mt19937 rng(5);
  for (int k = 0; k < 20000; ++k) {
    float x = std::bit_cast<float>(uint32_t(rng())), y = std::bit_cast<float>(uint32_t(rng()));
    ASSERT_EQ(bits(sem::FSin(x)), bits(std::sin(x))) << x;
    ASSERT_EQ(bits(sem::FCos(x)), bits(std::cos(x))) << x;
    ASSERT_EQ(bits(sem::FExp(x)), bits(std::exp(x))) << x;
    ASSERT_EQ(bits(sem::FLog2(x)), bits(std::log2(x))) << x;
    ASSERT_EQ(bits(sem::FPow(x, y)), bits(std::pow(x, y))) << x << " " << y;
    ASSERT_EQ(bits(sem::FAtan2(x, y)), bits(std::atan2(x, y))) << x << " " << y;
    ASSERT_EQ(bits(sem::FSqrt(x)), bits(std::sqrt(x))) << x;
    ASSERT_EQ(bits(sem::FTanh(x)), bits(std::tanh(x))) << x;
  }
}

TEST(Semantics, TheFolderEvaluatesEveryScalarOpThroughTheTable) {
  // Every op ops.def does not mark OP_NONSCALAR folds, with semantics.h's result.
  int scalar = 0;
  for (int k = 0; k < ir::kOpCount; ++k) {
    ir::Op op = ir::Op(k);
    uint32_t args[3] = {bits(1.5f), bits(2.0f), 0u}, out = 0xdeadbeefu;
    bool folded = ir::eval_scalar_op(op, args, &out);
    EXPECT_EQ(folded, ir::is_pure_scalar_op(op)) << ir::op_name(op);
    scalar += folded;
  }
  EXPECT_EQ(scalar, ir::kOpCount - 7);  // all but DFdx, DFdy, LoadIdx, StoreIdx, Sample, Check(NewInf)
  uint32_t args[2] = {bits(300.0f), 0u}, out = 0;
  ASSERT_TRUE(ir::eval_scalar_op(ir::Op::kFQuantHalf, args, &out));
  EXPECT_EQ(out, bits(300.0f));
  uint32_t wrap[2] = {uint32_t(90000), 16u};
  ASSERT_TRUE(ir::eval_scalar_op(ir::Op::kSWrap, wrap, &out));
  EXPECT_EQ(int32_t(out), 24464);
}

}  // namespace
}  // namespace fragcheck
