// Local dead-store elimination. Within one block (one execution mask), a write to a variable
// that the same block writes again before anything reads it is dead: the second write covers
// every lane the first one did. Control statements end the window (they may read anything), as
// do indexed accesses to the register's range.
#include <unordered_map>
#include <vector>

#include "ir/passes/passes.h"
#include "ir/walk.h"

namespace fragcheck::ir {

namespace {

class DeadStores {
 public:
  explicit DeadStores(Module& m) : m_(m) {}

  void run() { for_each_block(m_.body, [&](Block& b) { block(b); }); }

 private:
  void block(Block& b) {
    std::unordered_map<Reg, size_t> pending;  // register -> index of its unread write
    std::vector<bool> dead(b.size(), false);
    auto read = [&](Reg r) {
      if (r != kNoReg) pending.erase(r);
    };
    for (size_t k = 0; k < b.size(); ++k) {
      Stmt& s = b[k];
      auto* i = std::get_if<Inst>(&s.node);
      if (!i) {
        pending.clear();
        continue;
      }
      for (Reg r : i->src) read(r);
      if (i->op == Op::kLoadIdx || i->op == Op::kStoreIdx) {
        for (int32_t n = 0; n < i->imm2; ++n) read(Reg(i->imm + n));
        continue;
      }
      if (i->op == Op::kSample) {
        for_each_tex_operand(m_.tex_ops[i->imm], read);
        continue;
      }
      if (i->dst == kNoReg || m_.regs[i->dst].cls != RegClass::kVariable) continue;
      auto it = pending.find(i->dst);
      if (it != pending.end()) dead[it->second] = true;
      pending[i->dst] = k;
    }
    Block out;
    out.reserve(b.size());
    for (size_t k = 0; k < b.size(); ++k)
      if (!dead[k]) out.push_back(std::move(b[k]));
    b = std::move(out);
  }

  Module& m_;
};

}  // namespace

void eliminate_dead_stores(Module& m) { DeadStores(m).run(); }

}  // namespace fragcheck::ir
