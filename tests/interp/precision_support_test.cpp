// Self-tests of tests/support/precision: the interval rounding is exact where it must be and
// outward where it must be, and the kernel harness reports wrong results instead of passing
// them. Without these, a checker that accepted everything would make every builtin test pass.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/precision.h"

namespace fragcheck::testing {
namespace {

using V = std::vector<double>;

TEST(BuiltinHarness, RoundOutKeepsExactValuesExact) {
  Interval one = round_out(1.0);
  EXPECT_EQ(one.lo, 1.0);
  EXPECT_EQ(one.hi, 1.0);
  Interval three = Interval(1.0) + Interval(2.0);
  EXPECT_EQ(three.lo, 3.0);
  EXPECT_EQ(three.hi, 3.0);
  Interval p = Interval(0.1f) * Interval(3.0);  // inexact: the two neighbours, nothing more
  EXPECT_EQ(ulp_distance(float(p.lo), float(p.hi)), 1);
  EXPECT_TRUE(p.contains(double(0.1f * 3.0f)));
}

TEST(BuiltinHarness, RoundOutAllowsFlushingAndOverflow) {
  Interval tiny = round_out(1e-40);
  EXPECT_TRUE(tiny.contains(0.0));
  Interval big = Interval(3e38) + Interval(3e38);
  EXPECT_TRUE(std::isinf(big.hi));
}

TEST(BuiltinHarness, DivisionIsTwoAndAHalfUlp) {
  Interval q = Interval(1.0) / Interval(3.0);
  double width = (q.hi - q.lo) / ulp32(1.0 / 3.0);
  EXPECT_GE(width, 5.0);
  EXPECT_LE(width, 6.0);
  Interval z = Interval(1.0) / Interval(0.0);  // unbounded: A2 only promises 2.5 ULP for |b| >= 2^-126
  EXPECT_TRUE(std::isinf(z.lo) && std::isinf(z.hi));
}

TEST(BuiltinHarness, VariantsCoverFlushedInputsAndBothZeros) {
  int calls = 0;
  Allowed a = over_variants({1e-40f, 0.0f}, [&](const V& v) {
    ++calls;
    return Allowed(Interval(v[0] + v[1]));
  });
  EXPECT_EQ(calls, 6);  // {1e-40, +0, -0} x {+0, -0}
  EXPECT_TRUE(a.contains(0.0f));
  EXPECT_TRUE(a.contains(1e-40f));
}

/// Runs `f`, intercepting the gtest failures it reports; returns how many there were.
template <class F>
int failures_of(F f) {
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    f();
  }
  return results.size();
}

TEST(BuiltinHarness, CheckerReportsAWrongReference) {
  // sin(0.5) is not 0: each of the four genType forms fails for both values (plus a summary)
  int n = failures_of([] { check_componentwise(Lang::kEs300, "sin(%a)", {{0.5f, 1.0f}}, [](const V&) { return Allowed(Interval(0.0)); }); });
  EXPECT_EQ(n, 4 * 3);
  // 1 + 2 is 3, not its neighbour: a one-ULP error is caught
  n = failures_of([] { check_componentwise(Lang::kEs100, "%a + %b", {{1.0f}, {2.0f}}, [](const V&) { return nearest(3.0000002); }); });
  EXPECT_EQ(n, 4 * 2);
  n = failures_of([] { check_componentwise(Lang::kEs100, "%a + %b", {{1.0f}, {2.0f}}, [](const V&) { return nearest(3.0); }); });
  EXPECT_EQ(n, 0);
}

TEST(BuiltinHarness, KernelMapsCasesToPixelsAcrossDraws) {
  // more cases than one 16x16 draw: each case must come back in its own slot
  std::vector<float> xs;
  for (int k = 0; k < 4 * 700; ++k) xs.push_back(float(k));
  Kernel k;
  k.outputs = 2;
  k.body = "r0 = a * 2.0 + 1.0; r1 = intBitsToFloat(ivec4(a) * 3);";
  KernelResult r = run_kernel(k, {pack_floats(xs)});
  ASSERT_TRUE(r.ok) << r.log;
  ASSERT_EQ(r.out[0].size(), 700u);
  for (size_t n = 0; n < xs.size(); ++n) {
    ASSERT_EQ(r.f(n / 4, int(n % 4)), 2.0f * float(n) + 1.0f) << n;
    ASSERT_EQ(r.i(n / 4, int(n % 4), 1), 3 * int(n)) << n;
  }
  k.lang = Lang::kEs100;  // one colour output: compiled per output
  k.body = "r0 = a * 2.0 + 1.0; r1 = a - 1.0;";
  r = run_kernel(k, {pack_floats(xs)});
  ASSERT_TRUE(r.ok) << r.log;
  for (size_t n = 0; n < xs.size(); n += 37) {
    ASSERT_EQ(r.f(n / 4, int(n % 4), 0), 2.0f * float(n) + 1.0f) << n;
    ASSERT_EQ(r.f(n / 4, int(n % 4), 1), float(n) - 1.0f) << n;
  }
}

TEST(BuiltinHarness, KernelReportsCompileErrors) {
  Kernel k;
  k.body = "r0 = undefined_function(a);";
  KernelResult r = run_kernel(k, {{fv(1)}});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.log.find("undefined_function"), std::string::npos) << r.log;
}

}  // namespace
}  // namespace fragcheck::testing
