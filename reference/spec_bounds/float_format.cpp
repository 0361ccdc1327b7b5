// FloatFormat (float_format.h): ULPs, rounding to the format, and what storing a value in it
// may give, after dEQP's tcuFloatFormat.cpp as SPEC-NOTES.md A3 describes it.
#include "reference/spec_bounds/float_format.h"

#include <cmath>

namespace fragcheck::reference::spec_bounds {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// e with 2^e <= |x| < 2^(e+1), for finite non-zero x.
int binade(double x) {
  int e = 0;
  std::frexp(x, &e);  // |x| = m 2^e with m in [0.5, 1)
  return e - 1;
}

}  // namespace

double FloatFormat::max_value() const {
  return std::ldexp(2.0 - std::ldexp(1.0, -fraction_bits), max_exp);
}

double FloatFormat::ulp(double x, double count) const {
  if (std::isnan(x)) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(x)) return std::ldexp(count, max_exp - fraction_bits);
  int e = min_exp;
  if (x != 0) {
    e = binade(std::fabs(x));
    if (std::fabs(x) == std::ldexp(1.0, e)) --e;  // Harrison: at 2^n, the step below
  }
  if (e < min_exp) e = min_exp;  // never below the smallest quantum
  return std::ldexp(count, e - fraction_bits);
}

double FloatFormat::round(double x, bool upward) const {
  if (x == 0 || !std::isfinite(x)) return x;
  // The step at x; below 2^min_exp the format's subnormal step, which stays fixed.
  int e = binade(std::fabs(x));
  if (e < min_exp) e = min_exp;
  const double step = std::ldexp(1.0, e - fraction_bits);
  const double q = x / step;  // exact: a power-of-two scaling
  return (upward ? std::ceil(q) : std::floor(q)) * step;
}

namespace {

/// What a value at the format's precision but outside its exponent range may become.
Interval clamp_bound(const FloatFormat& f, double v) {
  const double maxv = f.max_value();
  if (std::fabs(v) > maxv) {
    const double sign = v < 0 ? -1.0 : 1.0;
    Interval r;
    if (f.infinities != Maybe::kNo) r = r | Interval::point(sign * kInf);
    if (f.infinities != Maybe::kYes) r = r | Interval::point(sign * maxv);
    return r;
  }
  if (v != 0 && std::fabs(v) < std::ldexp(1.0, f.min_exp)) {
    Interval r;
    if (f.subnormals != Maybe::kNo) r = r | Interval::point(v);
    if (f.subnormals != Maybe::kYes) r = r | Interval::point(0.0);
    return r;
  }
  return Interval::point(v);
}

Interval clamp(const FloatFormat& f, double lo, double hi, bool nan) {
  Interval r = Interval::of(lo, hi);
  if (lo <= hi) r = r | clamp_bound(f, lo) | clamp_bound(f, hi);
  // An interval reaching past max holds values that overflow: their results too.
  const double maxv = f.max_value();
  if (hi > maxv && f.infinities != Maybe::kYes) r.hi = std::max(r.hi, maxv);
  if (lo < -maxv && f.infinities != Maybe::kYes) r.lo = std::min(r.lo, -maxv);
  if (f.infinities == Maybe::kNo) {
    r.hi = std::min(r.hi, maxv);
    r.lo = std::max(r.lo, -maxv);
  } else {
    // A finite bound beyond the range overflows: to the infinity (round to nearest) or to the
    // largest value (any other rounding), so the hull reaches both.
    if (r.hi > maxv && std::isfinite(r.hi)) r.hi = kInf;
    if (r.lo < -maxv && std::isfinite(r.lo)) r.lo = -kInf;
    if (r.hi < -maxv) r.hi = -maxv;
    if (r.lo > maxv) r.lo = maxv;
  }
  // Underflow anywhere inside may flush to 0.
  if (lo <= hi && f.subnormals != Maybe::kYes && lo < std::ldexp(1.0, f.min_exp) && hi > -std::ldexp(1.0, f.min_exp))
    r = r | Interval::point(0.0);
  r.nan = nan && f.nans != Maybe::kNo;
  return r;
}

}  // namespace

Interval FloatFormat::round_out(const Interval& x) const {
  if (!x.has_numbers()) return clamp(*this, kInf, -kInf, x.nan);
  return clamp(*this, round(x.lo, false), round(x.hi, true), x.nan);
}

Interval FloatFormat::convert(const Interval& x) const {
  Interval r = round_out(x);
  if (!exact) r = r | x;  // more precision than the minimum is allowed
  return r;
}

FloatFormat highp_format() { return FloatFormat{-126, 127, 23, true, Maybe::kMaybe, Maybe::kYes, Maybe::kMaybe}; }
FloatFormat mediump_format() { return FloatFormat{-13, 13, 9, false, Maybe::kMaybe, Maybe::kMaybe, Maybe::kMaybe}; }
FloatFormat lowp_format() { return FloatFormat{0, 0, 7, false, Maybe::kYes, Maybe::kMaybe, Maybe::kMaybe}; }

}  // namespace fragcheck::reference::spec_bounds
