// The spec's bounds on intervals (reference/spec_bounds): formats against hand-worked values,
// each primitive's bound against its allowance, and real evaluations inside the bounds:
// binary32 (glibc's float libm, what fp32 runs) at highp and binary16 arithmetic at mediump.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference/spec_bounds/primitives.h"

namespace fragcheck {
namespace {

namespace sb = reference::spec_bounds;
using sb::Interval;
using sb::Precision;

TEST(SpecBounds, FormatsHaveTheTablesMinimums) {
  const sb::FloatFormat h = sb::highp_format(), m = sb::mediump_format();
  EXPECT_EQ(h.ulp(1.5), std::ldexp(1.0, -23));
  EXPECT_EQ(h.ulp(1.0), std::ldexp(1.0, -24));  // Harrison: at 2^n, the step below
  EXPECT_EQ(m.ulp(1.5), std::ldexp(1.0, -9));   // relative 2^-10
  EXPECT_EQ(h.ulp(0.0), std::ldexp(1.0, -149));
  EXPECT_EQ(h.max_value(), double(std::numeric_limits<float>::max()));
  EXPECT_EQ(m.max_value(), (2.0 - std::ldexp(1.0, -9)) * 8192.0);
  EXPECT_EQ(h.round(1.0 + std::ldexp(1.0, -30), true), 1.0 + std::ldexp(1.0, -23));
  EXPECT_EQ(h.round(1.0 + std::ldexp(1.0, -30), false), 1.0);
  // A value between two binary32 values rounds out to both.
  Interval r = h.round_out(Interval::point(0.1));
  ASSERT_GT(double(0.1f), 0.1);  // binary32's 0.1 is above it, its lower neighbour below
  EXPECT_EQ(r.lo, double(std::nextafter(0.1f, 0.0f)));
  EXPECT_EQ(r.hi, double(0.1f));
  // Overflow: highp has infinities.
  EXPECT_TRUE(h.round_out(Interval::point(1e39)).contains(std::numeric_limits<double>::infinity()));
  // mediump is not exact: a binary32 or binary64 result is acceptable as well.
  EXPECT_TRUE(m.convert(Interval::point(0.1)).contains(0.1));
}

TEST(SpecBounds, CorrectlyRoundedOpsAllowOnlyTheNeighbours) {
  const Interval a = Interval::point(1.0), b = Interval::point(std::ldexp(1.0, -30));
  Interval s = sb::add(a, b, Precision::kHigh);
  EXPECT_TRUE(s.contains(1.0));
  EXPECT_TRUE(s.contains(1.0 + std::ldexp(1.0, -23)));
  EXPECT_FALSE(s.contains(1.0 + std::ldexp(1.0, -22)));
  EXPECT_FALSE(s.contains(1.0 - std::ldexp(1.0, -23)));
  EXPECT_FALSE(s.nan);
  // Exact results stay (almost) exact: 2 * 3 at highp allows only its neighbours.
  Interval p = sb::mul(Interval::point(2.0), Interval::point(3.0), Precision::kHigh);
  EXPECT_TRUE(p.contains(6.0));
  EXPECT_LE(p.hi - p.lo, 2 * std::ldexp(1.0, -21));
  EXPECT_TRUE(sb::add(Interval::point(INFINITY), Interval::point(-INFINITY), Precision::kHigh).nan);
}

TEST(SpecBounds, DivisionFollowsTheTable) {
  Interval q = sb::div(Interval::point(1.0), Interval::point(3.0), Precision::kHigh);
  EXPECT_TRUE(q.bounded());
  EXPECT_TRUE(q.contains(double(1.0f / 3.0f)));
  EXPECT_LE(q.hi - q.lo, 6 * std::ldexp(1.0, -25));  // 2.5 ULP each side, plus rounding
  EXPECT_TRUE(sb::div(Interval::point(1.0), Interval::point(0.0), Precision::kHigh).contains(INFINITY));
  EXPECT_TRUE(sb::div(Interval::point(0.0), Interval::point(0.0), Precision::kHigh).nan);
  EXPECT_FALSE(sb::div(Interval::point(1.0), Interval::of(-1.0, 1.0), Precision::kHigh).bounded());
  EXPECT_FALSE(sb::div(Interval::point(1.0), Interval::point(1e-39), Precision::kHigh).bounded());
}

TEST(SpecBounds, ComparisonsAreDecidedOnlyWhenTheyCanBe) {
  EXPECT_EQ(sb::less(Interval::of(0, 1), Interval::of(2, 3)), sb::Truth::kTrue);
  EXPECT_EQ(sb::less(Interval::of(2, 3), Interval::of(0, 1)), sb::Truth::kFalse);
  EXPECT_EQ(sb::less(Interval::of(0, 2), Interval::of(1, 3)), sb::Truth::kEither);
  EXPECT_EQ(sb::less_equal(Interval::of(0, 1), Interval::of(1, 3)), sb::Truth::kTrue);
  EXPECT_EQ(sb::less(Interval::point(NAN), Interval::point(1)), sb::Truth::kEither);
}

TEST(SpecBounds, DomainsGiveNaNOrInfinities) {
  EXPECT_TRUE(sb::log(Interval::point(-1.0), Precision::kHigh).nan);
  EXPECT_TRUE(sb::log(Interval::point(0.0), Precision::kHigh).contains(-INFINITY));
  EXPECT_TRUE(sb::inversesqrt(Interval::point(0.0), Precision::kHigh).contains(INFINITY));
  EXPECT_TRUE(sb::sqrt(Interval::point(0.0), Precision::kHigh).contains(0.0));
  EXPECT_TRUE(sb::asin(Interval::point(1.5), Precision::kHigh).nan);
  EXPECT_FALSE(sb::atan2(Interval::of(-1, 1), Interval::of(-1, 1), Precision::kHigh).bounded());
  // sin over a whole period reaches both extremes; over a small piece, only its own values.
  Interval s = sb::sin(Interval::of(0.0, 7.0), Precision::kHigh);
  EXPECT_EQ(s.lo, -1.0);
  EXPECT_EQ(s.hi, 1.0);
  Interval t = sb::sin(Interval::of(1.0, 2.0), Precision::kHigh);  // the maximum at pi/2 is inside
  EXPECT_TRUE(t.contains(1.0));
  EXPECT_FALSE(t.contains(0.8));
  EXPECT_TRUE(sb::sin(Interval::point(1e30), Precision::kHigh).contains(-1.0));
}

// The heart of it: a conforming implementation's results are inside. glibc's binary32 libm and
// IEEE binary32 arithmetic (what fp32 computes) must be inside the highp bounds for every input.
TEST(SpecBounds, Binary32ResultsAreInsideTheHighpBounds) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> any(-100.0f, 100.0f), pos(1e-6f, 1e4f), unit(-1.0f, 1.0f), small(-3.5f, 3.5f);
  auto pt = [](float v) { return Interval::point(double(v)); };
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    const float x = any(rng), y = any(rng), z = pos(rng), u = unit(rng), s = small(rng), e = std::uniform_real_distribution<float>(-20, 20)(rng);
    const Precision h = Precision::kHigh;
    auto expect_in = [&](const char* what, const Interval& bound, float value, double arg) {
      ++checked;
      ASSERT_TRUE(bound.contains(double(value))) << what << "(" << arg << ") = " << value << " outside [" << bound.lo
                                                  << ", " << bound.hi << "]";
    };
    expect_in("add", sb::add(pt(x), pt(y), h), x + y, x);
    expect_in("sub", sb::sub(pt(x), pt(y), h), x - y, x);
    expect_in("mul", sb::mul(pt(x), pt(y), h), x * y, x);
    if (y != 0) expect_in("div", sb::div(pt(x), pt(y), h), x / y, y);
    expect_in("inversesqrt", sb::inversesqrt(pt(z), h), 1.0f / std::sqrt(z), z);
    expect_in("sqrt", sb::sqrt(pt(z), h), std::sqrt(z), z);
    expect_in("exp", sb::exp(pt(e), h), std::exp(e), e);
    expect_in("exp2", sb::exp2(pt(e), h), std::exp2(e), e);
    expect_in("log", sb::log(pt(z), h), std::log(z), z);
    expect_in("log2", sb::log2(pt(z), h), std::log2(z), z);
    expect_in("pow", sb::pow(pt(z / 1000.0f + 0.01f), pt(s), h), std::pow(z / 1000.0f + 0.01f, s), s);
    expect_in("sin", sb::sin(pt(s), h), std::sin(s), s);
    expect_in("cos", sb::cos(pt(s), h), std::cos(s), s);
    expect_in("sin(large)", sb::sin(pt(x * 10.0f), h), std::sin(x * 10.0f), x * 10.0f);
    expect_in("asin", sb::asin(pt(u), h), std::asin(u), u);
    expect_in("acos", sb::acos(pt(u), h), std::acos(u), u);
    expect_in("atan", sb::atan(pt(x), h), std::atan(x), x);
    if (x != 0 || y != 0) expect_in("atan2", sb::atan2(pt(y), pt(x), h), std::atan2(y, x), y);
  }
  EXPECT_GT(checked, 300000);
}

/// binary16 rounding (ties to even), for the mediump check below.
double to_half(double v) {
  if (v == 0 || !std::isfinite(v)) return v;
  int e = 0;
  std::frexp(v, &e);
  const int exp = std::max(e - 1, -14);
  const double step = std::ldexp(1.0, exp - 10);
  const double r = std::nearbyint(v / step) * step;
  return std::fabs(r) > 65504 ? std::copysign(INFINITY, v) : r;
}

// mediump's minimum is looser than binary16 in range, not in precision: binary16 arithmetic on
// binary16 inputs in range is inside the mediump bounds.
TEST(SpecBounds, Binary16ResultsAreInsideTheMediumpBounds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-90.0, 90.0), pos(0.01, 90.0);
  const Precision m = Precision::kMedium;
  for (int k = 0; k < 20000; ++k) {
    const double x = to_half(d(rng)), y = to_half(d(rng)), z = to_half(pos(rng));
    const Interval px = Interval::point(x), py = Interval::point(y), pz = Interval::point(z);
    ASSERT_TRUE(sb::add(px, py, m).contains(to_half(x + y))) << x << " + " << y;
    ASSERT_TRUE(sb::mul(px, py, m).contains(to_half(x * y))) << x << " * " << y;
    ASSERT_TRUE(sb::div(px, pz, m).contains(to_half(x / z))) << x << " / " << z;
    ASSERT_TRUE(sb::sqrt(pz, m).contains(to_half(std::sqrt(z)))) << z;
  }
}

TEST(SpecBounds, IntervalsPropagateThroughAnExpression) {
  // normalize(v).x = v.x / sqrt(dot(v, v)) for v = (3, 4) with v.x known to +-1e-6: the bound
  // holds the exact 0.6 and stays narrow.
  const Precision h = Precision::kHigh;
  const Interval vx = Interval::of(3.0 - 1e-6, 3.0 + 1e-6), vy = Interval::point(4.0);
  const Interval len = sb::sqrt(sb::add(sb::mul(vx, vx, h), sb::mul(vy, vy, h), h), h);
  const Interval nx = sb::div(vx, len, h);
  EXPECT_TRUE(nx.contains(0.6));
  EXPECT_TRUE(nx.bounded());
  // Not as narrow as the true spread (±1.3e-7): v.x occurs twice (interval arithmetic's
  // dependency problem) and sqrt and / each allow several ULPs.
  EXPECT_LT(nx.hi - nx.lo, 5e-6);
}

}  // namespace
}  // namespace fragcheck
