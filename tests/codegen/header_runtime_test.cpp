// runtime/glsl_scalar.h against ir/semantics.h and the interpreter's kernels: the same bits
// for every edge case the semantics document names, over many inputs.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "codegen/header/runtime/glsl_scalar.h"
#include "ir/semantics.h"

namespace fragcheck {
namespace {

namespace rt = fragcheck_glsl;
namespace sem = ir::sem;

std::vector<float> float_samples() {
  std::vector<float> v = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 1.5f, -1.5f, 2.5f, -2.5f, 1e-45f, -1e-45f,
                          1e-38f, 3.4e38f, -3.4e38f, 2147483520.0f, 2147483648.0f, -2147483648.0f,
                          4294967040.0f, 4294967296.0f, 65504.0f, 65520.0f, 6e-8f, 3e-8f,
                          std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN()};
  std::mt19937 rng(7);
  for (int k = 0; k < 20000; ++k) v.push_back(std::bit_cast<float>(uint32_t(rng())));
  return v;
}

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

TEST(HeaderRuntime, FloatFunctionsMatchTheInterpreter) {
  std::vector<float> xs = float_samples();
  for (size_t k = 0; k < xs.size(); ++k) {
    float x = xs[k], y = xs[(k * 7 + 3) % xs.size()];
    ASSERT_EQ(bits(rt::f_sign(x)), bits(sem::f_sign(x))) << x;
    ASSERT_EQ(bits(rt::f_fract(x)), bits(sem::f_fract(x))) << x;
    ASSERT_EQ(bits(rt::f_round(x)), bits(sem::f_round(x))) << x;
    ASSERT_EQ(bits(rt::f_round_even(x)), bits(sem::f_round_even(x))) << x;
    ASSERT_EQ(bits(rt::f_invsqrt(x)), bits(sem::f_invsqrt(x))) << x;
    ASSERT_EQ(bits(rt::f_min(x, y)), bits(sem::f_min(x, y))) << x << " " << y;
    ASSERT_EQ(bits(rt::f_max(x, y)), bits(sem::f_max(x, y))) << x << " " << y;
    ASSERT_EQ(rt::f2s(x), sem::f2s(x)) << x;
    ASSERT_EQ(rt::f2u(x), sem::f2u(x)) << x;
    ASSERT_EQ(rt::f2half(x), sem::f2half(x)) << x;
    // The interpreter calls binary32 libm at run time; so does the runtime (opaque to folding).
    ASSERT_EQ(bits(rt::f_sin(x)), bits(std::sin(x))) << x;
    ASSERT_EQ(bits(rt::f_pow(x, y)), bits(std::pow(x, y))) << x << " " << y;
    ASSERT_EQ(bits(rt::f_exp2(x)), bits(std::exp2(x))) << x;
    ASSERT_EQ(bits(rt::f_log(x)), bits(std::log(x))) << x;
    ASSERT_EQ(bits(rt::f_atan2(x, y)), bits(std::atan2(x, y))) << x << " " << y;
  }
  // GLSL min/max with a NaN operand: y < x ? y : x, x < y ? y : x.
  float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(rt::f_min(1.0f, nan), 1.0f);
  EXPECT_TRUE(std::isnan(rt::f_min(nan, 1.0f)));
  EXPECT_EQ(bits(rt::f_sign(-0.0f)), bits(-0.0f));
  EXPECT_EQ(rt::f_round(2.5f), 3.0f);
  EXPECT_EQ(rt::f_round_even(2.5f), 2.0f);
}

TEST(HeaderRuntime, HalfConversionsMatchTheInterpreterForEveryHalf) {
  for (uint32_t h = 0; h < 0x10000u; ++h) {
    float a = rt::half2f(h), b = sem::half2f(h);
    ASSERT_EQ(bits(a), bits(b)) << h;
    ASSERT_EQ(bits(rt::half2f(h | 0xabcd0000u)), bits(b)) << "high bits are ignored, as Half2F's kernel does";
  }
}

TEST(HeaderRuntime, IntegerFunctionsMatchTheInterpreter) {
  std::vector<int32_t> is = {0, 1, -1, 2, -2, 3, -3, 7, 31, 32, 33, 64, -32, INT32_MIN, INT32_MAX, INT32_MIN + 1};
  std::mt19937 rng(11);
  for (int k = 0; k < 2000; ++k) is.push_back(int32_t(rng()));
  for (int32_t a : is)
    for (size_t j = 0; j < 40; ++j) {
      int32_t b = is[j];
      uint32_t ua = uint32_t(a), ub = uint32_t(b);
      ASSERT_EQ(rt::s_div(a, b), sem::s_div(a, b)) << a << " / " << b;
      ASSERT_EQ(rt::s_mod(a, b), sem::s_mod(a, b)) << a << " % " << b;
      ASSERT_EQ(rt::u_div(ua, ub), sem::u_div(ua, ub));
      ASSERT_EQ(rt::u_mod(ua, ub), sem::u_mod(ua, ub));
      ASSERT_EQ(rt::shl<uint32_t>(ua, ub), sem::shl(ua, ub));
      ASSERT_EQ(rt::s_shr(a, ub), sem::s_shr(a, ub));
      ASSERT_EQ(rt::u_shr(ua, ub), sem::u_shr(ua, ub));
      ASSERT_EQ(rt::i_add<uint32_t>(ua, ub), sem::i_add(ua, ub));
      ASSERT_EQ(rt::i_mul<int32_t>(ua, ub), int32_t(sem::i_mul(ua, ub)));
    }
  for (int32_t a : is) {
    ASSERT_EQ(rt::s_abs(a), sem::s_abs(a));
    ASSERT_EQ(rt::s_sign(a), sem::s_sign(a));
  }
  // The documented answers (docs/semantics.md).
  EXPECT_EQ(rt::s_div(5, 0), -1);
  EXPECT_EQ(rt::s_div(-5, 0), 1);
  EXPECT_EQ(rt::s_div(INT32_MIN, -1), INT32_MIN);
  EXPECT_EQ(rt::s_mod(INT32_MIN, -1), 0);
  EXPECT_EQ(rt::u_div(5u, 0u), 0xffffffffu);
  EXPECT_EQ(rt::u_mod(5u, 0u), 5u);
  EXPECT_EQ(rt::shl<int32_t>(1u, 33u), 2);
}

TEST(HeaderRuntime, BudgetsThrowWithThePlace) {
  uint64_t it = rt::kMaxLoopIterations - 1;
  EXPECT_NO_THROW(rt::count_iteration(it, "f.frag:3", 3));
  try {
    rt::count_iteration(it, "f.frag:3", 3);
    ADD_FAILURE() << "no throw";
  } catch (const rt::BudgetExceeded& e) {
    EXPECT_EQ(e.line, 3);
    EXPECT_NE(std::string(e.what()).find("f.frag:3: loop ran more than 1048576 iterations"), std::string::npos);
  }
  uint64_t executed = rt::kMaxInstructions;
  EXPECT_THROW(rt::charge(executed, 1, "f.frag:4", 4), rt::BudgetExceeded);
}

}  // namespace
}  // namespace fragcheck
