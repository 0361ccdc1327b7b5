// The set of results a conforming implementation may return for one value: a closed interval
// of doubles, possibly with NaN. The first part of `compare --tolerance spec` (issue 11;
// docs/precision.md, "Not yet built"), after the method of dEQP's precision tests
// (../shared/SPEC-NOTES.md A3, tcu::Interval). Independent of fragcheck's evaluators.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace fragcheck::reference::spec_bounds {

struct Interval {
  double lo = std::numeric_limits<double>::infinity();  // lo > hi: no number
  double hi = -std::numeric_limits<double>::infinity();
  bool nan = false;  // NaN is an allowed result

  static Interval point(double x) {
    Interval i;
    if (std::isnan(x)) i.nan = true;
    else i.lo = i.hi = x;
    return i;
  }
  static Interval of(double lo, double hi) {
    Interval i;
    i.lo = lo;
    i.hi = hi;
    return i;
  }
  /// Any value at all: what an unbounded result allows.
  static Interval everything() {
    Interval i = of(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    i.nan = true;
    return i;
  }

  bool has_numbers() const { return lo <= hi; }
  bool contains(double x) const { return std::isnan(x) ? nan : (lo <= x && x <= hi); }
  /// Finite bounds and no NaN: a verdict can be given against it.
  bool bounded() const { return has_numbers() && !nan && std::isfinite(lo) && std::isfinite(hi); }
  /// The hull of both.
  Interval operator|(const Interval& o) const {
    Interval r;
    r.lo = std::min(lo, o.lo);
    r.hi = std::max(hi, o.hi);
    r.nan = nan || o.nan;
    return r;
  }
  /// The common part.
  Interval operator&(const Interval& o) const {
    Interval r;
    r.lo = std::max(lo, o.lo);
    r.hi = std::min(hi, o.hi);
    r.nan = nan && o.nan;
    return r;
  }
};

}  // namespace fragcheck::reference::spec_bounds
