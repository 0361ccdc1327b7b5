// ir::Op and its static description, generated from ops.def.
#pragma once

#include <cstdint>

namespace fragcheck::ir {

enum class Op : uint8_t {
#define OP(name, mnemonic, nsrc, sig) k##name,
#include "ir/ops.def"
#undef OP
};

constexpr int kOpCount = 0
#define OP(name, mnemonic, nsrc, sig) +1
#include "ir/ops.def"
#undef OP
    ;

struct OpInfo {
  const char* mnemonic;
  int operand_count;
  const char* signature;  // see ops.def
};

const OpInfo& op_info(Op op);
inline const char* op_name(Op op) { return op_info(op).mnemonic; }

}  // namespace fragcheck::ir
