// A floating-point storage format as the GLSL ES precision tables describe one: exponent
// range, fraction bits, and whether subnormals, infinities and NaN exist (each yes, no or
// maybe: maybe allows both behaviours). After dEQP's tcu::FloatFormat (SPEC-NOTES.md A3).
#pragma once

#include "reference/spec_bounds/interval.h"

namespace fragcheck::reference::spec_bounds {

enum class Maybe { kNo, kYes, kMaybe };

struct FloatFormat {
  int min_exp = -126, max_exp = 127, fraction_bits = 23;
  /// false: an implementation may compute more precisely than this format (mediump, lowp).
  bool exact = true;
  Maybe subnormals = Maybe::kMaybe, infinities = Maybe::kYes, nans = Maybe::kMaybe;

  /// The largest finite value.
  double max_value() const;
  /// `count` units in the last place at x (Harrison's ULP: at a power of two, the step to the
  /// next lower value), never smaller than the step at min_exp.
  double ulp(double x, double count = 1.0) const;
  /// x rounded to fraction_bits, upward or downward (exponent range ignored).
  double round(double x, bool upward) const;
  /// The values the format can hold that an exact result in `x` may become: each bound
  /// rounded outward to a neighbouring representable value, then out-of-range values mapped
  /// as the format allows (underflow to 0 or subnormals, overflow to inf or max).
  Interval round_out(const Interval& x) const;
  /// A value converted into the format (an input, or a result stored at this precision): as
  /// round_out (dEQP rounds the bounds inward, which for a single value not representable
  /// leaves either neighbour; outward rounding allows the same neighbours and is never
  /// narrower); a format that is not exact also accepts the unconverted interval.
  Interval convert(const Interval& x) const;
};

/// The formats dEQP's precision tests use (glsBuiltinPrecisionTests.cpp): highp binary32 with
/// maybe-subnormals and maybe-NaN; mediump's minimum (exponents -13..13, 9 fraction bits,
/// not exact); lowp's minimum (one exponent with subnormals, that is fixed point, 7 fraction
/// bits, not exact).
FloatFormat highp_format();
FloatFormat mediump_format();
FloatFormat lowp_format();

}  // namespace fragcheck::reference::spec_bounds
