// The executor's word policy: how a register holds a value. fp32 keeps every register in a
// 32-bit word, which is what the fp32, fp16 and es-min precisions all run on: the lower
// precisions are rounding ops that ir/passes/lower_precision.cpp inserts into the IR, so the
// executor needs nothing of its own for them (docs/precision.md).
#pragma once

namespace fragcheck::interp {

struct Fp32Policy {
  static constexpr const char* kName = "fp32";
};

}  // namespace fragcheck::interp
