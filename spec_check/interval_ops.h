// What each scalar IR op allows on intervals: the switch is generated from ir/ops.def, so an op
// added there fails to compile here until it says what it allows. Float ops call the
// primitives of reference/spec_bounds at the result's precision; derived ones (fract, tan,
// sinh, ...) are the spec's formulas over those primitives (GLSL ES 3.00 §4.5.1: "inherited
// from the formula"). Integer and boolean values are intervals of exact values: an op on
// single values computes the interpreter's exact result (ir/eval.h); on ranges, the monotone
// ops give ranges and the others every value of the type.
#pragma once

#include "ir/op.h"
#include "ir/types.h"
#include "reference/spec_bounds/primitives.h"

namespace fragcheck::spec_check {

using reference::spec_bounds::Interval;
using reference::spec_bounds::Precision;

/// Booleans are held as intervals: [0, 0] false, [1, 1] true, [0, 1] either.
inline Interval truth_interval(reference::spec_bounds::Truth t) {
  using reference::spec_bounds::Truth;
  return t == Truth::kTrue ? Interval::point(1) : t == Truth::kFalse ? Interval::point(0) : Interval::of(0, 1);
}

/// Every value a register of `type` can hold (integers: the 32-bit range; floats: anything).
Interval every_value(ir::ScalarType type);

/// The values `op` may give for operand values `args` (ops.def's operand count of them, of
/// types `arg_types`), for a result of `type` held at `precision`. Only ops ops.def does not
/// mark OP_NONSCALAR.
Interval eval_interval_op(ir::Op op, ir::ScalarType type, Precision precision, const Interval* args,
                          const ir::ScalarType* arg_types);

}  // namespace fragcheck::spec_check
