// Batch kernel emission. The emitted function is Executor::run's body unrolled over the IR:
// statements become C++ blocks that maintain the same masks (exec, per-loop break/continue,
// per-scope return, killed) as Executor::stmt; instructions become 64-lane loops. Runs of
// consecutive instructions that only read and write their own lane (everything except quad
// derivatives and texture lookups) share one lane loop, in which a temporary that is defined
// and entirely consumed inside the loop lives in a local instead of the slot file. Running
// such a run lane-major instead of instruction-major gives the same words: each lane reads
// only its own lane of each slot, in the same order. Ops that call libm get a loop of their
// own so the loops around them can vectorize.
#include "codegen/emit_batch.h"

#include <map>
#include <sstream>
#include <variant>

#include "base/check.h"
#include "interp/stage_kernel.h"
#include "ir/op.h"
#include "ir/walk.h"

namespace fragcheck::codegen {

namespace {

using ir::Op;
using ir::Reg;

const char* op_function(Op op) {
  switch (op) {
#define OP(name, mnemonic, nsrc, sig) \
  case Op::k##name: return #name;
#include "ir/ops.def"
#undef OP
  }
  return "?";
}

/// Ops whose lane value depends on other lanes or on the Executor: never fused.
bool is_cross_lane(Op op) { return op == Op::kDFdx || op == Op::kDFdy || op == Op::kSample; }

/// Ops that call libm: a loop of their own, so that the fused loops around them vectorize.
bool calls_libm(Op op) {
  switch (op) {
    case Op::kFExp: case Op::kFExp2: case Op::kFLog: case Op::kFLog2: case Op::kFPow:
    case Op::kFSin: case Op::kFCos: case Op::kFTan: case Op::kFAsin: case Op::kFAcos:
    case Op::kFAtan: case Op::kFAtan2: case Op::kFSinh: case Op::kFCosh: case Op::kFTanh:
    case Op::kFAsinh: case Op::kFAcosh: case Op::kFAtanh: case Op::kFRound: case Op::kFRoundEven:
      return true;
    default: return false;
  }
}

/// Splits block statements [begin, end) of instructions into fused regions: returns the end
/// of the region starting at `begin` (begin + 1 for any other statement). Both passes below
/// call it, so region numbers agree.
size_t region_end(const ir::Block& b, size_t begin) {
  const auto* first = std::get_if<ir::Inst>(&b[begin].node);
  if (!first || is_cross_lane(first->op) || calls_libm(first->op)) return begin + 1;
  size_t e = begin + 1;
  while (e < b.size()) {
    const auto* i = std::get_if<ir::Inst>(&b[e].node);
    if (!i || is_cross_lane(i->op) || calls_libm(i->op)) break;
    ++e;
  }
  return e;
}

/// Which temporaries may live in a lane-loop local: defined once, by an instruction in a
/// fused region, and read only later in that same region. Found on the module's registers,
/// walking the module body and the stage body (the same tree, renumbered) side by side.
struct LocalAnalysis {
  const ir::Module& m;
  const interp::CompiledStage& c;
  struct RegUse {
    int defs = 0;
    int64_t def_region = -1;
    uint32_t def_pos = 0;
    bool only_later_in_region = true;
    bool read = false;
  };
  std::vector<RegUse> regs;
  std::vector<bool> ranged;
  int64_t region = 0;
  uint32_t pos = 0;

  LocalAnalysis(const ir::Module& mod, const interp::CompiledStage& cs)
      : m(mod), c(cs), regs(mod.regs.size()), ranged(mod.regs.size(), false) {}

  void read(Reg r, int64_t in_region) {
    if (r == ir::kNoReg || r >= regs.size()) return;
    RegUse& u = regs[r];
    u.read = true;
    if (in_region < 0 || u.def_region != in_region || u.def_pos >= pos) u.only_later_in_region = false;
  }
  void inst(const ir::Inst& i, int64_t in_region) {
    ++pos;
    if (i.op == Op::kSample) {
      ir::for_each_tex_operand(m.tex_ops[size_t(i.imm)], [&](Reg r) { read(r, -1); });
      for (Reg k = 0; k < 4; ++k)
        if (i.dst + k < regs.size()) regs[i.dst + k].defs += 2;  // never local
      return;
    }
    for (Reg r : i.src) read(r, in_region);
    if (i.op == Op::kLoadIdx || i.op == Op::kStoreIdx)
      for (int32_t k = 0; k < i.imm2; ++k)
        if (size_t(i.imm + k) < ranged.size()) ranged[size_t(i.imm + k)] = true;
    if (i.dst != ir::kNoReg && i.dst < regs.size()) {
      RegUse& u = regs[i.dst];
      ++u.defs;
      u.def_region = in_region;
      u.def_pos = pos;
    }
  }
  void block(const ir::Block& b) {
    for (size_t k = 0; k < b.size();) {
      const size_t e = region_end(b, k);
      ir::visit(b[k], ir::Overloaded{[&](const ir::Inst&) {
                                       int64_t id = region++;
                                       for (size_t j = k; j < e; ++j) inst(std::get<ir::Inst>(b[j].node), id);
                                     },
                                     [&](const ir::IfStmt& f) { read(f.cond, -1); },
                                     [&](const ir::SwitchStmt& sw) { read(sw.selector, -1); },
                                     ir::Ignore<ir::LoopStmt, ir::ScopeStmt, ir::JumpStmt>{}});
      ir::for_each_child_block(b[k], [&](const ir::Block& child) { block(child); });
      k = e;
    }
  }

  /// Per module register: lives in a local. Registers read without any definition read
  /// their slot's stale word in the interpreter, so no temporary sharing that slot may skip
  /// writing it.
  std::vector<bool> locals() const {
    std::vector<bool> undefined_read_slot(c.slot_count, false);
    for (size_t r = 0; r < regs.size(); ++r)
      if (regs[r].read && regs[r].defs == 0 && m.regs[r].cls == ir::RegClass::kTemp)
        undefined_read_slot[c.slot_of[r]] = true;
    std::vector<bool> out(regs.size(), false);
    for (size_t r = 0; r < regs.size(); ++r) {
      const RegUse& u = regs[r];
      out[r] = m.regs[r].cls == ir::RegClass::kTemp && !ranged[r] && u.defs == 1 && u.def_region >= 0 &&
               u.only_later_in_region && !undefined_read_slot[c.slot_of[r]];
    }
    return out;
  }
};

class Emitter {
 public:
  Emitter(const interp::CompiledStage& c, std::vector<bool> locals)
      : c_(c), m_(*c.module), local_(std::move(locals)),
        word_(m_.binary64 ? "uint64_t" : "uint32_t"), ops_(m_.binary64 ? "fc64::" : "fc::") {}

  std::string run(const std::string& symbol) {
    o_ << "// " << ir::stage_name(m_.stage) << " stage of " << (m_.files.empty() ? "<shader>" : m_.files[0])
       << ": " << c_.slot_count << " slots" << (m_.binary64 ? " of 64 bits (fp64)" : "") << "\n";
    o_ << "extern \"C\" FC_KERNEL_CLONES int32_t " << symbol << "(fc::KernelContext* ctx) {\n";
    // The Executor lends its own file: 64-bit words for a module lowered at fp64.
    if (m_.binary64) o_ << "  uint64_t* __restrict F = reinterpret_cast<uint64_t*>(ctx->file);\n";
    else o_ << "  uint32_t* __restrict F = ctx->file;\n";
    o_ << "  const uint64_t batch = ctx->active;\n";
    o_ << "  uint64_t exec = batch, killed = 0, executed = 0;\n";
    o_ << "  (void)batch;\n";
    block(m_.body, c_.body, 1);
    o_ << "  ctx->killed = killed;\n  return 0;\n}\n";
    return o_.str();
  }

 private:
  struct Breakable {
    bool is_loop;
    int id;
  };

  std::string where(const ir::SourceLoc& l) const {
    std::string f = m_.files.empty() ? "<shader>" : m_.files[std::min<size_t>(l.file, m_.files.size() - 1)];
    return f + ":" + std::to_string(l.line);
  }
  std::string loc_args(const ir::SourceLoc& l) const {
    return std::to_string(l.file) + "u, " + std::to_string(l.line) + "u, " + std::to_string(l.column) + "u";
  }
  void indent(int d) {
    for (int k = 0; k < d; ++k) o_ << "  ";
  }
  std::string slot_lane(uint32_t s) const { return "F[" + std::to_string(size_t(s) * 64) + " + l]"; }
  std::string slot_ptr(uint32_t s) const { return "(F + " + std::to_string(size_t(s) * 64) + ")"; }

  /// The lane-l word of operand k of instruction (mi module form, ci slot form).
  std::string operand(const ir::Inst& mi, const ir::Inst& ci, int k) const {
    if (local_[mi.src[size_t(k)]]) return "r" + std::to_string(mi.src[size_t(k)]);
    return slot_lane(ci.src[size_t(k)]);
  }

  void charge(const ir::SourceLoc& loc, size_t n, int d) {
    indent(d);
    o_ << "executed += " << n << "; if (executed > ctx->max_instructions) return fc::fail(ctx, 2, "
       << loc_args(loc) << ");\n";
  }

  /// The module body's form of a stage body statement: the same tree with module registers.
  template <class T>
  static const T& twin(const T&, const ir::Stmt& module_form) {
    return std::get<T>(module_form.node);
  }

  // Executor::block: charge the statements, stop once no lane is active.
  void block(const ir::Block& mb, const ir::Block& cb, int d) {
    FC_CHECK(mb.size() == cb.size());
    if (cb.empty()) return;
    charge(ir::loc_of(cb.front()), cb.size(), d);
    int label = next_label_++;
    bool check = true;  // exec may be 0 on entry (the body, a loop's continuing block)
    for (size_t k = 0; k < cb.size();) {
      if (check) {
        indent(d);
        o_ << "if (!exec) goto end" << label << ";\n";
      }
      const size_t e = region_end(cb, k);
      const ir::Stmt& ms = mb[k];
      check = true;
      ir::visit(cb[k], ir::Overloaded{[&](const ir::Inst&) {
                                        region(mb, cb, k, e, d);
                                        check = false;  // instructions do not change the mask
                                      },
                                      [&](const ir::IfStmt& f) { if_stmt(twin(f, ms), f, d); },
                                      [&](const ir::LoopStmt& l) { loop_stmt(twin(l, ms), l, d); },
                                      [&](const ir::SwitchStmt& sw) { switch_stmt(twin(sw, ms), sw, d); },
                                      [&](const ir::ScopeStmt& sc) { scope_stmt(twin(sc, ms), sc, d); },
                                      [&](const ir::JumpStmt& j) { jump(j, d); }});
      k = e;
    }
    indent(d);
    o_ << "end" << label << ":;\n";
  }

  void region(const ir::Block& mb, const ir::Block& cb, size_t begin, size_t end, int d) {
    const auto& first = std::get<ir::Inst>(cb[begin].node);
    if (is_cross_lane(first.op)) {
      cross_lane(std::get<ir::Inst>(mb[begin].node), first, d);
      return;
    }
    bool any_masked = false;
    std::vector<size_t> checks;  // Check ops of the region: reported after its loop
    for (size_t k = begin; k < end; ++k) {
      const auto& mi = std::get<ir::Inst>(mb[k].node);
      const auto& ci = std::get<ir::Inst>(cb[k].node);
      if (ci.op == Op::kCheck || ci.op == Op::kCheckNewInf) {
        checks.push_back(k);
        continue;
      }
      if (ci.op != Op::kStoreIdx && !local_[mi.dst] && c_.masked[ci.dst]) any_masked = true;
    }
    indent(d);
    o_ << "{  // " << where(first.loc) << "\n";
    // A Check stays in the fused loop (a loop of its own per check would stop the fusion that
    // makes the kernels fast): each lane's condition goes to a word array and an OR, and only
    // when the OR is set are the lanes collected for the Executor (Executor::inst's Check).
    for (size_t k : checks) {
      indent(d + 1);
      o_ << "uint32_t ck_any" << k << " = 0; alignas(64) uint32_t ck_w" << k << "[64];\n";
    }
    if (!any_masked) {
      lane_loop(mb, cb, begin, end, false, d + 1);
    } else {
      // Masked slot writes blend with the old value; when every lane is written (no divergent
      // control flow around the region, the common case) a second copy of the loop stores
      // directly, with no loads of the old values and no mask words.
      indent(d + 1);
      o_ << "const uint64_t write = fc::write_mask(exec, batch);\n";
      indent(d + 1);
      o_ << "if (write == ~0ull) {\n";
      lane_loop(mb, cb, begin, end, false, d + 2);
      indent(d + 1);
      o_ << "} else {\n";
      indent(d + 2);
      o_ << "alignas(64) " << word_ << " wm[64];\n";
      indent(d + 2);
      o_ << "fc::expand_mask(write, wm);\n";
      lane_loop(mb, cb, begin, end, true, d + 2);
      indent(d + 1);
      o_ << "}\n";
    }
    for (size_t k : checks) {
      const auto& ci = std::get<ir::Inst>(cb[k].node);
      indent(d + 1);
      o_ << "if (ck_any" << k << ") { const uint64_t hit = exec & fc::mask_of(ck_w" << k << "); if (hit) ctx->check(ctx, "
         << ci.imm << ", hit); }\n";
    }
    indent(d);
    o_ << "}\n";
  }

  /// One lane loop over instructions [begin, end); `blend`: masked slots keep the lanes off `wm`.
  void lane_loop(const ir::Block& mb, const ir::Block& cb, size_t begin, size_t end, bool blend, int d) {
    indent(d);
    o_ << "for (int l = 0; l < 64; ++l) {\n";
    uint32_t last_line = std::get<ir::Inst>(cb[begin].node).loc.line;
    for (size_t k = begin; k < end; ++k) {
      const auto& mi = std::get<ir::Inst>(mb[k].node);
      const auto& ci = std::get<ir::Inst>(cb[k].node);
      if (ci.loc.line != last_line) {
        indent(d + 1);
        o_ << "// " << where(ci.loc) << "\n";
        last_line = ci.loc.line;
      }
      check_index_ = k;
      lane_inst(mi, ci, blend, d + 1);
    }
    indent(d);
    o_ << "}\n";
  }

  void check_range(const ir::Inst& ci) const {
    FC_CHECK_MSG(ci.imm >= 0 && ci.imm2 >= 0 && uint64_t(ci.imm) + uint64_t(ci.imm2) <= c_.slot_count,
                 "indexed range outside the slot file");
  }

  void lane_inst(const ir::Inst& mi, const ir::Inst& ci, bool blend, int d) {
    const int n = ir::op_info(ci.op).operand_count;
    for (int k = 0; k < n; ++k)
      if (ci.op != Op::kStoreIdx || k < 2 || ci.src[2] != ir::kNoReg)
        FC_CHECK(ci.src[size_t(k)] < c_.slot_count && mi.src[size_t(k)] < local_.size());
    indent(d);
    if (ci.op == Op::kCheck || ci.op == Op::kCheckNewInf) {
      const std::string cond = ci.op == Op::kCheck ? operand(mi, ci, 0)
                                                   : ops_ + "FNewInf(" + operand(mi, ci, 0) + ", " + operand(mi, ci, 1) +
                                                         ", " + operand(mi, ci, 2) + ")";
      o_ << "{ const uint32_t c = " << cond << "; ck_any" << check_index_ << " |= c; ck_w" << check_index_
         << "[l] = c; }\n";
      return;
    }
    if (ci.op == Op::kStoreIdx) {
      check_range(ci);
      // Executor::inst: the execution mask itself (never the whole-batch shortcut), out of
      // range or invalid lanes dropped.
      o_ << "{ const uint32_t i = " << operand(mi, ci, 1) << "; if (((exec >> l) & 1u) && i < " << ci.imm2 << "u";
      if (ci.src[2] != ir::kNoReg) o_ << " && " << operand(mi, ci, 2);
      o_ << ") F[(" << ci.imm << "u + i) * 64u + unsigned(l)] = " << operand(mi, ci, 0) << "; }\n";
      return;
    }
    FC_CHECK(ci.dst < c_.slot_count && mi.dst < local_.size());
    std::string value;
    if (ci.op == Op::kLoadIdx) {
      check_range(ci);
      value = "(" + operand(mi, ci, 0) + " < " + std::to_string(ci.imm2) + "u ? F[(" + std::to_string(ci.imm) +
              "u + " + operand(mi, ci, 0) + ") * 64u + unsigned(l)] : 0u)";
    } else {
      value = ops_ + op_function(ci.op) + "(";
      for (int k = 0; k < n; ++k) value += (k ? ", " : "") + operand(mi, ci, k);
      value += ")";
    }
    if (local_[mi.dst]) {
      o_ << "const " << word_ << " r" << mi.dst << " = " << value << ";\n";
    } else if (blend && c_.masked[ci.dst]) {
      o_ << "{ const " << word_ << " v = " << value << "; " << slot_lane(ci.dst) << " = (v & wm[l]) | (" << slot_lane(ci.dst)
         << " & ~wm[l]); }\n";
    } else {
      o_ << slot_lane(ci.dst) << " = " << value << ";\n";
    }
  }

  void cross_lane(const ir::Inst& mi, const ir::Inst& ci, int d) {
    indent(d);
    o_ << "{  // " << where(ci.loc) << "\n";
    if (ci.op == Op::kSample) {
      FC_CHECK(ci.imm >= 0 && size_t(ci.imm) < c_.tex_ops.size() && ci.dst + 4 <= c_.slot_count);
      indent(d + 1);
      o_ << "if (ctx->sample(ctx, " << ci.imm << ", " << ci.dst << "u)) return 3;\n";
    } else {
      FC_CHECK(ci.src[0] < c_.slot_count && ci.dst < c_.slot_count);
      indent(d + 1);
      o_ << "alignas(64) " << word_ << " v[64];\n";
      indent(d + 1);
      o_ << (ci.op == Op::kDFdx ? "fc::dfdx(" : "fc::dfdy(") << slot_ptr(ci.src[0]) << ", v);\n";
      indent(d + 1);
      if (c_.masked[ci.dst]) {
        o_ << "const uint64_t w = fc::write_mask(exec, batch);\n";
        indent(d + 1);
        o_ << "for (int l = 0; l < 64; ++l) if ((w >> l) & 1u) " << slot_lane(ci.dst) << " = v[l];\n";
      } else {
        o_ << "for (int l = 0; l < 64; ++l) " << slot_lane(ci.dst) << " = v[l];\n";
      }
    }
    indent(d);
    o_ << "}\n";
  }

  void if_stmt(const ir::IfStmt& mf, const ir::IfStmt& f, int d) {
    FC_CHECK(f.cond < c_.slot_count);
    int id = next_id_++;
    indent(d);
    o_ << "{  // if, " << where(f.loc) << "\n";
    indent(d + 1);
    o_ << "const uint64_t saved" << id << " = exec, c" << id << " = fc::mask_of" << slot_ptr(f.cond) << ";\n";
    indent(d + 1);
    o_ << "exec = saved" << id << " & c" << id << ";\n";
    if (!f.then_block.empty()) {
      indent(d + 1);
      o_ << "if (exec) {\n";
      block(mf.then_block, f.then_block, d + 2);
      indent(d + 1);
      o_ << "}\n";
    }
    indent(d + 1);
    o_ << "const uint64_t then_exit" << id << " = exec;\n";
    indent(d + 1);
    o_ << "exec = saved" << id << " & ~c" << id << ";\n";
    if (!f.else_block.empty()) {
      indent(d + 1);
      o_ << "if (exec) {\n";
      block(mf.else_block, f.else_block, d + 2);
      indent(d + 1);
      o_ << "}\n";
    }
    indent(d + 1);
    o_ << "exec |= then_exit" << id << ";\n";
    indent(d);
    o_ << "}\n";
  }

  void loop_stmt(const ir::LoopStmt& ml, const ir::LoopStmt& l, int d) {
    int id = next_id_++;
    indent(d);
    o_ << "{  // loop, " << where(l.loc) << "\n";
    indent(d + 1);
    o_ << "uint64_t brk" << id << " = 0, cont" << id << " = 0, iterations" << id << " = 0;\n";
    indent(d + 1);
    o_ << "while (exec) {\n";
    indent(d + 2);
    o_ << "if (++iterations" << id << " > ctx->max_loop_iterations) return fc::fail(ctx, 1, " << loc_args(l.loc)
       << ");\n";
    charge(l.loc, 1, d + 2);
    breakables_.push_back({true, id});
    block(ml.body, l.body, d + 2);
    indent(d + 2);
    o_ << "exec |= cont" << id << "; cont" << id << " = 0;\n";
    block(ml.continuing, l.continuing, d + 2);
    indent(d + 2);
    o_ << "exec |= cont" << id << "; cont" << id << " = 0;\n";
    breakables_.pop_back();
    indent(d + 1);
    o_ << "}\n";
    indent(d + 1);
    o_ << "exec = brk" << id << ";\n";
    indent(d);
    o_ << "}\n";
  }

  void switch_stmt(const ir::SwitchStmt& msw, const ir::SwitchStmt& sw, int d) {
    FC_CHECK(sw.selector < c_.slot_count);
    int id = next_id_++;
    indent(d);
    o_ << "{  // switch, " << where(sw.loc) << "\n";
    indent(d + 1);
    o_ << "const uint64_t saved" << id << " = exec;\n";
    indent(d + 1);
    o_ << "const " << word_ << "* sel" << id << " = " << slot_ptr(sw.selector) << ";\n";
    indent(d + 1);
    o_ << "uint64_t any" << id << " = 0, active" << id << " = 0, brk" << id << " = 0;\n";
    for (size_t k = 0; k < sw.cases.size(); ++k) {
      indent(d + 1);
      o_ << "uint64_t m" << id << "_" << k << " = 0;\n";
      for (int32_t v : sw.cases[k].values) {
        indent(d + 1);
        o_ << "for (int l = 0; l < 64; ++l) m" << id << "_" << k << " |= uint64_t(sel" << id << "[l] == "
           << uint32_t(v) << "u) << l;\n";
      }
      indent(d + 1);
      o_ << "any" << id << " |= m" << id << "_" << k << ";\n";
    }
    breakables_.push_back({false, id});
    for (size_t k = 0; k < sw.cases.size(); ++k) {
      indent(d + 1);
      o_ << "active" << id << " |= saved" << id << " & (m" << id << "_" << k
         << (sw.cases[k].is_default ? " | ~any" + std::to_string(id) : std::string()) << ");\n";
      indent(d + 1);
      o_ << "exec = active" << id << ";\n";
      if (!sw.cases[k].body.empty()) {
        indent(d + 1);
        o_ << "if (exec) {\n";
        block(msw.cases[k].body, sw.cases[k].body, d + 2);
        indent(d + 1);
        o_ << "}\n";
      }
      indent(d + 1);
      o_ << "active" << id << " = exec;\n";
    }
    breakables_.pop_back();
    // Executor::switch_stmt: lanes no label matches skip a switch without a default.
    bool has_default = false;
    for (const ir::SwitchCase& c : sw.cases) has_default = has_default || c.is_default;
    indent(d + 1);
    o_ << "exec = active" << id << " | brk" << id;
    if (!has_default) o_ << " | (saved" << id << " & ~any" << id << ")";
    o_ << ";\n";
    indent(d);
    o_ << "}\n";
  }

  void scope_stmt(const ir::ScopeStmt& msc, const ir::ScopeStmt& sc, int d) {
    int id = next_id_++;
    indent(d);
    o_ << "{  // " << sc.function << "(), " << where(sc.loc) << "\n";
    indent(d + 1);
    o_ << "uint64_t ret" << id << " = 0;\n";
    returns_.push_back(id);
    std::vector<Breakable> saved;
    saved.swap(breakables_);  // break/continue never cross a function boundary
    block(msc.body, sc.body, d + 1);
    saved.swap(breakables_);
    returns_.pop_back();
    indent(d + 1);
    o_ << "exec |= ret" << id << ";\n";
    indent(d);
    o_ << "}\n";
  }

  void jump(const ir::JumpStmt& j, int d) {
    indent(d);
    switch (j.kind) {
      case ir::JumpKind::kBreak:
        FC_CHECK(!breakables_.empty());
        o_ << "brk" << breakables_.back().id << " |= exec;";
        break;
      case ir::JumpKind::kContinue: {
        // A switch forwards continue to its loop when it ends; the loop reads it only after
        // its body, so adding it to the loop's mask at once is the same.
        FC_CHECK(!breakables_.empty());
        const Breakable* loop = nullptr;
        for (auto it = breakables_.rbegin(); it != breakables_.rend() && !loop; ++it)
          if (it->is_loop) loop = &*it;
        if (loop) o_ << "cont" << loop->id << " |= exec;";
        break;
      }
      case ir::JumpKind::kReturn:
        FC_CHECK(!returns_.empty());
        o_ << "ret" << returns_.back() << " |= exec;";
        break;
      case ir::JumpKind::kDiscard: o_ << "killed |= exec;"; break;
    }
    o_ << " exec = 0;  // " << where(j.loc) << "\n";
  }

  const interp::CompiledStage& c_;
  const ir::Module& m_;
  std::vector<bool> local_;
  const std::string word_;  // a slot word: uint32_t, or uint64_t at fp64
  const std::string ops_;   // the op functions' namespace for that word
  std::ostringstream o_;
  size_t check_index_ = 0;  // the Check being emitted: its statement index in the region's block
  std::vector<Breakable> breakables_;
  std::vector<int> returns_;
  int next_label_ = 0, next_id_ = 0;
};

}  // namespace

// The emitter relies on what ir::validate() enforces, and compile_stage() validates every
// stage it prepares (interp/compiled_stage.cpp), so operands, results, texture lookups and
// indexed ranges are in bounds and every break and continue has its loop or switch. The one
// rule left to check: validate() accepts a return outside every function scope (the front end
// wraps main in one, hand-built IR need not), and such a return has no mask to join.
bool can_generate(const ir::Module& m, std::string* why) {
  std::string found;
  ir::walk(m.body, ir::Overloaded{[&](const ir::JumpStmt& j, const ir::Nesting& n) {
                                    if (j.kind == ir::JumpKind::kReturn && n.scopes == 0 && found.empty())
                                      found = "return outside a function scope at line " + std::to_string(j.loc.line);
                                  },
                                  ir::Ignore<ir::Inst, ir::IfStmt, ir::LoopStmt, ir::SwitchStmt, ir::ScopeStmt>{}});
  if (found.empty()) return true;
  if (why) *why = found;
  return false;
}

std::string emit_batch_kernel(const interp::CompiledStage& stage, const std::string& symbol) {
  FC_CHECK(stage.module);
  std::string why;
  FC_CHECK_MSG(can_generate(*stage.module, &why), why.c_str());
  LocalAnalysis a(*stage.module, stage);
  a.block(stage.module->body);
  return Emitter(stage, a.locals()).run(symbol);
}

std::string emit_preamble() {
  return "// Emitted by fragcheck (codegen/emit_batch.cpp); see docs/codegen.md.\n"
         "#include \"codegen/runtime/fragcheck_lanes.h\"\n\n"
         "extern \"C\" const int32_t fragcheck_kernel_abi = " +
         std::to_string(interp::kStageKernelAbi) + ";\n\n";
}

std::string emit_program_source(const interp::CompiledStage& vertex, const interp::CompiledStage& fragment) {
  return emit_preamble() + emit_batch_kernel(vertex, "fragcheck_vertex_kernel") + "\n" +
         emit_batch_kernel(fragment, "fragcheck_fragment_kernel");
}

}  // namespace fragcheck::codegen
