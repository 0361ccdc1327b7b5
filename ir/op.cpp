#include "ir/op.h"

namespace fragcheck::ir {

namespace {
constexpr OpInfo kOpInfos[] = {
#define OP(name, mnemonic, nsrc, sig) {mnemonic, nsrc, sig},
#include "ir/ops.def"
#undef OP
};
}  // namespace

const OpInfo& op_info(Op op) { return kOpInfos[static_cast<int>(op)]; }

}  // namespace fragcheck::ir
