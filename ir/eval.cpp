// The constant folder's evaluator: a table generated from ops.def that calls ir/semantics.h,
// the same functions every engine calls, so a folded constant has the bits a run would give.
#include "ir/eval.h"

#include "ir/semantics.h"

namespace fragcheck::ir {

namespace {

template <auto F>
uint32_t call_on_words(const uint32_t* a) {
  using W = sem::Words<F>;
  if constexpr (W::kArity == 1) return W::call(a[0]);
  else if constexpr (W::kArity == 2) return W::call(a[0], a[1]);
  else return W::call(a[0], a[1], a[2]);
}

}  // namespace

bool is_pure_scalar_op(Op op) {
  switch (op) {
#define OP(name, mnemonic, nsrc, sig) \
  case Op::k##name: return true;
#define OP_NONSCALAR(name, mnemonic, nsrc, sig) \
  case Op::k##name: return false;
#include "ir/ops.def"
#undef OP_NONSCALAR
#undef OP
  }
  return false;
}

bool eval_scalar_op(Op op, const uint32_t* a, uint32_t* out) {
  switch (op) {
#define OP(name, mnemonic, nsrc, sig)                                                         \
  case Op::k##name:                                                                           \
    static_assert(sem::Words<&sem::name<>>::kArity == nsrc, #name ": arity differs from ops.def"); \
    *out = call_on_words<&sem::name<>>(a);                                                      \
    return true;
#define OP_NONSCALAR(name, mnemonic, nsrc, sig) \
  case Op::k##name: return false;
#include "ir/ops.def"
#undef OP_NONSCALAR
#undef OP
  }
  return false;
}

}  // namespace fragcheck::ir
