// Evaluate one op on constant scalars, with the semantics the interpreter's fp32 policy uses.
#pragma once

#include <cstdint>

#include "ir/op.h"
#include "ir/types.h"

namespace fragcheck::ir {

/// Ops that depend only on their operands (no lanes, memory or textures).
bool is_pure_scalar_op(Op op);
/// Computes `op` on raw 32-bit operands; false for ops that cannot be evaluated this way.
/// `operand_type` is the type of the first operand (the one that selects an overload).
bool eval_scalar_op(Op op, ScalarType operand_type, const uint32_t* args, uint32_t* result);

}  // namespace fragcheck::ir
