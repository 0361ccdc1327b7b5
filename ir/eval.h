// Evaluate one op on constant scalars: ir/semantics.h's function for the op, on words.
#pragma once

#include <cstdint>

#include "ir/op.h"
#include "ir/types.h"

namespace fragcheck::ir {

/// Ops that depend only on their operands (no lanes, memory or textures): every op ops.def
/// does not mark OP_NONSCALAR.
bool is_pure_scalar_op(Op op);
/// Computes `op` on raw 32-bit operands (as many as the op takes); false for ops that are not
/// pure scalar ops.
bool eval_scalar_op(Op op, const uint32_t* args, uint32_t* result);

}  // namespace fragcheck::ir
