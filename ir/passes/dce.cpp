// Dead code elimination. A register is needed when it can reach a stage output: mark the
// outputs, then everything an instruction that writes a needed register reads, to a fixpoint
// (flow-insensitive, so it is sound across loops). Control statements keep their conditions
// only while they still contain something; emptied ifs, switches and scopes go, which can make
// more code dead, so mark and sweep repeat until nothing changes. Finally interface variables
// that are never read (inputs, uniforms) or written (outputs) are marked unused, which is how
// the harness knows which textures and attributes a scene does not need.
#include <algorithm>
#include <vector>

#include "ir/passes/passes.h"
#include "ir/walk.h"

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
    if (i.op == Op::kCheckNewInf) return true;
    if (i.op == Op::kCheck) {  // a finding is an effect of its own, unless it can never hold
      const RegInfo& c = m_.regs[i.src[0]];
      return !(c.cls == RegClass::kConstant && c.const_bits == 0);
    }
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
    walk(b, Overloaded{[&](const Inst& i) { mark_inst(i, changed); },
                       [&](const IfStmt& f) { mark(f.cond, changed); },
                       [&](const SwitchStmt& sw) { mark(sw.selector, changed); },
                       Ignore<LoopStmt, ScopeStmt, JumpStmt>{}});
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

  // Innermost blocks first: whether a control statement still holds anything depends on its
  // swept children.
  void sweep(Block& body, bool* removed) {
    for_each_block(body, [&](Block& b) {
      if (std::erase_if(b, [&](const Stmt& s) { return dead(s); }) > 0) *removed = true;
    });
  }

  bool dead(const Stmt& s) const {
    auto any_effect = [](const SwitchCase& c) { return has_effect(c.body); };
    return visit(s, Overloaded{
        [&](const Inst& i) { return !inst_needed(i); },
        [](const IfStmt& f) { return !has_effect(f.then_block) && !has_effect(f.else_block) && !contains_jump(f); },
        [](const LoopStmt&) { return false; },
        [&](const SwitchStmt& sw) { return std::none_of(sw.cases.begin(), sw.cases.end(), any_effect); },
        [](const ScopeStmt& sc) { return !has_effect(sc.body); },
        [](const JumpStmt&) { return false; }});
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
    walk(b, Overloaded{[&](const Inst& i) {
                         for (Reg r : i.src) rd(r);
                         if (i.op == Op::kLoadIdx)
                           for (int32_t k = 0; k < i.imm2; ++k) read[i.imm + k] = true;
                         if (i.op == Op::kStoreIdx)
                           for (int32_t k = 0; k < i.imm2; ++k) written[i.imm + k] = true;
                         if (i.op == Op::kSample) {
                           for_each_tex_operand(m_.tex_ops[i.imm], rd);
                           for (int k = 0; k < 4; ++k) written[i.dst + k] = true;
                         } else if (i.dst != kNoReg) {
                           written[i.dst] = true;
                         }
                       },
                       [&](const IfStmt& f) { rd(f.cond); },
                       [&](const SwitchStmt& sw) { rd(sw.selector); },
                       Ignore<LoopStmt, ScopeStmt, JumpStmt>{}});
  }

  Module& m_;
  std::vector<bool> needed_;
};

}  // namespace

void eliminate_dead_code(Module& m) { Dce(m).run(); }

}  // namespace fragcheck::ir
