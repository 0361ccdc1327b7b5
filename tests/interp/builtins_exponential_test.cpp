// Exponential functions: GLSL ES 1.00 §8.2 and GLSL ES 3.00 §8.2 (pow, exp, log, exp2, log2,
// sqrt, inversesqrt), checked against double references within the highp bounds of GLSL ES
// 3.00 §4.5.1 (SPEC-NOTES A2):
//   exp, exp2      (3 + 2|x|) ULP
//   log, log2      3 ULP outside [0.5, 2], absolute 2^-21 inside
//   inversesqrt    2 ULP
//   sqrt           inherited from 1.0 / inversesqrt(x): 2 ULP, then a 2.5 ULP division
//   pow(x, y)      inherited from exp2(y * log2(x)): the log2 error, scaled by |y| and rounded
//                  by the multiply, moves the exp2 argument, and exp2 adds (3 + 2|t|) ULP.
// The inherited bounds are computed by evaluating the defining expression on binary32
// intervals (tests/support/precision.h), as dEQP does. Results that underflow may be flushed
// to zero; results beyond the binary32 range must be +inf.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

#include "tests/support/precision.h"

namespace fragcheck::testing {
namespace {

using V = std::vector<double>;
constexpr double kInfD = std::numeric_limits<double>::infinity();
constexpr float kInf = std::numeric_limits<float>::infinity();

std::vector<float> exp_inputs(float lo, float hi, int steps) {
  std::vector<float> v = {0.0f, -0.0f, 1e-7f, -1e-7f, 1e-40f, 0.5f, -0.5f, 1.0f, -1.0f, 2.0f, -2.0f};
  for (int k = 0; k <= steps; ++k) v.push_back(lo + (hi - lo) * float(k) / float(steps));
  for (int k = int(lo); k <= int(hi); k += 7) v.push_back(float(k));  // integers: exp2 exact powers
  return v;
}

TEST(BuiltinExponential, Exp) {
  // exp overflows past 88.72 (result +inf) and reaches subnormals below -87.3 (may flush)
  std::vector<float> xs = exp_inputs(-103.0f, 90.0f, 191);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "exp(%a)", {xs}, [](const V& a) { return Allowed(exp_iv(a[0])); });
  }
}

TEST(BuiltinExponential, Exp2) {
  std::vector<float> xs = exp_inputs(-150.0f, 129.0f, 230);
  for (float x : {0.1f, 0.25f, -0.25f, 10.5f, 23.999f, -126.0f, -127.0f, 127.0f, 127.99f}) xs.push_back(x);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "exp2(%a)", {xs}, [](const V& a) { return Allowed(exp2_iv(a[0])); });
  }
}

std::vector<float> log_inputs() {
  std::vector<float> v = {1.0f, 2.0f, 0.5f, 4.0f, 8.0f, 0.25f, 1024.0f, 1.0f / 1024, 0.49999997f, 2.0000002f,
                          0.99999994f, 1.0000001f, 1.5f, 0.75f, 10.0f, 0.1f, 2.718281828f, 1e-30f, 1e30f,
                          FLT_MAX, 1.1754944e-38f, 3.0f, 7.0f, 1e-3f, 65504.0f, 1.0001f, 0.9999f};
  for (int k = 1; k <= 60; ++k) v.push_back(0.45f + 0.03f * float(k));  // through [0.5, 2]
  for (int k = -120; k <= 120; k += 9) v.push_back(std::ldexp(1.37f, k));
  return v;
}

Allowed log_ref(double x, bool two) {
  if (x == kInfD) return Interval(kInfD);
  if (x <= 0) return Allowed::anything();  // undefined for x <= 0 (a flushed subnormal is 0)
  return two ? log2_iv(x) : log_iv(x);
}

TEST(BuiltinExponential, Log) {
  std::vector<float> xs = log_inputs();
  xs.push_back(kInf);
  xs.push_back(1e-40f);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "log(%a)", {xs}, [](const V& a) { return log_ref(a[0], false); });
  }
}

TEST(BuiltinExponential, Log2) {
  std::vector<float> xs = log_inputs();
  xs.push_back(kInf);
  xs.push_back(1e-40f);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "log2(%a)", {xs}, [](const V& a) { return log_ref(a[0], true); });
  }
}

TEST(BuiltinExponential, LogOfNonPositiveDoesNotCrash) {
  // undefined results; the evaluator must just run
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    Kernel k;
    k.lang = lang;
    k.body = "r0 = log(a) + log2(a) + pow(a, a) + sqrt(a) + inversesqrt(a);";
    KernelResult r = run_kernel(k, {{fv(0.0f, -1.0f, -0.0f, -kInf)}});
    EXPECT_TRUE(r.ok) << r.log;
  }
}

Allowed inversesqrt_ref(double x) {
  if (x == kInfD) return Interval(0.0);
  if (x <= 0) return Allowed::anything();
  return inversesqrt_iv(x);
}

Allowed sqrt_ref(double x) {
  if (x == kInfD) return Interval(kInfD);
  if (x < 0) return Allowed::anything();
  return sqrt_iv(x);
}

std::vector<float> sqrt_inputs() {
  std::vector<float> v = log_inputs();
  for (float x : {0.0f, -0.0f, 1e-40f, 2.0f, 9.0f, 16.0f, 0.0625f, 1e-38f, 1.9999999f, 3.9999998f}) v.push_back(x);
  for (int k = 1; k <= 40; ++k) v.push_back(float(k) * 0.37f);
  v.push_back(kInf);
  return v;
}

TEST(BuiltinExponential, Sqrt) {
  std::vector<float> xs = sqrt_inputs();
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "sqrt(%a)", {xs}, [](const V& a) { return sqrt_ref(a[0]); });
  }
}

TEST(BuiltinExponential, InverseSqrt) {
  std::vector<float> xs;
  for (float x : sqrt_inputs())
    if (x > 0) xs.push_back(x);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "inversesqrt(%a)", {xs}, [](const V& a) { return inversesqrt_ref(a[0]); });
  }
}

/// pow(x, y) = exp2(y * log2(x)); undefined for x < 0, and for x = 0 with y <= 0. At x = 0
/// and y > 0 the definition gives exp2(-inf) = 0.
Allowed pow_ref(double x, double y) {
  if (x < 0 || (x == 0 && y <= 0)) return Allowed::anything();
  if (x == 0) return Interval(0.0);
  return exp2_iv(Interval(y) * log2_iv(x));
}

TEST(BuiltinExponential, Pow) {
  std::vector<float> xs = {1e-3f, 0.01f, 0.1f, 0.5f, 0.9f, 1.0f, 1.1f, 1.5f, 2.0f, 3.0f, 10.0f, 100.0f, 1e4f, 0.0f, 7.389f, 1e-20f};
  std::vector<float> ys = {-3.0f, -1.5f, -1.0f, -0.5f, 0.0f, 0.5f, 1.0f, 2.0f, 2.5f, 3.0f, 7.3f, 10.0f, 0.333f, -12.0f, 1e-4f};
  auto p = all_pairs(xs, ys);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "pow(%a, %b)", p, [](const V& a) { return pow_ref(a[0], a[1]); });
  }
}

TEST(BuiltinExponential, PowBoundIsTheInheritedOne) {
  // The inherited bound is much wider than exp2's own when |y log2 x| is large. For pow(2, 20):
  // log2(2) may be off by 2^-21 (absolute, inside [0.5, 2]), so the exp2 argument by 20 * 2^-21
  // (exactly 5 ULP of 20, no extra rounding), which scales the result by 2^(+-20 * 2^-21), about
  // 55 ULP of 2^20; exp2 adds 3 + 2 * 20 = 43 ULP of its result, whose ULP halves below 2^20.
  // Check the interval machinery states exactly that, so the Pow test is neither vacuous nor
  // tight by accident.
  Allowed a = pow_ref(2.0, 20.0);
  ASSERT_EQ(a.parts.size(), 1u);
  double t = 20 * std::ldexp(1.0, -21), u = ulp32(1048576.0);
  double hi = std::exp2(20 + t) + (3 + 2 * (20 + t)) * u, lo = std::exp2(20 - t) - (3 + 2 * (20 - t)) * u / 2;
  EXPECT_NEAR(a.parts[0].hi, hi, u);
  EXPECT_NEAR(a.parts[0].lo, lo, u);
  EXPECT_TRUE(a.contains(1048576.0f));
  EXPECT_FALSE(a.contains(1048576.0f * 1.0001f));
}

}  // namespace
}  // namespace fragcheck::testing
