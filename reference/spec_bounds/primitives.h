// The GLSL ES primitive operations on intervals: for argument intervals, every result a
// conforming implementation may return at a precision, with the per-operation allowances of
// GLSL ES 3.00 §4.5.1 and, where the spec gives none (trigonometry, mediump, lowp), dEQP's
// (../shared/SPEC-NOTES.md A2, A3). Derived built-ins (normalize, reflect, mix, ...) are
// expressions of these. Each result is rounded outward into the precision's format.
#pragma once

#include "reference/spec_bounds/float_format.h"

namespace fragcheck::reference::spec_bounds {

enum class Precision { kHigh, kMedium, kLow };

/// The format of a precision (float_format.h).
const FloatFormat& format_of(Precision p);

Interval add(const Interval& a, const Interval& b, Precision p);
Interval sub(const Interval& a, const Interval& b, Precision p);
Interval mul(const Interval& a, const Interval& b, Precision p);
/// 2.5 ULP for a divisor in [2^min_exp, 2^(max_exp-1)]; a divisor of 0 gives inf (NaN for
/// 0/0); any other divisor, or one containing 0 with a non-zero numerator, is unbounded.
Interval div(const Interval& a, const Interval& b, Precision p);
Interval neg(const Interval& a);
Interval abs(const Interval& a);
Interval floor(const Interval& a);
Interval ceil(const Interval& a);
Interval min(const Interval& a, const Interval& b);
Interval max(const Interval& a, const Interval& b);

/// 2 ULP; NaN for x < 0, inf at 0.
Interval inversesqrt(const Interval& x, Precision p);
/// 1 / inversesqrt(x), and exactly 0 at 0.
Interval sqrt(const Interval& x, Precision p);
/// highp (3 + 2|x|) ULP, mediump (2 + 2|x|), lowp 2.
Interval exp(const Interval& x, Precision p);
Interval exp2(const Interval& x, Precision p);
/// highp: absolute 2^-21 inside [0.5, 2], 3 ULP outside; mediump: 2^-7 inside, 2 ULP
/// outside; lowp 2 ULP. NaN for x < 0, -inf at 0.
Interval log(const Interval& x, Precision p);
Interval log2(const Interval& x, Precision p);
/// exp2(y * log2(x)), as the spec defines its precision.
Interval pow(const Interval& x, const Interval& y, Precision p);
/// highp: absolute 2^-11 for |x| <= pi, |x| 2^-12 beyond; mediump: 2 ULP inside [-pi, pi],
/// |x| 2^-10 beyond; lowp 2 ULP. Within [-1, 1].
Interval sin(const Interval& x, Precision p);
Interval cos(const Interval& x, Precision p);
/// asin: absolute 2^-11 at highp, 2^-8 otherwise; NaN outside [-1, 1].
Interval asin(const Interval& x, Precision p);
/// acos, atan, atan2: 4096 ULP at highp, 2 ULP otherwise.
Interval acos(const Interval& x, Precision p);
Interval atan(const Interval& x, Precision p);
Interval atan2(const Interval& y, const Interval& x, Precision p);

/// A comparison's possible outcomes.
enum class Truth { kFalse, kTrue, kEither };
Truth less(const Interval& a, const Interval& b);
Truth less_equal(const Interval& a, const Interval& b);

}  // namespace fragcheck::reference::spec_bounds
