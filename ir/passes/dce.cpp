// Dead code elimination. A register is needed when it can reach a stage output: mark the
// outputs, then everything an instruction that writes a needed register reads, to a fixpoint
// (flow-insensitive, so it is sound across loops). Control statements keep their conditions
// only while they still contain something; emptied ifs, switches and scopes go, which can make
// more code dead, so mark and sweep repeat until nothing changes. Finally interface variables
// that are never read (inputs, uniforms) or written (outputs) are marked unused, which is how
// the harness knows which textures and attributes a scene does not need.
#include <vector>

#include "ir/passes/passes.h"

namespace fragcheck::ir {

namespace {

class Dce {
 public:
  explicit Dce(Module& m) : m_(m) {}

  void run() {
    for (int round = 0; round < 64; ++round) {
      needed_.assign(m_.regs.size(), false);
      for (const InterfaceVar& v : m_.outputs) mark_range(v.first, v.type.slot_count());
      bool changed = true;
      while (changed) {
        changed = false;
        mark_block(m_.body, &changed);
      }
      bool removed = false;
      sweep(m_.body, &removed);
      if (!removed) break;
    }
    mark_interfaces();
  }

 private:
  void mark_range(Reg first, uint32_t n) {
    if (first == kNoReg) return;
    for (uint32_t k = 0; k < n; ++k) needed_[first + k] = true;
  }

  bool mark(Reg r, bool* changed) {
    if (r == kNoReg || needed_[r]) return false;
    needed_[r] = true;
    *changed = true;
    return true;
  }

  bool range_needed(const Inst& i) const {
    for (int32_t k = 0; k < i.imm2; ++k)
      if (needed_[i.imm + k]) return true;
    return false;
  }

  bool inst_needed(const Inst& i) const {
    if (i.op == Op::kStoreIdx) return range_needed(i);
    if (i.op == Op::kSample) {
      for (int k = 0; k < 4; ++k)
        if (needed_[i.dst + k]) return true;
      return false;
    }
    return i.dst != kNoReg && needed_[i.dst];
  }

  void mark_inst(const Inst& i, bool* changed) {
    if (!inst_needed(i)) return;
    for (Reg r : i.src) mark(r, changed);
    if (i.op == Op::kLoadIdx)
      for (int32_t k = 0; k < i.imm2; ++k) mark(Reg(i.imm + k), changed);
    if (i.op == Op::kSample) {
      for_each_tex_operand(m_.tex_ops[i.imm], [&](Reg r) { mark(r, changed); });
    }
  }

  void mark_block(const Block& b, bool* changed) {
    for (const Stmt& s : b) {
      if (const auto* i = std::get_if<Inst>(&s.node)) {
        mark_inst(*i, changed);
      } else if (const auto* f = std::get_if<IfStmt>(&s.node)) {
        mark(f->cond, changed);
        mark_block(f->then_block, changed);
        mark_block(f->else_block, changed);
      } else if (const auto* l = std::get_if<LoopStmt>(&s.node)) {
        mark_block(l->body, changed);
        mark_block(l->continuing, changed);
      } else if (const auto* sw = std::get_if<SwitchStmt>(&s.node)) {
        mark(sw->selector, changed);
        for (const SwitchCase& c : sw->cases) mark_block(c.body, changed);
      } else if (const auto* sc = std::get_if<ScopeStmt>(&s.node)) {
        mark_block(sc->body, changed);
      }
    }
  }

  static bool has_effect(const Block& b) {
    for (const Stmt& s : b) {
      if (std::holds_alternative<Inst>(s.node)) return true;
      if (const auto* j = std::get_if<JumpStmt>(&s.node)) {
        if (j->kind == JumpKind::kDiscard) return true;
        continue;  // a lone break/continue/return only matters if something else remains
      }
      return true;
    }
    return false;
  }

  void sweep(Block& b, bool* removed) {
    Block out;
    out.reserve(b.size());
    for (Stmt& s : b) {
      if (auto* i = std::get_if<Inst>(&s.node)) {
        if (!inst_needed(*i)) {
          *removed = true;
          continue;
        }
      } else if (auto* f = std::get_if<IfStmt>(&s.node)) {
        sweep(f->then_block, removed);
        sweep(f->else_block, removed);
        if (!has_effect(f->then_block) && !has_effect(f->else_block) && !contains_jump(*f)) {
          *removed = true;
          continue;
        }
      } else if (auto* l = std::get_if<LoopStmt>(&s.node)) {
        sweep(l->body, removed);
        sweep(l->continuing, removed);
      } else if (auto* sw = std::get_if<SwitchStmt>(&s.node)) {
        bool any = false;
        for (SwitchCase& c : sw->cases) {
          sweep(c.body, removed);
          any = any || has_effect(c.body);
        }
        if (!any) {
          *removed = true;
          continue;
        }
      } else if (auto* sc = std::get_if<ScopeStmt>(&s.node)) {
        sweep(sc->body, removed);
        if (!has_effect(sc->body)) {
          *removed = true;
          continue;
        }
      }
      out.push_back(std::move(s));
    }
    b = std::move(out);
  }

  // An if holding only jumps still changes control flow (if (c) break;), so it stays.
  static bool contains_jump(const IfStmt& f) {
    for (const Block* b : {&f.then_block, &f.else_block})
      for (const Stmt& s : *b)
        if (std::holds_alternative<JumpStmt>(s.node)) return true;
    return false;
  }

  void mark_interfaces() {
    std::vector<bool> read(m_.regs.size(), false), written(m_.regs.size(), false);
    scan(m_.body, read, written);
    auto any = [](const std::vector<bool>& v, Reg first, uint32_t n) {
      if (first == kNoReg) return false;
      for (uint32_t k = 0; k < n; ++k)
        if (v[first + k]) return true;
      return false;
    };
    for (InterfaceVar& v : m_.inputs) v.used = any(read, v.first, v.type.slot_count());
    for (InterfaceVar& v : m_.uniforms) v.used = any(read, v.first, v.type.slot_count());
    for (InterfaceVar& v : m_.outputs) v.used = any(written, v.first, v.type.slot_count());
  }

  void scan(const Block& b, std::vector<bool>& read, std::vector<bool>& written) {
    auto rd = [&](Reg r) {
      if (r != kNoReg) read[r] = true;
    };
    for (const Stmt& s : b) {
      if (const auto* i = std::get_if<Inst>(&s.node)) {
        for (Reg r : i->src) rd(r);
        if (i->op == Op::kLoadIdx)
          for (int32_t k = 0; k < i->imm2; ++k) read[i->imm + k] = true;
        if (i->op == Op::kStoreIdx)
          for (int32_t k = 0; k < i->imm2; ++k) written[i->imm + k] = true;
        if (i->op == Op::kSample) {
          for_each_tex_operand(m_.tex_ops[i->imm], rd);
          for (int k = 0; k < 4; ++k) written[i->dst + k] = true;
        } else if (i->dst != kNoReg) {
          written[i->dst] = true;
        }
      } else if (const auto* f = std::get_if<IfStmt>(&s.node)) {
        rd(f->cond);
        scan(f->then_block, read, written);
        scan(f->else_block, read, written);
      } else if (const auto* l = std::get_if<LoopStmt>(&s.node)) {
        scan(l->body, read, written);
        scan(l->continuing, read, written);
      } else if (const auto* sw = std::get_if<SwitchStmt>(&s.node)) {
        rd(sw->selector);
        for (const SwitchCase& c : sw->cases) scan(c.body, read, written);
      } else if (const auto* sc = std::get_if<ScopeStmt>(&s.node)) {
        scan(sc->body, read, written);
      }
    }
  }

  Module& m_;
  std::vector<bool> needed_;
};

}  // namespace

void eliminate_dead_code(Module& m) { Dce(m).run(); }

}  // namespace fragcheck::ir
