// IntervalEvaluator (interval_evaluator.h): a walk of the statement tree in which every
// statement maps an incoming state (one interval per register) to the states in which control
// leaves it: normally, by break, by continue, by return, or not at all (discard). Each exit
// holds the hull of every path that leaves that way, so a branch on an uncertain condition
// costs one extra walk of the branch and a join, never a doubling per branch.
#include "spec_check/interval_evaluator.h"

#include <bit>
#include <optional>
#include <stdexcept>

#include "ir/print.h"
#include "ir/walk.h"
#include "spec_check/interval_ops.h"
#include "spec_check/texture_bounds.h"

namespace fragcheck::spec_check {

namespace sb = reference::spec_bounds;
using State = std::vector<Interval>;

namespace {

/// Thrown inside a run when the invocation cannot be bounded; run() turns it into `why`.
struct Abandon {
  Unbounded why;
};

[[noreturn]] void abandon(std::string why, const ir::SourceLoc& loc) { throw Abandon{{std::move(why), loc, true}}; }

void join_into(std::optional<State>& into, State&& s) {
  if (!into) {
    into = std::move(s);
    return;
  }
  for (size_t r = 0; r < s.size(); ++r) (*into)[r] = (*into)[r] | s[r];
}

void join_into(std::optional<State>& into, std::optional<State>&& s) {
  if (s) join_into(into, std::move(*s));
}

bool is_point(const Interval& a) { return !a.nan && a.has_numbers() && a.lo == a.hi; }

std::string where(const ir::Module& m, const ir::SourceLoc& loc) {
  std::string file = loc.file < m.files.size() ? m.files[loc.file] : "<shader>";
  return file + ":" + std::to_string(loc.line);
}

}  // namespace

struct IntervalEvaluator::Paths {
  std::optional<State> normal, brk, cont, ret;
  bool discard = false;

  void join(Paths&& o) {
    join_into(normal, std::move(o.normal));
    join_into(brk, std::move(o.brk));
    join_into(cont, std::move(o.cont));
    join_into(ret, std::move(o.ret));
    discard = discard || o.discard;
  }
};

IntervalEvaluator::IntervalEvaluator(const ir::Module& module,
                                     std::array<const texture::Texture*, texture::kMaxTextureUnits> textures,
                                     texture::TextureRules rules, EvaluatorLimits limits)
    : m_(module), textures_(textures), rules_(rules), limits_(limits) {
  precision_.resize(m_.regs.size(), sb::Precision::kHigh);
  for (size_t r = 0; r < m_.regs.size(); ++r) {
    const ir::Precision p = m_.es ? m_.regs[r].precision : ir::Precision::kHigh;
    precision_[r] = p == ir::Precision::kMedium ? sb::Precision::kMedium
                    : p == ir::Precision::kLow  ? sb::Precision::kLow
                                                : sb::Precision::kHigh;
  }
  init_registers();
}

sb::Precision IntervalEvaluator::precision_of(ir::Reg r) const { return precision_[r]; }

void IntervalEvaluator::init_registers() {
  initial_.assign(m_.regs.size(), Interval{});
  for (size_t r = 0; r < m_.regs.size(); ++r) {
    const ir::RegInfo& info = m_.regs[r];
    if (info.cls != ir::RegClass::kConstant) {
      initial_[r] = every_value(info.type);
      continue;
    }
    const uint32_t w = info.const_bits;
    switch (info.type) {
      case ir::ScalarType::kFloat: initial_[r] = Interval::point(double(std::bit_cast<float>(w))); break;
      case ir::ScalarType::kInt: initial_[r] = Interval::point(double(int32_t(w))); break;
      case ir::ScalarType::kUint: initial_[r] = Interval::point(double(w)); break;
      case ir::ScalarType::kBool: initial_[r] = Interval::point(w ? 1 : 0); break;
    }
  }
  regs_ = initial_;
}

bool IntervalEvaluator::run(Unbounded* why) {
  instructions_ = 0;
  first_unbounded_ = {};
  try {
    Paths p = exec_block(m_.body, regs_);
    if (p.discard) {
      if (p.normal || p.ret) abandon("a discard that may or may not happen", {});
      *why = {"the invocation is discarded", {}, true};
      return false;
    }
    join_into(p.normal, std::move(p.ret));
    if (!p.normal) abandon("no path reaches the end of main", {});
    regs_ = std::move(*p.normal);
  } catch (const Abandon& a) {
    *why = a.why;
    return false;
  }
  *why = {};
  return true;
}

IntervalEvaluator::Paths IntervalEvaluator::exec_block(const ir::Block& block, State state) {
  Paths out;
  for (const ir::Stmt& stmt : block) {
    Paths here;
    ir::visit(stmt, ir::Overloaded{
      [&](const ir::Inst& in) {
        exec_inst(in, state);
        here.normal = std::move(state);
      },
      [&](const ir::IfStmt& s) {
        const Interval& c = state[s.cond];
        if (is_point(c)) {
          here = exec_block(c.lo != 0 ? s.then_block : s.else_block, std::move(state));
          return;
        }
        here = exec_block(s.then_block, state);
        here.join(exec_block(s.else_block, std::move(state)));
      },
      [&](const ir::LoopStmt& s) {
        std::optional<State> cur = std::move(state);
        uint64_t iterations = 0;
        while (cur) {
          if (++iterations > limits_.max_loop_iterations)
            abandon("the loop at " + where(m_, s.loc) + " did not end within " +
                        std::to_string(limits_.max_loop_iterations) + " iterations on intervals",
                    s.loc);
          Paths body = exec_block(s.body, std::move(*cur));
          cur.reset();
          join_into(here.normal, std::move(body.brk));
          join_into(here.ret, std::move(body.ret));
          here.discard = here.discard || body.discard;
          join_into(body.normal, std::move(body.cont));
          if (!body.normal) break;
          Paths cont = exec_block(s.continuing, std::move(*body.normal));
          join_into(here.normal, std::move(cont.brk));
          join_into(here.ret, std::move(cont.ret));
          here.discard = here.discard || cont.discard;
          join_into(cont.normal, std::move(cont.cont));
          cur = std::move(cont.normal);
        }
      },
      [&](const ir::SwitchStmt& s) {
        const Interval& sel = state[s.selector];
        if (sel.nan || !sel.has_numbers() || sel.hi - sel.lo > 64)
          abandon("the switch at " + where(m_, s.loc) + " has too many possible selectors", s.loc);
        const bool is_uint = m_.regs[s.selector].type == ir::ScalarType::kUint;
        for (double v = sel.lo; v <= sel.hi; ++v) {
          const int32_t label = is_uint ? int32_t(uint32_t(v)) : int32_t(v);
          size_t start = s.cases.size();
          for (size_t k = 0; k < s.cases.size() && start == s.cases.size(); ++k)
            for (int32_t value : s.cases[k].values)
              if (value == label) start = k;
          for (size_t k = 0; k < s.cases.size() && start == s.cases.size(); ++k)
            if (s.cases[k].is_default) start = k;
          std::optional<State> cur = state;
          Paths arm;
          for (size_t k = start; k < s.cases.size() && cur; ++k) {
            Paths c = exec_block(s.cases[k].body, std::move(*cur));
            cur = std::move(c.normal);
            join_into(arm.normal, std::move(c.brk));
            join_into(arm.cont, std::move(c.cont));
            join_into(arm.ret, std::move(c.ret));
            arm.discard = arm.discard || c.discard;
          }
          join_into(arm.normal, std::move(cur));
          here.join(std::move(arm));
        }
      },
      [&](const ir::ScopeStmt& s) {
        here = exec_block(s.body, std::move(state));
        join_into(here.normal, std::move(here.ret));
        here.ret.reset();
      },
      [&](const ir::JumpStmt& j) {
        switch (j.kind) {
          case ir::JumpKind::kBreak: here.brk = std::move(state); break;
          case ir::JumpKind::kContinue: here.cont = std::move(state); break;
          case ir::JumpKind::kReturn: here.ret = std::move(state); break;
          case ir::JumpKind::kDiscard: here.discard = true; break;
        }
      },
    });
    // Only the paths that went on normally run the next statement; the others leave.
    join_into(out.brk, std::move(here.brk));
    join_into(out.cont, std::move(here.cont));
    join_into(out.ret, std::move(here.ret));
    out.discard = out.discard || here.discard;
    if (!here.normal) return out;
    state = std::move(*here.normal);
  }
  out.normal = std::move(state);
  return out;
}

void IntervalEvaluator::exec_inst(const ir::Inst& in, State& state) {
  if (++instructions_ > limits_.max_instructions)
    abandon("the invocation ran more than " + std::to_string(limits_.max_instructions) + " instructions",
            in.loc);
  const ir::ScalarType type = in.dst != ir::kNoReg ? m_.regs[in.dst].type : ir::ScalarType::kFloat;
  const sb::Precision p = in.dst != ir::kNoReg ? precision_[in.dst] : sb::Precision::kHigh;
  Interval result;
  switch (in.op) {
    case ir::Op::kCheck:
    case ir::Op::kCheckNewInf: return;  // findings decide nothing about bounds
    case ir::Op::kDFdx:
    case ir::Op::kDFdy:
      // A derivative compares neighbouring invocations, which this scalar walk does not have.
      result = Interval::everything();
      break;
    case ir::Op::kLoadIdx: {
      const Interval& index = state[in.src[0]];
      if (index.nan || !index.has_numbers() || index.lo < 0 || index.hi >= in.imm2) {
        result = every_value(type);  // out of range is undefined
        break;
      }
      for (double k = index.lo; k <= index.hi; ++k) result = result | state[ir::Reg(in.imm + int32_t(k))];
      break;
    }
    case ir::Op::kStoreIdx: {
      const Interval& value = state[in.src[0]];
      const Interval& index = state[in.src[1]];
      const bool surely = in.src[2] == ir::kNoReg || (is_point(state[in.src[2]]) && state[in.src[2]].lo != 0);
      const bool maybe = in.src[2] == ir::kNoReg || state[in.src[2]].hi != 0;
      if (!maybe) return;
      if (index.nan || !index.has_numbers() || index.lo < 0 || index.hi >= in.imm2)
        abandon("an array write whose index may be out of range (undefined) at " + where(m_, in.loc), in.loc);
      for (double k = index.lo; k <= index.hi; ++k) {
        Interval& slot = state[ir::Reg(in.imm + int32_t(k))];
        slot = surely && index.lo == index.hi ? value : slot | value;
      }
      return;
    }
    case ir::Op::kSample: sample(in, state); return;
    default: {
      Interval args[3];
      ir::ScalarType arg_types[3] = {type, type, type};
      const int n = ir::op_info(in.op).operand_count;
      bool bounded_args = true;
      for (int k = 0; k < n; ++k) {
        args[k] = state[in.src[size_t(k)]];
        arg_types[k] = m_.regs[in.src[size_t(k)]].type;
        bounded_args = bounded_args && (arg_types[k] != ir::ScalarType::kFloat || args[k].bounded());
      }
      result = eval_interval_op(in.op, type, p, args, arg_types);
      if (type == ir::ScalarType::kFloat && bounded_args && !result.bounded() && !first_unbounded_.known)
        first_unbounded_ = {std::string(ir::op_name(in.op)), in.loc, true};
      break;
    }
  }
  if (type == ir::ScalarType::kFloat) {
    // A value stored at a lower precision than it was computed in (an assignment, a read of a
    // highp value into a mediump variable) is converted.
    result = sb::format_of(p).convert(result);
    if (!result.bounded() && !first_unbounded_.known && (in.op == ir::Op::kDFdx || in.op == ir::Op::kDFdy))
      first_unbounded_ = {in.op == ir::Op::kDFdx ? "dFdx" : "dFdy", in.loc, true};
  }
  state[in.dst] = result;
}

void IntervalEvaluator::sample(const ir::Inst& in, State& state) {
  const ir::TexOp& op = m_.tex_ops[size_t(in.imm)];
  const Interval& unit = state[op.sampler];
  if (!is_point(unit) || unit.lo < 0 || unit.lo >= texture::kMaxTextureUnits)
    abandon("a lookup through a sampler that is not one known unit", op.loc);
  LookupOperands ops;
  for (int k = 0; k < op.coord_count; ++k) ops.coord[k] = state[op.coord[size_t(k)]];
  if (op.lod_or_bias != ir::kNoReg) ops.lod_or_bias = state[op.lod_or_bias];
  Interval out[4];
  std::string why;
  if (!lookup_bounds(textures_[size_t(unit.lo)], rules_, op, ops, out, &why)) abandon(why, op.loc);
  for (int k = 0; k < 4; ++k) {
    const ir::Reg r = in.dst + ir::Reg(k);
    if (r >= state.size()) break;
    state[r] = m_.regs[r].type == ir::ScalarType::kFloat ? sb::format_of(precision_[r]).convert(out[k]) : out[k];
  }
}

}  // namespace fragcheck::spec_check
