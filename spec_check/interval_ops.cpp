// eval_interval_op (interval_ops.h).
#include "spec_check/interval_ops.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "ir/eval.h"

namespace fragcheck::spec_check {

namespace sb = reference::spec_bounds;
using ir::Op;
using ir::ScalarType;
using sb::Truth;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kIntMin = -2147483648.0, kIntMax = 2147483647.0, kUintMax = 4294967295.0;

bool is_point(const Interval& a) { return !a.nan && a.has_numbers() && a.lo == a.hi; }

/// A single value as the 32-bit word the interpreter holds; false when it has none (a float
/// that binary32 cannot hold exactly).
bool word_of(const Interval& a, ScalarType t, uint32_t* w) {
  if (!is_point(a)) return false;
  switch (t) {
    case ScalarType::kFloat: {
      const float f = float(a.lo);
      if (double(f) != a.lo) return false;
      *w = std::bit_cast<uint32_t>(f);
      return true;
    }
    case ScalarType::kInt: *w = uint32_t(int32_t(a.lo)); return true;
    case ScalarType::kUint: *w = uint32_t(a.lo); return true;
    case ScalarType::kBool: *w = a.lo != 0 ? 1u : 0u; return true;
  }
  return false;
}

Interval value_of(uint32_t w, ScalarType t) {
  switch (t) {
    case ScalarType::kFloat: return Interval::point(double(std::bit_cast<float>(w)));
    case ScalarType::kInt: return Interval::point(double(int32_t(w)));
    case ScalarType::kUint: return Interval::point(double(w));
    case ScalarType::kBool: return Interval::point(w ? 1.0 : 0.0);
  }
  return Interval::everything();
}

/// An integer range, or every value of the type once it leaves the type's range (wrapping
/// makes any value possible).
Interval int_range(double lo, double hi, ScalarType t) {
  const double tmin = t == ScalarType::kUint ? 0.0 : kIntMin, tmax = t == ScalarType::kUint ? kUintMax : kIntMax;
  if (!(lo >= tmin && hi <= tmax)) return every_value(t);
  return Interval::of(lo, hi);
}

template <class F>
Interval int_corners(const Interval& a, const Interval& b, ScalarType t, F f) {
  double lo = kInf, hi = -kInf;
  for (double x : {a.lo, a.hi})
    for (double y : {b.lo, b.hi}) {
      const double v = f(x, y);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  return int_range(lo, hi, t);
}

/// A comparison's values: `t` for the numbers, and `nan_result` where an operand may be NaN.
Interval either_if_nan(Truth t, const Interval& a, const Interval& b, bool nan_result) {
  Interval r;
  if (a.has_numbers() && b.has_numbers()) r = truth_interval(t);
  if (a.nan || b.nan || !r.has_numbers()) r = r | Interval::point(nan_result ? 1 : 0);
  return r;
}

/// The ordered comparisons: false whenever an operand is NaN.
Interval compare_less(const Interval& a, const Interval& b, bool or_equal) {
  Interval na = a, nb = b;
  na.nan = nb.nan = false;
  const Truth t = or_equal ? sb::less_equal(na, nb) : sb::less(na, nb);
  return either_if_nan(t, a, b, false);
}

Interval compare_equal(const Interval& a, const Interval& b, bool equal) {
  Truth t;
  if (!a.has_numbers() || !b.has_numbers() || a.hi < b.lo || b.hi < a.lo) t = Truth::kFalse;
  else if (a.lo == a.hi && b.lo == b.hi) t = Truth::kTrue;
  else t = Truth::kEither;
  Interval r = either_if_nan(t, a, b, false);
  if (!equal) r = Interval::of(1 - r.hi, 1 - r.lo);
  return r;
}

Interval bool_not(const Interval& a) { return Interval::of(1 - a.hi, 1 - a.lo); }

/// A function applied to both bounds of a monotone non-decreasing, exact operation.
template <class F>
Interval exact_monotone(const Interval& a, F f) {
  Interval r = a.has_numbers() ? Interval::of(f(a.lo), f(a.hi)) : Interval{};
  r.nan = a.nan;
  return r;
}

/// The value `x != 0` may have.
Interval nonzero(const Interval& x) {
  Interval r;
  if (x.nan) r = r | Interval::point(1);  // NaN != 0
  if (x.has_numbers()) {
    if (x.lo <= 0 && 0 <= x.hi) r = r | Interval::point(0);
    if (x.lo < 0 || x.hi > 0) r = r | Interval::point(1);
  }
  return r;
}

/// A float converted to an integer type: truncated; out of range (and NaN) is undefined.
Interval float_to_int(const Interval& x, ScalarType t) {
  if (x.nan || !x.has_numbers()) return every_value(t);
  return int_range(std::trunc(x.lo), std::trunc(x.hi), t);
}

Interval fsign(const Interval& a) {
  Interval r;
  r.nan = a.nan;
  if (!a.has_numbers()) return r;
  if (a.lo < 0) r = r | Interval::point(-1);
  if (a.lo <= 0 && 0 <= a.hi) r = r | Interval::point(0);
  if (a.hi > 0) r = r | Interval::point(1);
  return r;
}

Interval ffract(const Interval& a, Precision p) {
  if (a.has_numbers() && std::floor(a.lo) == std::floor(a.hi)) {
    Interval r = sb::sub(a, sb::floor(a), p);
    return r;
  }
  Interval r = Interval::of(0, 1);  // x - floor(x) may round up to 1 for tiny negative x
  r.nan = a.nan || (a.has_numbers() && (std::isinf(a.lo) || std::isinf(a.hi)));
  return r;
}

Interval half() { return Interval::point(0.5); }
Interval one() { return Interval::point(1); }

}  // namespace

Interval every_value(ScalarType type) {
  switch (type) {
    case ScalarType::kFloat: return Interval::everything();
    case ScalarType::kInt: return Interval::of(kIntMin, kIntMax);
    case ScalarType::kUint: return Interval::of(0, kUintMax);
    case ScalarType::kBool: return Interval::of(0, 1);
  }
  return Interval::everything();
}

Interval eval_interval_op(Op op, ScalarType type, Precision p, const Interval* a, const ScalarType* arg_types) {
  // Single integer, boolean or bit-pattern values: the interpreter's exact result.
  const int n = ir::op_info(op).operand_count;
  if (type != ScalarType::kFloat || op == Op::kBitsF || op == Op::kHalf2F) {
    bool points = ir::is_pure_scalar_op(op);
    uint32_t words[3] = {0, 0, 0};
    for (int k = 0; k < n && points; ++k) {
      const bool float_arg = arg_types[k] == ScalarType::kFloat;
      // Float operands only for the ops whose result is their exact bit pattern.
      if (float_arg && op != Op::kFBits && op != Op::kF2Half && op != Op::kMov && op != Op::kSelect) points = false;
      else points = word_of(a[k], arg_types[k], &words[k]);
    }
    uint32_t out = 0;
    if (points && ir::eval_scalar_op(op, words, &out)) return value_of(out, type);
  }

  switch (op) {
    // ---- Data movement
    case Op::kMov: return a[0];
    case Op::kSelect:
      if (is_point(a[0])) return a[0].lo != 0 ? a[1] : a[2];
      return a[1] | a[2];
    case Op::kBitcast:
    case Op::kFBits:
    case Op::kF2Half: return every_value(type);
    case Op::kBitsF:
    case Op::kHalf2F: return Interval::everything();

    // ---- Float arithmetic at the result's precision
    case Op::kFAdd: return sb::add(a[0], a[1], p);
    case Op::kFSub: return sb::sub(a[0], a[1], p);
    case Op::kFMul: return sb::mul(a[0], a[1], p);
    case Op::kFDiv: return sb::div(a[0], a[1], p);
    case Op::kFNeg: return sb::neg(a[0]);
    case Op::kFAbs: return sb::abs(a[0]);
    case Op::kFSign: return fsign(a[0]);
    case Op::kFFloor: return sb::floor(a[0]);
    case Op::kFCeil: return sb::ceil(a[0]);
    case Op::kFFract: return ffract(a[0], p);
    case Op::kFTrunc: return exact_monotone(a[0], [](double x) { return std::trunc(x); });
    // Halfway cases may go either way for round(); roundEven's are fixed, but the hull of both
    // neighbours is what is kept here (sound, one step wider at exact halves).
    case Op::kFRound:
    case Op::kFRoundEven: {
      Interval r = a[0].has_numbers() ? Interval::of(std::ceil(a[0].lo - 0.5), std::floor(a[0].hi + 0.5)) : Interval{};
      r.nan = a[0].nan;
      return r;
    }
    case Op::kFMin: return sb::min(a[0], a[1]);
    case Op::kFMax: return sb::max(a[0], a[1]);
    case Op::kFSqrt: return sb::sqrt(a[0], p);
    case Op::kFInvSqrt: return sb::inversesqrt(a[0], p);
    case Op::kFExp: return sb::exp(a[0], p);
    case Op::kFExp2: return sb::exp2(a[0], p);
    case Op::kFLog: return sb::log(a[0], p);
    case Op::kFLog2: return sb::log2(a[0], p);
    case Op::kFPow: return sb::pow(a[0], a[1], p);
    case Op::kFSin: return sb::sin(a[0], p);
    case Op::kFCos: return sb::cos(a[0], p);
    case Op::kFTan: return sb::div(sb::sin(a[0], p), sb::cos(a[0], p), p);
    case Op::kFAsin: return sb::asin(a[0], p);
    case Op::kFAcos: return sb::acos(a[0], p);
    case Op::kFAtan: return sb::atan(a[0], p);
    case Op::kFAtan2: return sb::atan2(a[0], a[1], p);
    case Op::kFSinh:
      return sb::mul(sb::sub(sb::exp(a[0], p), sb::exp(sb::neg(a[0]), p), p), half(), p);
    case Op::kFCosh:
      return sb::mul(sb::add(sb::exp(a[0], p), sb::exp(sb::neg(a[0]), p), p), half(), p);
    case Op::kFTanh: {
      const Interval ep = sb::exp(a[0], p), en = sb::exp(sb::neg(a[0]), p);
      return sb::div(sb::sub(ep, en, p), sb::add(ep, en, p), p);
    }
    case Op::kFAsinh:
      return sb::log(sb::add(a[0], sb::sqrt(sb::add(sb::mul(a[0], a[0], p), one(), p), p), p), p);
    case Op::kFAcosh:
      return sb::log(sb::add(a[0], sb::sqrt(sb::sub(sb::mul(a[0], a[0], p), one(), p), p), p), p);
    case Op::kFAtanh:
      return sb::mul(sb::log(sb::div(sb::add(one(), a[0], p), sb::sub(one(), a[0], p), p), p), half(), p);
    case Op::kFIsNan: {
      Interval r;
      if (a[0].nan) r = r | Interval::point(1);
      if (a[0].has_numbers()) r = r | Interval::point(0);
      return r;
    }
    case Op::kFIsInf: {
      Interval r;
      if (a[0].nan) r = r | Interval::point(0);
      if (a[0].has_numbers()) {
        if (std::isinf(a[0].lo) || std::isinf(a[0].hi)) r = r | Interval::point(1);
        if (a[0].lo != a[0].hi || std::isfinite(a[0].lo)) r = r | Interval::point(0);
      }
      return r;
    }
    case Op::kFLt: return compare_less(a[0], a[1], false);
    case Op::kFLe: return compare_less(a[0], a[1], true);
    case Op::kFGt: return compare_less(a[1], a[0], false);
    case Op::kFGe: return compare_less(a[1], a[0], true);
    case Op::kFEq: return compare_equal(a[0], a[1], true);
    case Op::kFNe: return compare_equal(a[0], a[1], false);

    // ---- Integers on ranges (single values were computed above)
    case Op::kIAdd: return int_corners(a[0], a[1], type, [](double x, double y) { return x + y; });
    case Op::kISub:
      return int_range(a[0].lo - a[1].hi, a[0].hi - a[1].lo, type);
    case Op::kIMul: return int_corners(a[0], a[1], type, [](double x, double y) { return x * y; });
    case Op::kINeg: return type == ScalarType::kInt ? int_range(-a[0].hi, -a[0].lo, type) : every_value(type);
    case Op::kSMin:
    case Op::kUMin: return Interval::of(std::min(a[0].lo, a[1].lo), std::min(a[0].hi, a[1].hi));
    case Op::kSMax:
    case Op::kUMax: return Interval::of(std::max(a[0].lo, a[1].lo), std::max(a[0].hi, a[1].hi));
    case Op::kSAbs: {
      const Interval r = sb::abs(a[0]);
      return int_range(r.lo, r.hi, type);
    }
    case Op::kSSign: return fsign(a[0]);
    case Op::kSDiv:
    case Op::kSMod:
    case Op::kUDiv:
    case Op::kUMod:
    case Op::kShl:
    case Op::kSShr:
    case Op::kUShr:
    case Op::kBitAnd:
    case Op::kBitOr:
    case Op::kBitXor:
    case Op::kBitNot:
    case Op::kSWrap:
    case Op::kUWrap: return every_value(type);
    case Op::kSLt:
    case Op::kULt: return compare_less(a[0], a[1], false);
    case Op::kSLe:
    case Op::kULe: return compare_less(a[0], a[1], true);
    case Op::kSGt:
    case Op::kUGt: return compare_less(a[1], a[0], false);
    case Op::kSGe:
    case Op::kUGe: return compare_less(a[1], a[0], true);
    case Op::kIEq: return compare_equal(a[0], a[1], true);
    case Op::kINe: return compare_equal(a[0], a[1], false);

    // ---- Booleans, three-valued
    case Op::kBAnd: return Interval::of(std::min(a[0].lo, a[1].lo), std::min(a[0].hi, a[1].hi));
    case Op::kBOr: return Interval::of(std::max(a[0].lo, a[1].lo), std::max(a[0].hi, a[1].hi));
    case Op::kBXor:
    case Op::kBEq: return Interval::of(0, 1);  // single values were computed above
    case Op::kBNot: return bool_not(a[0]);

    // ---- Conversions
    case Op::kF2S:
    case Op::kF2U: return float_to_int(a[0], type);
    case Op::kS2F:
    case Op::kU2F: return sb::format_of(p).round_out(a[0]);
    case Op::kB2F:
    case Op::kB2N: return a[0];
    case Op::kF2B:
    case Op::kN2B: return nonzero(a[0]);

    // ---- Rounding ops belong to lowered precision policies; the judge runs on the unrounded
    // module, where they do not occur. Kept as the identity should one appear.
    case Op::kFQuantHalf:
    case Op::kFQuantLowp:
    case Op::kFQuantSingle: return a[0];

    // Only Check ops read it; a finding decides nothing about bounds.
    case Op::kFNewInf: return Interval::of(0, 1);

    case Op::kCheck:
    case Op::kCheckNewInf:
    case Op::kDFdx:
    case Op::kDFdy:
    case Op::kLoadIdx:
    case Op::kStoreIdx:
    case Op::kSample: break;  // the evaluator's own (interval_evaluator.cpp)
  }
  return every_value(type);
}

}  // namespace fragcheck::spec_check
