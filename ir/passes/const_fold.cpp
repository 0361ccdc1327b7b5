// Constant folding. Temporaries have exactly one definition, so a temporary whose operands are
// all constants is itself a constant: its uses are rewritten to an interned constant register
// (its definition is left for DCE). An `if` on a constant condition becomes the branch taken.
// Variables are not folded: that needs data flow over masked writes.
#include <unordered_map>

#include "ir/builder.h"
#include "ir/eval.h"
#include "ir/passes/passes.h"
#include "ir/walk.h"

namespace fragcheck::ir {

namespace {

class Folder {
 public:
  explicit Folder(Module& m) : m_(m), b_(m) {}

  void run() {
    block(m_.body);
    for (TexOp& t : m_.tex_ops) for_each_tex_operand(t, [&](Reg& r) { rewrite(r); });
  }

 private:
  void rewrite(Reg& r) {
    if (r == kNoReg) return;
    auto it = replace_.find(r);
    if (it != replace_.end()) r = it->second;
  }

  bool is_const(Reg r) const { return r != kNoReg && m_.regs[r].cls == RegClass::kConstant; }

  void inst(Inst& i) {
    for (Reg& r : i.src) rewrite(r);
    if (i.dst == kNoReg || m_.regs[i.dst].cls != RegClass::kTemp) return;
    if (i.op == Op::kDFdx || i.op == Op::kDFdy) {
      // The derivative of a value that is the same on every lane is exactly zero.
      if (is_const(i.src[0])) replace_[i.dst] = b_.const_float(0.0f);
      return;
    }
    if (!is_pure_scalar_op(i.op)) return;
    // Under fp64 a float result is computed in binary64 when the stage runs: folding it here in
    // binary32 would round it differently. Constants stay the binary32 values the source and
    // glslang gave them (docs/precision.md, "fp64"); moves and selects of them are exact.
    if (m_.binary64 && m_.regs[i.dst].type == ScalarType::kFloat && i.op != Op::kMov && i.op != Op::kSelect) return;
    // x && false is false and x || true is true whatever x is (the checks ub_checks.cpp
    // builds from a constant operand fold away so).
    if (i.op == Op::kBAnd || i.op == Op::kBOr) {
      bool absorbing = i.op == Op::kBOr;
      for (int k = 0; k < 2; ++k)
        if (is_const(i.src[k]) && (m_.regs[i.src[k]].const_bits != 0) == absorbing) {
          replace_[i.dst] = b_.const_bool(absorbing);
          return;
        }
    }
    int n = op_info(i.op).operand_count;
    uint32_t args[3] = {0, 0, 0};
    for (int k = 0; k < n; ++k) {
      if (!is_const(i.src[k])) {
        // select with a constant condition picks an operand even when that is not constant
        if (i.op == Op::kSelect && k > 0 && is_const(i.src[0])) continue;
        return;
      }
      args[k] = m_.regs[i.src[k]].const_bits;
    }
    if (i.op == Op::kSelect && (!is_const(i.src[1]) || !is_const(i.src[2]))) {
      Reg chosen = args[0] ? i.src[1] : i.src[2];
      if (m_.regs[chosen].type == m_.regs[i.dst].type) replace_[i.dst] = chosen;
      return;
    }
    uint32_t out = 0;
    if (!eval_scalar_op(i.op, args, &out)) return;
    replace_[i.dst] = b_.const_bits(m_.regs[i.dst].type, out);
  }

  // Program order, so that a temporary is replaced before its uses are met.
  void block(Block& blk) {
    Block out;
    out.reserve(blk.size());
    for (Stmt& s : blk) {
      Block* taken = nullptr;  // the branch an if on a constant condition always takes
      visit(s, Overloaded{[&](Inst& i) { inst(i); },
                          [&](IfStmt& f) {
                            rewrite(f.cond);
                            if (is_const(f.cond)) taken = m_.regs[f.cond].const_bits ? &f.then_block : &f.else_block;
                          },
                          [&](SwitchStmt& sw) { rewrite(sw.selector); },
                          Ignore<LoopStmt, ScopeStmt, JumpStmt>{}});
      for_each_child_block(s, [&](Block& child) { block(child); });
      if (taken) {
        for (Stmt& t : *taken) out.push_back(std::move(t));
      } else {
        out.push_back(std::move(s));
      }
    }
    blk = std::move(out);
  }

  Module& m_;
  Builder b_;
  std::unordered_map<Reg, Reg> replace_;
};

}  // namespace

void fold_constants(Module& m) { Folder(m).run(); }

}  // namespace fragcheck::ir
