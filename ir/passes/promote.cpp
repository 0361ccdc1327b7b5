// Promotion of single-assignment locals. A local variable written exactly once, by an
// instruction outside every if, loop and switch, holds the same value in every lane that can
// read it: lanes that skip the write (after an early return or discard) never read the local
// again, or read a value GLSL leaves undefined. Such a variable needs no masked write, so it
// becomes a temporary, and when its one write copies a temporary or constant, its reads use
// that register directly (copy propagation) and the copy goes. Parameters, inlined-function
// locals and `float n = normalize(v);` style declarations are the common case.
#include <unordered_map>
#include <vector>

#include "ir/passes/passes.h"
#include "ir/walk.h"

namespace fragcheck::ir {

namespace {

class Promoter {
 public:
  explicit Promoter(Module& m)
      : m_(m), writes_(m.regs.size(), 0), nested_(m.regs.size(), false),
        indexed_(m.regs.size(), false), def_(m.regs.size(), nullptr),
        def_pos_(m.regs.size(), 0), first_read_(m.regs.size(), UINT32_MAX) {}

  void run() {
    walk(m_.body, [&](auto& node, const Nesting& n) {
      ++pos_;  // statements are numbered in program order
      scan(node, n);
    });
    std::unordered_map<Reg, Reg> replace;
    for (Reg r = 0; r < m_.regs.size(); ++r) {
      RegInfo& info = m_.regs[r];
      if (info.cls != RegClass::kVariable || writes_[r] != 1 || nested_[r] || indexed_[r]) continue;
      if (info.var >= 0 && m_.vars[info.var].global) continue;
      Inst* def = def_[r];
      // A read before the write sees the register's previous contents: keep it a variable
      // (zeroed per batch) so results stay independent of how batches fall on threads.
      if (!def || first_read_[r] <= def_pos_[r]) continue;
      if (def->op == Op::kMov) {
        RegClass src = m_.regs[def->src[0]].cls;
        // The source must keep its value: temporaries, constants and uniforms do; inputs too.
        if (src == RegClass::kTemp || src == RegClass::kConstant || src == RegClass::kUniform ||
            src == RegClass::kInput) {
          replace[r] = def->src[0];
          continue;
        }
      }
      info.cls = RegClass::kTemp;
    }
    if (replace.empty()) return;
    walk(m_.body, Overloaded{[&](Inst& i) { for (Reg& r : i.src) rw(r, replace); },
                             [&](IfStmt& f) { rw(f.cond, replace); },
                             [&](SwitchStmt& sw) { rw(sw.selector, replace); },
                             Ignore<LoopStmt, ScopeStmt, JumpStmt>{}});
    for_each_block(m_.body, [&](Block& b) {
      std::erase_if(b, [&](const Stmt& s) {
        const auto* i = std::get_if<Inst>(&s.node);
        return i && i->op == Op::kMov && replace.count(i->dst);  // the propagated copy
      });
    });
    for (TexOp& t : m_.tex_ops) for_each_tex_operand(t, [&](Reg& r) { rw(r, replace); });
  }

 private:
  void note_write(Reg r, Inst* i, const Nesting& n) {
    if (r == kNoReg) return;
    ++writes_[r];
    def_[r] = i;
    def_pos_[r] = pos_;
    if (n.in_control_flow()) nested_[r] = true;
  }

  void note_read(Reg r) {
    if (r != kNoReg && first_read_[r] == UINT32_MAX) first_read_[r] = pos_;
  }

  void scan(Inst& i, const Nesting& n) {
    if (i.op == Op::kLoadIdx || i.op == Op::kStoreIdx)
      for (int32_t k = 0; k < i.imm2; ++k) indexed_[i.imm + k] = true;
    for (Reg r : i.src) note_read(r);
    if (i.op == Op::kSample) {
      for_each_tex_operand(m_.tex_ops[i.imm], [&](Reg r) { note_read(r); });
      for (Reg k = 0; k < 4; ++k) note_write(i.dst + k, nullptr, n);
    } else {
      note_write(i.dst, &i, n);
    }
  }
  void scan(const IfStmt& f, const Nesting&) { note_read(f.cond); }
  void scan(const SwitchStmt& sw, const Nesting&) { note_read(sw.selector); }
  void scan(const LoopStmt&, const Nesting&) {}
  void scan(const ScopeStmt&, const Nesting&) {}
  void scan(const JumpStmt&, const Nesting&) {}

  static void rw(Reg& r, const std::unordered_map<Reg, Reg>& rep) {
    if (r == kNoReg) return;
    auto it = rep.find(r);
    if (it != rep.end()) r = it->second;
  }

  Module& m_;
  std::vector<int> writes_;
  std::vector<bool> nested_, indexed_;
  std::vector<Inst*> def_;
  std::vector<uint32_t> def_pos_, first_read_;
  uint32_t pos_ = 0;
};

}  // namespace

void promote_single_assignments(Module& m) { Promoter(m).run(); }

}  // namespace fragcheck::ir
