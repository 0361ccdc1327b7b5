// Inserts the checks for operations whose result GLSL ES leaves undefined (--ub warn|error,
// docs/precision.md), or removes every check (--ub off). A check is an ordinary condition
// computed from the op's operands or result, and a Check op that reports the lanes where it
// holds; the executor counts them (helper lanes excepted) and the draw turns the counts into
// one finding per source location.
//
// A finding names what the user wrote, not the lowered op: the frontend records, per source
// location, the built-in or operator there (Module::origins). Domain checks are made only
// where the op is the user's own call (a pow() the user wrote, not one inside a lowered
// refract), because derived built-ins compute values they then discard. The frontend itself
// adds the checks on built-in arguments (smoothstep's edges, clamp's bounds).
#include <cctype>
#include <map>
#include <set>
#include <unordered_map>

#include "ir/builder.h"
#include "ir/passes/passes.h"
#include "ir/walk.h"

namespace fragcheck::ir {

namespace {

const std::set<std::string> kIntConstructors = {"int", "ivec2", "ivec3", "ivec4"};
const std::set<std::string> kUintConstructors = {"uint", "uvec2", "uvec3", "uvec4"};

void put(Block& out, const Inst& i) {
  Stmt s;
  s.node.emplace<Inst>(i);
  out.push_back(std::move(s));
}

/// The Module::checks index for (place, wording): one site each, so that a vec3 pow or a
/// variable read in several components reports once.
using SiteMap = std::map<std::pair<uint64_t, std::string>, int32_t>;
int32_t check_site(Module& m, SiteMap& sites, const SourceLoc& at, const std::string& what) {
  auto key = std::make_pair(loc_key(at), what);
  auto it = sites.find(key);
  if (it != sites.end()) return it->second;
  m.checks.push_back(CheckSite{at, what});
  int32_t site = int32_t(m.checks.size() - 1);
  sites.emplace(key, site);
  return site;
}

bool is_operator(const std::string& name) { return !name.empty() && !std::isalpha(static_cast<unsigned char>(name[0])) && name[0] != '_'; }

class UbChecks {
 public:
  UbChecks(Module& m, PrecisionPolicy policy) : m_(m), policy_(policy), b_(m) {}

  void run() {
    for_each_block(m_.body, [&](Block& blk) { block(blk); });
  }

 private:
  void block(Block& blk) {
    rewrite_statements(
        blk, [&](Inst& i, Block& out) { inst(i, out); }, [](Reg&, const SourceLoc&, Block&) {});
  }

  // ---- emitting into the block being built
  Reg e(Block& out, Op op, ScalarType t, Reg a, Reg b = kNoReg, Reg c = kNoReg) {
    Reg r = b_.new_reg(t, Precision::kNone);
    Inst i;
    i.op = op;
    i.dst = r;
    i.src = {a, b, c};
    i.loc = loc_;
    put(out, i);
    return r;
  }
  Reg f(float v) { return b_.const_float(v); }
  Reg bool_and(Block& out, Reg a, Reg b) { return e(out, Op::kBAnd, ScalarType::kBool, a, b); }
  Reg bool_or(Block& out, Reg a, Reg b) { return e(out, Op::kBOr, ScalarType::kBool, a, b); }
  /// An int or uint operand outside [0, n): as one unsigned compare for uint, two for int.
  Reg outside(Block& out, Reg x, uint32_t n) {
    if (m_.regs[x].type == ScalarType::kUint) return e(out, Op::kUGe, ScalarType::kBool, x, b_.const_uint(n));
    return bool_or(out, e(out, Op::kSLt, ScalarType::kBool, x, b_.const_int(0)),
                   e(out, Op::kSGe, ScalarType::kBool, x, b_.const_int(int32_t(n))));
  }

  /// A Check of `violated` reported as `what` at the origin's place (one site per place and
  /// wording: a vec3 pow reports once).
  void check(Block& out, Reg violated, const std::string& what) {
    const int32_t site = check_site(m_, sites_, origin_ ? origin_->at : loc_, what);
    Inst c;
    c.op = Op::kCheck;
    c.src[0] = violated;
    c.imm = site;
    c.loc = loc_;
    c.origin = origin_ ? int32_t(origin_ - m_.origins.data()) : -1;
    put(out, c);
  }

  /// The Check of FNewInf(r, a, b) as the one op CheckNewInf.
  void check_new_inf(Block& out, Reg r, Reg a, Reg b, const std::string& what) {
    check(out, r, what);
    Inst& c = std::get<Inst>(out.back().node);
    c.op = Op::kCheckNewInf;
    c.src = {r, a, b};
  }

  bool is(const char* name) const { return origin_ && origin_->name == name; }
  std::string name() const { return origin_ ? origin_->name : std::string(); }

  // ---- the checks
  void inst(Inst& i, Block& out) {
    loc_ = i.loc;
    origin_ = i.origin >= 0 && size_t(i.origin) < m_.origins.size() ? &m_.origins[size_t(i.origin)] : nullptr;
    Reg a = i.src[0], bb = i.src[1];
    switch (i.op) {
      case Op::kFPow:
        if (is("pow")) {
          check(out, e(out, Op::kFLt, ScalarType::kBool, a, f(0.0f)), "pow(x, y) with x < 0");
          check(out,
                bool_and(out, e(out, Op::kFEq, ScalarType::kBool, a, f(0.0f)),
                         e(out, Op::kFLe, ScalarType::kBool, bb, f(0.0f))),
                "pow(x, y) with x == 0 and y <= 0");
        }
        break;
      case Op::kFLog:
      case Op::kFLog2:
        if (is("log") || is("log2")) check(out, e(out, Op::kFLe, ScalarType::kBool, a, f(0.0f)), name() + "(x) with x <= 0");
        break;
      case Op::kFSqrt:
        if (is("sqrt")) check(out, e(out, Op::kFLt, ScalarType::kBool, a, f(0.0f)), "sqrt(x) with x < 0");
        break;
      case Op::kFInvSqrt:
        if (is("inversesqrt")) check(out, e(out, Op::kFLe, ScalarType::kBool, a, f(0.0f)), "inversesqrt(x) with x <= 0");
        if (is("normalize")) check(out, e(out, Op::kFLe, ScalarType::kBool, a, f(0.0f)), "normalize(x) of a zero-length vector");
        break;
      case Op::kFAsin:
      case Op::kFAcos:
        if (is("asin") || is("acos"))
          check(out, e(out, Op::kFGt, ScalarType::kBool, e(out, Op::kFAbs, ScalarType::kFloat, a), f(1.0f)),
                name() + "(x) with |x| > 1");
        break;
      case Op::kFAtan2:
        if (is("atan"))
          check(out,
                bool_and(out, e(out, Op::kFEq, ScalarType::kBool, a, f(0.0f)),
                         e(out, Op::kFEq, ScalarType::kBool, bb, f(0.0f))),
                "atan(y, x) with x == 0 and y == 0");
        break;
      case Op::kFDiv:
        if (is("/") || is("/=")) check(out, e(out, Op::kFEq, ScalarType::kBool, bb, f(0.0f)), "x / y with y == 0");
        if (is("mod")) check(out, e(out, Op::kFEq, ScalarType::kBool, bb, f(0.0f)), "mod(x, y) with y == 0");
        break;
      case Op::kSDiv:
      case Op::kUDiv:
      case Op::kSMod:
      case Op::kUMod: {
        bool div = i.op == Op::kSDiv || i.op == Op::kUDiv;
        if (!(is(div ? "/" : "%") || is(div ? "/=" : "%="))) break;
        ScalarType t = m_.regs[bb].type;
        Reg zero = t == ScalarType::kUint ? b_.const_uint(0) : b_.const_int(0);
        check(out, e(out, Op::kIEq, ScalarType::kBool, bb, zero), div ? "x / y with y == 0" : "x % y with y == 0");
        if (i.op == Op::kSMod)  // GLSL ES 3.00 §5.9: undefined when an operand is negative
          check(out,
                bool_or(out, e(out, Op::kSLt, ScalarType::kBool, a, zero), e(out, Op::kSLt, ScalarType::kBool, bb, zero)),
                "x % y with a negative operand");
        break;
      }
      case Op::kShl:
      case Op::kSShr:
      case Op::kUShr:
        if (is("<<") || is(">>") || is("<<=") || is(">>="))
          check(out, outside(out, bb, 32), "x " + name().substr(0, 2) + " n with n outside [0, 31]");
        break;
      case Op::kF2S:
        if (origin_ && kIntConstructors.count(origin_->name))
          check(out,
                e(out, Op::kBNot, ScalarType::kBool,
                  bool_and(out, e(out, Op::kFGe, ScalarType::kBool, a, f(-2147483648.0f)),
                           e(out, Op::kFLt, ScalarType::kBool, a, f(2147483648.0f)))),
                name() + "(x) with x outside the int range (or NaN)");
        break;
      case Op::kF2U:
        if (origin_ && kUintConstructors.count(origin_->name))
          check(out,
                e(out, Op::kBNot, ScalarType::kBool,
                  bool_and(out, e(out, Op::kFGe, ScalarType::kBool, a, f(0.0f)),
                           e(out, Op::kFLt, ScalarType::kBool, a, f(4294967296.0f)))),
                name() + "(x) with x negative or past the uint range (or NaN)");
        break;
      case Op::kLoadIdx:
        if (is("[")) check(out, outside(out, a, uint32_t(i.imm2)), "an index out of range");
        break;
      case Op::kStoreIdx:
        if (is("[") && (i.src[2] == kNoReg))
          check(out, outside(out, bb, uint32_t(i.imm2)), "an index out of range");
        break;
      case Op::kSample: {
        const TexOp& t = m_.tex_ops[size_t(i.imm)];
        if (t.kind == TexKind::kFetch || t.kind == TexKind::kSize || !origin_) break;
        Reg any = kNoReg;
        for (int k = 0; k < t.coord_count; ++k) {
          Reg c = t.coord[k];
          if (c == kNoReg || m_.regs[c].type != ScalarType::kFloat) continue;
          Reg nan = e(out, Op::kFIsNan, ScalarType::kBool, c);
          any = any == kNoReg ? nan : bool_or(out, any, nan);
        }
        if (any != kNoReg) check(out, any, name() + "(...) with a NaN coordinate");
        break;
      }
      default: break;
    }
    result_checks(i, out);
  }

  /// Checks on the result: overflow to infinity from finite operands, and under es-min the
  /// spec's minimum ranges, which the rounding ops of lower_precision.cpp saturate or wrap.
  void result_checks(Inst& i, Block& out) {
    bool overflow = false;
    switch (i.op) {
      case Op::kFAdd: case Op::kFSub: case Op::kFMul: case Op::kFDiv: case Op::kFExp: case Op::kFExp2:
      case Op::kFPow: case Op::kFSinh: case Op::kFCosh: case Op::kFQuantHalf: overflow = true; break;
      default: break;
    }
    bool es_min = policy_ == PrecisionPolicy::kEsMin;
    bool range = es_min && (i.op == Op::kFQuantHalf || i.op == Op::kFQuantLowp || i.op == Op::kSWrap ||
                            i.op == Op::kUWrap);
    if (!overflow && !range) {
      put(out, i);
      return;
    }
    // The result must not overwrite an operand the check reads: compute it into a temporary.
    Reg dst = i.dst, a = i.src[0], b = op_info(i.op).operand_count > 1 ? i.src[1] : i.src[0];
    bool aliased = dst == a || dst == b;
    Reg r = dst;
    if (aliased) {
      r = b_.new_reg(m_.regs[dst].type, m_.regs[dst].precision);
      i.dst = r;
    }
    put(out, i);
    if (i.op == Op::kFQuantLowp) {
      check(out, e(out, Op::kFGt, ScalarType::kBool, e(out, Op::kFAbs, ScalarType::kFloat, a), f(2.0f)),
            "a lowp value outside the minimum range (-2, 2)" + where());
    } else if (i.op == Op::kSWrap || i.op == Op::kUWrap) {
      check(out, e(out, Op::kINe, ScalarType::kBool, r, a),
            "a " + std::string(m_.regs[r].precision == Precision::kLow ? "lowp" : "mediump") +
                " integer outside its minimum range" + where());
    } else {
      // One fused op where the condition is FNewInf alone (every op but a division, whose
      // division by zero is its own finding).
      std::string what = i.op == Op::kFQuantHalf ? "a mediump value overflowed binary16 (beyond 65504)" + where()
                                                 : overflow_text(i.op);
      if (i.op == Op::kFDiv) {
        Reg cond = e(out, Op::kFNewInf, ScalarType::kBool, r, a, b);
        check(out, bool_and(out, cond, e(out, Op::kFNe, ScalarType::kBool, b, f(0.0f))), what);
      } else {
        check_new_inf(out, r, a, b, what);
      }
      if (i.op == Op::kFQuantHalf && es_min)
        check(out,
              bool_and(out, e(out, Op::kFGe, ScalarType::kBool, e(out, Op::kFAbs, ScalarType::kFloat, r), f(16384.0f)),
                       e(out, Op::kBNot, ScalarType::kBool, e(out, Op::kFIsInf, ScalarType::kBool, a))),
              "a mediump value outside the minimum range (-2^14, 2^14)" + where());
    }
    if (aliased) {
      Inst mv;
      mv.op = Op::kMov;
      mv.dst = dst;
      mv.src[0] = r;
      mv.loc = loc_;
      put(out, mv);
    }
  }

  std::string where() const {
    if (!origin_) return "";
    return is_operator(origin_->name) ? " in x " + origin_->name + " y" : " in " + origin_->name + "(...)";
  }

  std::string overflow_text(Op op) const {
    std::string n = name();
    if (n.empty()) return std::string("a float ") + op_name(op) + " overflowed to infinity from finite operands";
    if (is_operator(n)) return "x " + n + " y overflowed to infinity from finite operands";
    return n + "(...) overflowed to infinity from finite arguments";
  }

  Module& m_;
  PrecisionPolicy policy_;
  Builder b_;
  SourceLoc loc_;
  const Origin* origin_ = nullptr;
  SiteMap sites_;
};

/// Reads of variables before anything wrote them (GLSL ES: undefined; fragcheck's zeroed
/// registers would hide them). Each named variable gets a shadow of booleans, slot for slot,
/// that every write of the variable sets (under the same execution mask, being a variable
/// too) and every read checks. A shadow written once outside control flow is promoted and
/// folded away with its checks, so straight-line code pays nothing.
class UninitializedReads {
 public:
  explicit UninitializedReads(Module& m) : m_(m), b_(m) {}

  void run() {
    for (size_t v = 0; v < m_.vars.size(); ++v) {
      const Variable& var = m_.vars[v];
      if (var.cls != RegClass::kVariable || var.first == kNoReg) continue;
      uint32_t n = var.type.slot_count();
      Reg first = kNoReg;
      for (uint32_t k = 0; k < n; ++k) {
        Reg s = b_.new_reg(ScalarType::kBool, Precision::kNone, RegClass::kVariable);
        if (k == 0) first = s;
        shadow_[var.first + k] = {s, int(v)};
      }
      (void)first;
    }
    if (shadow_.empty()) return;
    for_each_block(m_.body, [&](Block& blk) { block(blk); });
  }

 private:
  struct Shadow {
    Reg reg;
    int var;
  };

  const Shadow* shadow_of(Reg r) const {
    auto it = shadow_.find(r);
    return it == shadow_.end() ? nullptr : &it->second;
  }
  /// The shadow range of a register range, when the whole range is one variable's.
  const Shadow* range_shadow(int32_t first, int32_t len) const {
    const Shadow* s = shadow_of(Reg(first));
    if (!s) return nullptr;
    for (int32_t k = 1; k < len; ++k) {
      const Shadow* t = shadow_of(Reg(first + k));
      if (!t || t->var != s->var || t->reg != s->reg + Reg(k)) return nullptr;
    }
    return s;
  }

  Inst make(Op op, Reg dst, Reg a, Reg bb, Reg c, const SourceLoc& loc) {
    Inst i;
    i.op = op;
    i.dst = dst;
    i.src = {a, bb, c};
    i.loc = loc;
    return i;
  }

  void check_read(Block& out, Reg shadow, int var, const SourceLoc& loc) {
    Reg unwritten = b_.new_reg(ScalarType::kBool, Precision::kNone);
    put(out, make(Op::kBNot, unwritten, shadow, kNoReg, kNoReg, loc));
    const std::string& name = m_.vars[size_t(var)].name;
    std::string what;
    if (name.size() > 7 && name.ends_with(".return"))
      what = "'" + name.substr(0, name.size() - 7) + "' ended without returning a value";
    else
      what = "a read of '" + name + "' before anything was written to it";
    const int32_t site = check_site(m_, sites_, loc, what);
    Inst c = make(Op::kCheck, kNoReg, unwritten, kNoReg, kNoReg, loc);
    c.imm = site;
    put(out, c);
  }
  void check_reg(Block& out, Reg r, const SourceLoc& loc) {
    if (const Shadow* s = shadow_of(r)) check_read(out, s->reg, s->var, loc);
  }
  void mark_written(Block& out, Reg r, const SourceLoc& loc) {
    if (const Shadow* s = shadow_of(r)) put(out, make(Op::kMov, s->reg, b_.const_bool(true), kNoReg, kNoReg, loc));
  }

  void block(Block& blk) {
    rewrite_statements(
        blk, [&](Inst& i, Block& out) { inst(i, out); },
        [&](Reg& r, const SourceLoc& loc, Block& out) { check_reg(out, r, loc); });
  }

  void inst(Inst& i, Block& out) {
    const SourceLoc loc = i.loc;
    if (i.op == Op::kCheck || i.op == Op::kCheckNewInf) {
      put(out, i);  // checks read what the op they guard reads; that read is checked there
      return;
    }
    if (i.op == Op::kLoadIdx) {
      check_reg(out, i.src[0], loc);
      if (const Shadow* s = range_shadow(i.imm, i.imm2)) {
        Reg written = b_.new_reg(ScalarType::kBool, Precision::kNone);
        Inst l = make(Op::kLoadIdx, written, i.src[0], kNoReg, kNoReg, loc);
        l.imm = int32_t(s->reg);
        l.imm2 = i.imm2;
        put(out, l);
        check_read(out, written, s->var, loc);
      }
    } else if (i.op == Op::kSample) {
      for_each_tex_operand(m_.tex_ops[size_t(i.imm)], [&](Reg r) { check_reg(out, r, loc); });
    } else {
      for (int k = 0; k < op_info(i.op).operand_count && k < 3; ++k) check_reg(out, i.src[k], loc);
    }
    put(out, i);
    if (i.op == Op::kStoreIdx) {
      if (const Shadow* s = range_shadow(i.imm, i.imm2)) {
        Inst st = make(Op::kStoreIdx, kNoReg, b_.const_bool(true), i.src[1], i.src[2], loc);
        st.imm = int32_t(s->reg);
        st.imm2 = i.imm2;
        put(out, st);
      }
    } else if (i.op == Op::kSample) {
      for (Reg k = 0; k < 4; ++k) mark_written(out, i.dst + k, loc);
    } else if (i.dst != kNoReg) {
      mark_written(out, i.dst, loc);
    }
  }

  Module& m_;
  Builder b_;
  std::unordered_map<Reg, Shadow> shadow_;
  SiteMap sites_;
};

}  // namespace

void lower_ub_checks(Module& m, bool enabled, PrecisionPolicy policy) {
  if (!enabled) {
    // --ub off: the frontend's argument checks go too, and DCE then drops their conditions.
    for_each_block(m.body, [](Block& blk) {
      std::erase_if(blk, [](const Stmt& s) {
        const Inst* i = std::get_if<Inst>(&s.node);
        return i && (i->op == Op::kCheck || i->op == Op::kCheckNewInf);
      });
    });
    return;
  }
  UbChecks(m, policy).run();
  UninitializedReads(m).run();
}

}  // namespace fragcheck::ir
