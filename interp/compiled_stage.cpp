// Slot allocation: linear scan over the statement order. A temporary lives from its
// definition to its last use; a use inside a loop that the definition is outside of keeps it
// alive to the loop's end, since the loop reads it again on every iteration. Everything that
// is not a temporary, and temporaries in dynamically indexed ranges, keep slots of their own in
// register order (so ranges stay contiguous). Sample results need 4 consecutive slots and come
// from a pool of 4-slot blocks.
#include "interp/compiled_stage.h"

#include <algorithm>

#include "ir/op.h"
#include "ir/validate.h"
#include "ir/walk.h"

namespace fragcheck::interp {

namespace {

using ir::Reg;

struct Liveness {
  const ir::Module& m;
  std::vector<uint32_t> def, last;
  std::vector<std::vector<uint32_t>> pending;  // per loop id: temps to extend to its end
  std::vector<uint32_t> loop_end;
  std::vector<std::pair<uint32_t, uint32_t>> active;  // (loop id, start position)
  uint32_t pos = 0;

  explicit Liveness(const ir::Module& mod)
      : m(mod), def(mod.regs.size(), UINT32_MAX), last(mod.regs.size(), 0) {}

  void use(Reg r) {
    if (r == ir::kNoReg || m.regs[r].cls != ir::RegClass::kTemp) return;
    last[r] = std::max(last[r], pos);
    for (const auto& [id, start] : active)
      if (def[r] == UINT32_MAX || def[r] < start) {  // defined before this loop began
        pending[id].push_back(r);
        break;  // the outermost such loop covers the inner ones
      }
  }
  void define(Reg r) {
    if (r == ir::kNoReg) return;
    if (def[r] == UINT32_MAX) def[r] = pos;
    last[r] = std::max(last[r], pos);
  }

  void run(const ir::Block& body) {
    ir::walk(
        body,
        [&](const auto& node) {
          ++pos;  // statements are numbered in program order
          enter(node);
        },
        ir::Overloaded{[&](const ir::LoopStmt&) {
                         loop_end[active.back().first] = ++pos;
                         active.pop_back();
                       },
                       ir::Ignore<ir::Inst, ir::IfStmt, ir::SwitchStmt, ir::ScopeStmt, ir::JumpStmt>{}});
  }
  void enter(const ir::Inst& i) {
    for (Reg r : i.src) use(r);
    if (i.op == ir::Op::kSample) {
      ir::for_each_tex_operand(m.tex_ops[i.imm], [&](Reg r) { use(r); });
      for (Reg k = 0; k < 4; ++k) define(i.dst + k);
    } else {
      define(i.dst);
    }
  }
  void enter(const ir::IfStmt& f) { use(f.cond); }
  void enter(const ir::LoopStmt&) {
    uint32_t id = uint32_t(loop_end.size());
    loop_end.push_back(0);
    pending.emplace_back();
    active.push_back({id, pos});
  }
  void enter(const ir::SwitchStmt& sw) { use(sw.selector); }
  void enter(const ir::ScopeStmt&) {}
  void enter(const ir::JumpStmt&) {}
};

struct Remapper {
  const std::vector<uint32_t>& slot;
  void reg(Reg& r) const {
    if (r != ir::kNoReg) r = slot[r];
  }
  void block(ir::Block& b) const {
    ir::walk(b, ir::Overloaded{[&](ir::Inst& i) {
                                 reg(i.dst);
                                 for (Reg& r : i.src) reg(r);
                                 if (i.op == ir::Op::kLoadIdx || i.op == ir::Op::kStoreIdx)
                                   i.imm = int32_t(slot[i.imm]);
                               },
                               [&](ir::IfStmt& f) { reg(f.cond); },
                               [&](ir::SwitchStmt& sw) { reg(sw.selector); },
                               ir::Ignore<ir::LoopStmt, ir::ScopeStmt, ir::JumpStmt>{}});
  }
};

struct Marks {
  std::vector<bool> pinned, sample_first, referenced;
};

void mark(const ir::Module& m, const ir::Block& b, Marks& k) {
  auto ref = [&](Reg r) {
    if (r != ir::kNoReg) k.referenced[r] = true;
  };
  ir::walk(b, ir::Overloaded{[&](const ir::Inst& i) {
                               ref(i.dst);
                               for (Reg r : i.src) ref(r);
                               if (i.op == ir::Op::kLoadIdx || i.op == ir::Op::kStoreIdx)
                                 for (int32_t n = 0; n < i.imm2; ++n)
                                   k.pinned[i.imm + n] = k.referenced[i.imm + n] = true;
                               if (i.op == ir::Op::kSample) {
                                 k.sample_first[i.dst] = true;
                                 for (Reg n = 0; n < 4; ++n) ref(i.dst + n);
                                 ir::for_each_tex_operand(m.tex_ops[i.imm], ref);
                               }
                             },
                             [&](const ir::IfStmt& f) { ref(f.cond); },
                             [&](const ir::SwitchStmt& sw) { ref(sw.selector); },
                             ir::Ignore<ir::LoopStmt, ir::ScopeStmt, ir::JumpStmt>{}});
}

/// Zeroing a variable slot per batch is wasted when the body's straight-line start writes
/// it before anything reads it: there every lane is active (exec == batch), so the write
/// reaches all 64 lanes and no zero survives. The walk stops at the first statement that is
/// not a plain instruction (control flow, jumps, texture lookups), where masks may narrow.
struct FirstWrites {
  std::vector<uint8_t> written, read_first;  // per slot

  explicit FirstWrites(uint32_t slot_count) : written(slot_count, 0), read_first(slot_count, 0) {}

  void read(uint32_t s) {
    if (s < written.size() && !written[s]) read_first[s] = 1;
  }
  void read_range(int32_t first, int32_t count) {
    for (int32_t k = 0; k < count; ++k) read(uint32_t(first + k));
  }
  // Returns false where the walk must stop.
  bool block(const ir::Block& b) {
    for (const ir::Stmt& st : b) {
      bool go_on = false;
      ir::visit(st, ir::Overloaded{[&](const ir::Inst& i) {
                                     go_on = i.op != ir::Op::kSample;
                                     if (go_on) inst(i);
                                   },
                                   [&](const ir::ScopeStmt& scope) {
                                     block(scope.body);  // a return inside it may have narrowed exec after it
                                   },
                                   ir::Ignore<ir::IfStmt, ir::LoopStmt, ir::SwitchStmt, ir::JumpStmt>{}});
      if (!go_on) return false;
    }
    return true;
  }
  void inst(const ir::Inst& i) {
    const int n = ir::op_info(i.op).operand_count;
    for (int k = 0; k < n; ++k)
      if (i.src[size_t(k)] != ir::kNoReg) read(i.src[size_t(k)]);
    if (i.op == ir::Op::kLoadIdx || i.op == ir::Op::kStoreIdx) {
      // an indexed store writes one element of some lanes: the range counts as read
      read_range(i.imm, i.imm2);
      return;
    }
    if (i.dst != ir::kNoReg && i.dst < written.size()) written[i.dst] = 1;
  }
};

void drop_zeroing_of_slots_written_first(CompiledStage& c) {
  FirstWrites w(c.slot_count);
  w.block(c.body);
  std::erase_if(c.zeroed, [&](uint32_t s) { return s < w.written.size() && w.written[s] && !w.read_first[s]; });
}

/// Linear scan over the temporaries the pinned registers leave (4-register sample results as
/// one block of 4 slots): those whose lifetimes do not overlap share a slot. Slots are
/// numbered from `next`; returns the number in use.
uint32_t share_slots(const Marks& marks, const Liveness& live, uint32_t next, std::vector<uint32_t>& slot_of) {
  const std::vector<bool>& pinned = marks.pinned;
  const std::vector<bool>& sample_first = marks.sample_first;
  const size_t n = pinned.size();
  struct Interval {
    uint32_t start, end;
    Reg reg;
    bool quad;  // a 4-register sample result
  };
  std::vector<Interval> intervals;
  std::vector<bool> in_sample(n, false);
  for (size_t r = 0; r < n; ++r) {
    if (pinned[r] || in_sample[r] || (!marks.referenced[r] && !sample_first[r])) continue;
    if (sample_first[r]) {
      uint32_t s = UINT32_MAX, e = 0;
      for (size_t k = 0; k < 4; ++k) {
        in_sample[r + k] = true;
        s = std::min(s, live.def[r + k]);
        e = std::max(e, live.last[r + k]);
      }
      intervals.push_back({s == UINT32_MAX ? 0 : s, e, Reg(r), true});
      continue;
    }
    if (live.def[r] == UINT32_MAX) continue;  // never written: dead
    intervals.push_back({live.def[r], live.last[r], Reg(r), false});
  }
  std::sort(intervals.begin(), intervals.end(),
            [](const Interval& a, const Interval& b) { return a.start < b.start; });
  std::vector<uint32_t> free1, free4;
  std::vector<std::pair<uint32_t, const Interval*>> busy;  // (end, interval) with its slot below
  std::vector<uint32_t> busy_slot;
  for (const Interval& iv : intervals) {
    for (size_t k = 0; k < busy.size();) {
      if (busy[k].first < iv.start) {
        (busy[k].second->quad ? free4 : free1).push_back(busy_slot[k]);
        busy[k] = busy.back();
        busy_slot[k] = busy_slot.back();
        busy.pop_back();
        busy_slot.pop_back();
      } else {
        ++k;
      }
    }
    std::vector<uint32_t>& pool = iv.quad ? free4 : free1;
    uint32_t slot;
    if (!pool.empty()) {
      slot = pool.back();
      pool.pop_back();
    } else {
      slot = next;
      next += iv.quad ? 4 : 1;
    }
    if (iv.quad)
      for (Reg k = 0; k < 4; ++k) slot_of[iv.reg + k] = slot + k;
    else
      slot_of[iv.reg] = slot;
    busy.push_back({iv.end, &iv});
    busy_slot.push_back(slot);
  }
  return next;
}

}  // namespace

CompiledStage compile_stage(const ir::Module& m) {
  // The executor and the batch emitter index slots by what validate() guarantees. run_passes
  // validates after every pass, but a module built without them (CompileOptions::optimize
  // off, or by hand) has not been checked.
  ir::check_valid(m, "lowering and the passes, as compile_stage received it");
  CompiledStage c;
  c.module = &m;
  size_t n = m.regs.size();
  Marks marks{std::vector<bool>(n, false), std::vector<bool>(n, false), std::vector<bool>(n, false)};
  mark(m, m.body, marks);
  // Interface registers are read or written by the renderer even when the body does not.
  for (const auto* list : {&m.inputs, &m.outputs, &m.uniforms})
    for (const ir::InterfaceVar& v : *list)
      for (uint32_t k = 0; v.first != ir::kNoReg && k < v.type.slot_count(); ++k) marks.referenced[v.first + k] = true;
  std::vector<bool>& pinned = marks.pinned;
  std::vector<bool>& sample_first = marks.sample_first;
  // Registers nothing refers to any more (copies propagated away, dead code) get no slot.
  for (size_t r = 0; r < n; ++r)
    if (m.regs[r].cls != ir::RegClass::kTemp && marks.referenced[r]) pinned[r] = true;
  // A sample block is pinned as a whole when any of its registers is.
  for (size_t r = 0; r < n; ++r)
    if (sample_first[r] && (pinned[r] || pinned[r + 1] || pinned[r + 2] || pinned[r + 3]))
      for (size_t k = 0; k < 4; ++k) pinned[r + k] = true;

  Liveness live(m);
  live.run(m.body);
  for (size_t id = 0; id < live.pending.size(); ++id)
    for (Reg r : live.pending[id]) live.last[r] = std::max(live.last[r], live.loop_end[id]);

  c.slot_of.assign(n, 0);
  uint32_t next = 0;
  for (size_t r = 0; r < n; ++r)
    if (pinned[r]) c.slot_of[r] = next++;

  next = share_slots(marks, live, next, c.slot_of);
  c.slot_count = std::max(next, 1u);

  c.masked.assign(c.slot_count, 0);
  for (size_t r = 0; r < n; ++r) {
    ir::RegClass cls = m.regs[r].cls;
    if (!pinned[r]) continue;
    uint32_t s = c.slot_of[r];
    if (cls == ir::RegClass::kConstant) c.constants.push_back({s, m.regs[r].const_bits, m.regs[r].type});
    if (cls == ir::RegClass::kVariable || cls == ir::RegClass::kOutput) {
      c.zeroed.push_back(s);
      c.masked[s] = 1;
    }
  }
  c.body = m.body;
  Remapper{c.slot_of}.block(c.body);
  c.tex_ops = m.tex_ops;
  Remapper rm{c.slot_of};
  for (ir::TexOp& t : c.tex_ops) ir::for_each_tex_operand(t, [&](Reg& r) { rm.reg(r); });
  drop_zeroing_of_slots_written_first(c);
  return c;
}

}  // namespace fragcheck::interp
