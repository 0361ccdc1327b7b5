// The primitive operations on intervals (primitives.h). Each evaluates the exact function in
// double at the argument bounds (and at the inner extrema of the non-monotone ones), widens by
// the allowance of its precision, and rounds the result outward into the precision's format.
// The double evaluation itself rounds, so every exact bound is first widened by one double ULP.
#include "reference/spec_bounds/primitives.h"

#include <cmath>

namespace fragcheck::reference::spec_bounds {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

/// One double ULP outward on each side: room for the host's own rounding.
Interval widen(Interval r) {
  if (!r.has_numbers()) return r;
  // Infinite bounds are exact (nextafter would make -inf into -DBL_MAX).
  if (std::isfinite(r.lo)) r.lo = std::nextafter(r.lo, -kInf);
  if (std::isfinite(r.hi)) r.hi = std::nextafter(r.hi, kInf);
  return r;
}

/// f at every combination of the bounds (f monotone in each argument), NaN results flagged.
template <class F>
Interval corners(const Interval& a, const Interval& b, F f) {
  Interval r;
  r.nan = a.nan || b.nan;
  if (!a.has_numbers() || !b.has_numbers()) return r;
  for (double x : {a.lo, a.hi})
    for (double y : {b.lo, b.hi}) {
      const double v = f(x, y);
      if (std::isnan(v)) r.nan = true;
      else r = r | Interval::point(v);
    }
  return r;
}

/// The part of x in [lo, hi] (NaN dropped).
Interval part(const Interval& x, double lo, double hi) {
  Interval r = x & Interval::of(lo, hi);
  r.nan = false;
  return r;
}

/// f on a monotone piece of its domain: bounds mapped (swapped for a decreasing f), each
/// widened by `allow(exact result, argument)`.
template <class F, class Allow>
Interval monotone(const Interval& x, bool increasing, F f, Allow allow) {
  Interval r;
  if (!x.has_numbers()) return r;
  const double a = increasing ? x.lo : x.hi, b = increasing ? x.hi : x.lo;
  const double fa = f(a), fb = f(b);
  r = widen(Interval::of(fa, fb));
  r.lo -= allow(fa, a);
  r.hi += allow(fb, b);
  return r;
}

}  // namespace

const FloatFormat& format_of(Precision p) {
  static const FloatFormat high = highp_format(), medium = mediump_format(), low = lowp_format();
  return p == Precision::kHigh ? high : p == Precision::kMedium ? medium : low;
}

// ---- Correctly rounded: the exact result, or either neighbour in the format.
Interval add(const Interval& a, const Interval& b, Precision p) {
  return format_of(p).round_out(widen(corners(a, b, [](double x, double y) { return x + y; })));
}
Interval sub(const Interval& a, const Interval& b, Precision p) {
  return format_of(p).round_out(widen(corners(a, b, [](double x, double y) { return x - y; })));
}
Interval mul(const Interval& a, const Interval& b, Precision p) {
  return format_of(p).round_out(widen(corners(a, b, [](double x, double y) { return x * y; })));
}

Interval div(const Interval& a, const Interval& b, Precision p) {
  const FloatFormat& f = format_of(p);
  Interval r;
  r.nan = a.nan || b.nan;
  if (!a.has_numbers() || !b.has_numbers()) return r;
  if (b.lo <= 0 && 0 <= b.hi) {
    if (b.lo < 0 || b.hi > 0) return Interval::everything();  // a divisor near 0
    // Exactly 0 (of either sign, which may be interchanged): a correctly signed infinity.
    if (a.lo <= 0 && 0 <= a.hi) r.nan = true;
    if (a.lo < 0 || a.hi > 0) r = r | Interval::of(-kInf, -kInf) | Interval::of(kInf, kInf);
    return r;
  }
  const double bmin = std::min(std::fabs(b.lo), std::fabs(b.hi)), bmax = std::max(std::fabs(b.lo), std::fabs(b.hi));
  if (bmin < std::ldexp(1.0, f.min_exp) || bmax > std::ldexp(1.0, f.max_exp - 1)) return Interval::everything();
  Interval q = widen(corners(a, b, [](double x, double y) { return x / y; }));
  if (q.has_numbers()) {
    q.lo -= f.ulp(q.lo, 2.5);
    q.hi += f.ulp(q.hi, 2.5);
  }
  return f.round_out(q);
}

// ---- Exact operations.
Interval neg(const Interval& a) {
  Interval r = a.has_numbers() ? Interval::of(-a.hi, -a.lo) : Interval{};
  r.nan = a.nan;
  return r;
}
Interval abs(const Interval& a) {
  Interval r;
  if (a.has_numbers())
    r = a.lo >= 0 ? a : a.hi <= 0 ? neg(a) : Interval::of(0.0, std::max(-a.lo, a.hi));
  r.nan = a.nan;
  return r;
}
Interval floor(const Interval& a) {
  Interval r = a.has_numbers() ? Interval::of(std::floor(a.lo), std::floor(a.hi)) : Interval{};
  r.nan = a.nan;
  return r;
}
Interval ceil(const Interval& a) {
  Interval r = a.has_numbers() ? Interval::of(std::ceil(a.lo), std::ceil(a.hi)) : Interval{};
  r.nan = a.nan;
  return r;
}
// With a NaN operand the result may be either operand (implementations differ).
namespace {
template <class F>
Interval min_or_max(const Interval& a, const Interval& b, F pick) {
  Interval r = a.has_numbers() && b.has_numbers() ? Interval::of(pick(a.lo, b.lo), pick(a.hi, b.hi)) : Interval{};
  if (a.nan) r = r | b;
  if (b.nan) r = r | a;
  r.nan = a.nan || b.nan;
  return r;
}
}  // namespace
Interval min(const Interval& a, const Interval& b) {
  return min_or_max(a, b, [](double x, double y) { return std::min(x, y); });
}
Interval max(const Interval& a, const Interval& b) {
  return min_or_max(a, b, [](double x, double y) { return std::max(x, y); });
}

// ---- Square roots.
Interval inversesqrt(const Interval& x, Precision p) {
  const FloatFormat& f = format_of(p);
  Interval r = monotone(part(x, std::nextafter(0.0, 1.0), kInf), false, [](double v) { return 1.0 / std::sqrt(v); },
                        [&](double v, double) { return f.ulp(v, 2.0); });
  if (x.has_numbers() && x.lo <= 0 && x.hi >= 0) r = r | Interval::of(kInf, kInf);
  r = f.round_out(r);
  r.nan = x.nan || (x.has_numbers() && x.lo < 0);
  return r;
}

Interval sqrt(const Interval& x, Precision p) {
  Interval positive = part(x, std::nextafter(0.0, 1.0), kInf);
  Interval r;
  if (positive.has_numbers()) r = div(Interval::point(1.0), inversesqrt(positive, p), p);
  if (x.contains(0.0)) r = r | Interval::point(0.0);
  r.nan = r.nan || x.nan || (x.has_numbers() && x.lo < 0);
  return r;
}

// ---- Exponentials and logarithms.
namespace {

double exp_ulps(Precision p, double arg) {
  return p == Precision::kHigh ? 3 + 2 * std::fabs(arg) : p == Precision::kMedium ? 2 + 2 * std::fabs(arg) : 2;
}

template <class F>
Interval exp_like(const Interval& x, Precision p, F f) {
  const FloatFormat& fmt = format_of(p);
  // At an infinite argument the result is exact (0 or inf); the (3 + 2|x|) ULP rule would
  // otherwise allow an infinite error at exp(-inf) = 0.
  Interval r = monotone(x, true, f, [&](double v, double arg) {
    return std::isinf(arg) ? 0.0 : fmt.ulp(v, exp_ulps(p, arg));
  });
  r.lo = std::max(r.lo, 0.0);  // the codomain
  r = fmt.round_out(r);
  r.nan = x.nan;
  return r;
}

template <class F>
Interval log_like(const Interval& x, Precision p, F f) {
  const FloatFormat& fmt = format_of(p);
  auto allow = [&](double v, double arg) {
    const bool inside = arg >= 0.5 && arg <= 2.0;
    if (p == Precision::kHigh) return inside ? std::ldexp(1.0, -21) : fmt.ulp(v, 3.0);
    if (p == Precision::kMedium) return inside ? std::ldexp(1.0, -7) : fmt.ulp(v, 2.0);
    return fmt.ulp(v, 2.0);
  };
  // Inside [0.5, 2] the bound is absolute, so the extrema of the allowance matter: split there.
  Interval r;
  for (const Interval& piece : {part(x, std::nextafter(0.0, 1.0), 0.5), part(x, 0.5, 2.0), part(x, 2.0, kInf)})
    if (piece.has_numbers()) r = r | monotone(piece, true, f, allow);
  if (x.contains(0.0)) r = r | Interval::of(-kInf, -kInf);
  r = fmt.round_out(r);
  r.nan = x.nan || (x.has_numbers() && x.lo < 0);
  return r;
}

}  // namespace

Interval exp(const Interval& x, Precision p) { return exp_like(x, p, [](double v) { return std::exp(v); }); }
Interval exp2(const Interval& x, Precision p) { return exp_like(x, p, [](double v) { return std::exp2(v); }); }
Interval log(const Interval& x, Precision p) { return log_like(x, p, [](double v) { return std::log(v); }); }
Interval log2(const Interval& x, Precision p) { return log_like(x, p, [](double v) { return std::log2(v); }); }

Interval pow(const Interval& x, const Interval& y, Precision p) { return exp2(mul(y, log2(x, p), p), p); }

// ---- Trigonometry.
namespace {

/// sin or cos over [lo, hi] exactly (to double), inner extrema included.
Interval trig_range(const Interval& x, bool is_sin) {
  if (!x.has_numbers()) return {};
  // Past 2^50 the period is not resolved in double (nor the loop below): anything in [-1, 1].
  if (!(std::fabs(x.lo) < 0x1p50) || !(std::fabs(x.hi) < 0x1p50) || x.hi - x.lo >= 2 * kPi) return Interval::of(-1.0, 1.0);
  auto f = [&](double v) { return is_sin ? std::sin(v) : std::cos(v); };
  Interval r = Interval::point(f(x.lo)) | Interval::point(f(x.hi));
  // Extrema at pi/2 + k pi (sin) or k pi (cos): +1 at even k for sin, for cos at even k.
  const double offset = is_sin ? kPi / 2 : 0.0;
  for (double k = std::ceil((x.lo - offset) / kPi); k * kPi + offset <= x.hi; k += 1)
    r = r | Interval::point(std::fmod(std::fabs(k), 2.0) == 0 ? 1.0 : -1.0);
  return widen(r);
}

Interval trig(const Interval& x, Precision p, bool is_sin) {
  const FloatFormat& f = format_of(p);
  Interval r = trig_range(x, is_sin);
  if (r.has_numbers()) {
    const double m = std::max(std::fabs(x.lo), std::fabs(x.hi));
    double allow;
    if (p == Precision::kHigh) allow = m <= kPi ? std::ldexp(1.0, -11) : m * std::ldexp(1.0, -12);
    else if (p == Precision::kMedium) allow = m <= kPi ? std::max(f.ulp(r.lo, 2.0), f.ulp(r.hi, 2.0)) : m * std::ldexp(1.0, -10);
    else allow = std::max(f.ulp(r.lo, 2.0), f.ulp(r.hi, 2.0));
    r.lo = std::max(r.lo - allow, -1.0);
    r.hi = std::min(r.hi + allow, 1.0);
  }
  r = f.round_out(r);
  r.nan = x.nan || (x.has_numbers() && (std::isinf(x.lo) || std::isinf(x.hi)));
  return r;
}

}  // namespace

Interval sin(const Interval& x, Precision p) { return trig(x, p, true); }
Interval cos(const Interval& x, Precision p) { return trig(x, p, false); }

Interval asin(const Interval& x, Precision p) {
  const FloatFormat& f = format_of(p);
  const double allow = p == Precision::kHigh ? std::ldexp(1.0, -11) : std::ldexp(1.0, -8);
  Interval r = monotone(part(x, -1.0, 1.0), true, [](double v) { return std::asin(v); },
                        [&](double, double) { return allow; });
  r = f.round_out(r);
  r.nan = x.nan || (x.has_numbers() && (x.lo < -1 || x.hi > 1));
  return r;
}

namespace {

double inverse_trig_ulps(Precision p) { return p == Precision::kHigh ? 4096.0 : 2.0; }

}  // namespace

Interval acos(const Interval& x, Precision p) {
  const FloatFormat& f = format_of(p);
  Interval r = monotone(part(x, -1.0, 1.0), false, [](double v) { return std::acos(v); },
                        [&](double v, double) { return f.ulp(v, inverse_trig_ulps(p)); });
  r = f.round_out(r);
  r.nan = x.nan || (x.has_numbers() && (x.lo < -1 || x.hi > 1));
  return r;
}

Interval atan(const Interval& x, Precision p) {
  const FloatFormat& f = format_of(p);
  Interval r = monotone(x, true, [](double v) { return std::atan(v); },
                        [&](double v, double) { return f.ulp(v, inverse_trig_ulps(p)); });
  r = f.round_out(r);
  r.nan = x.nan;
  return r;
}

Interval atan2(const Interval& y, const Interval& x, Precision p) {
  const FloatFormat& f = format_of(p);
  Interval r;
  r.nan = x.nan || y.nan;
  if (!x.has_numbers() || !y.has_numbers()) return r;
  const bool x_has_0 = x.lo <= 0 && 0 <= x.hi, y_has_0 = y.lo <= 0 && 0 <= y.hi;
  if (x_has_0 && y_has_0) return Interval::everything();  // atan(0, 0) is undefined
  if (x.lo < 0 && y_has_0) {
    r = r | Interval::of(-kPi, kPi);  // across the branch cut
  } else {
    // A box clear of the origin and of the cut: the extreme angles are at its corners.
    r = r | corners(y, x, [](double a, double b) { return std::atan2(a, b); });
  }
  r = widen(r);
  r.lo -= f.ulp(r.lo, inverse_trig_ulps(p));
  r.hi += f.ulp(r.hi, inverse_trig_ulps(p));
  return f.round_out(r);
}

// ---- Comparisons: correct results, so only overlapping operands are undecided.
Truth less(const Interval& a, const Interval& b) {
  if (a.nan || b.nan || !a.has_numbers() || !b.has_numbers()) return Truth::kEither;
  if (a.hi < b.lo) return Truth::kTrue;
  if (a.lo >= b.hi) return Truth::kFalse;
  return Truth::kEither;
}

Truth less_equal(const Interval& a, const Interval& b) {
  if (a.nan || b.nan || !a.has_numbers() || !b.has_numbers()) return Truth::kEither;
  if (a.hi <= b.lo) return Truth::kTrue;
  if (a.lo > b.hi) return Truth::kFalse;
  return Truth::kEither;
}

}  // namespace fragcheck::reference::spec_bounds
