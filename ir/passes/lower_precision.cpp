// Lowers a precision policy into the IR, as Mesa's nir_lower_* passes do: afterwards every
// mediump and lowp value is rounded where GLSL ES converts it, by the rounding ops of
// ir/semantics.h (FQuantHalf, FQuantLowp, SWrap, UWrap), so the interpreter, the batch kernels
// and emitted headers all run the policy without code of their own (docs/precision.md).
//
// The rules, from GLSL ES 1.00 §4.5.2 and ES 3.00 §4.5.2-4.5.3:
// - an operation is evaluated at the highest precision of its operands; an operand without one
//   (a constant) takes the operation's, so it is rounded to it;
// - the result is converted to the precision of the register written (a mediump product stored
//   in a highp variable stays mediump-rounded; a highp sum stored in a mediump one is rounded);
// - uniforms, inputs and built-ins are read at their declared precision: their registers are
//   read through rounded copies made at the stage's entry.
// A value written under these rules is already at its register's precision, so ops that
// cannot leave the set of representable values (min, max, abs, floor, a move ...) of such
// operands need no rounding after them.
//
// In a module evaluated in binary64 (Module::binary64 with fp32, fp16 or es-min: the stability
// report's attribution against fp64), values the policy leaves alone stay binary64, and fp32
// itself becomes a rounding to binary32 (FQuantSingle) after every float op, so that each of
// its places can be rounded alone with the rest exact.
#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "base/check.h"
#include "ir/builder.h"
#include "ir/passes/passes.h"
#include "ir/walk.h"

namespace fragcheck::ir {

namespace {

/// How coarse a register's values are under the policy. Floats: -1 binary64, 0 binary32,
/// 1 binary16, 2 lowp fixed point (each set inside the one before). Ints: the width in bits.
struct Level {
  int float_grain = 0;
  uint32_t int_bits = 32;
};

class LowerPrecision {
 public:
  LowerPrecision(Module& m, PrecisionPolicy policy, const std::vector<SourceLoc>& exact,
                 const std::vector<std::string>& exact_interface)
      : m_(m), policy_(policy), b_(m) {
    for (const SourceLoc& l : exact) exact_.insert(loc_key(l));
    for (const auto* list : {&m.uniforms, &m.inputs})
      for (const InterfaceVar& v : *list)
        if (v.first != kNoReg && std::find(exact_interface.begin(), exact_interface.end(), v.name) != exact_interface.end())
          for (uint32_t k = 0; k < v.type.slot_count(); ++k) exact_regs_.insert(v.first + k);
  }

  void run() {
    for_each_inst(m_.body, [&](const Inst& i) {
      if (i.op == Op::kSample) samplers_.insert(m_.tex_ops[size_t(i.imm)].sampler);
    });
    for (const TexOp& t : m_.tex_ops) samplers_.insert(t.sampler);
    for_each_block(m_.body, [&](Block& blk) { block(blk); });
    // The rounded copies of uniforms, inputs and built-ins, before anything reads them.
    Block entry;
    for (const auto& [original, copy] : entry_copies_) entry.push_back(Stmt{quantize_into(copy, original)});
    std::sort(entry.begin(), entry.end(), [](const Stmt& a, const Stmt& c) {
      return std::get<Inst>(a.node).dst < std::get<Inst>(c.node).dst;  // deterministic order
    });
    m_.body.insert(m_.body.begin(), entry.begin(), entry.end());
  }

 private:
  Level level(Precision p) const {
    Level l;
    l.float_grain = finest_grain();
    if (policy_ == PrecisionPolicy::kFp32) {
      l.float_grain = 0;  // only reached in a binary64 module: every float at binary32
      return l;
    }
    bool reduced = p == Precision::kMedium || p == Precision::kLow;
    if (!reduced) return l;
    if (policy_ == PrecisionPolicy::kFp16) {
      l.float_grain = 1;
      l.int_bits = 16;
    } else if (policy_ == PrecisionPolicy::kEsMin) {
      l.float_grain = p == Precision::kLow ? 2 : 1;
      // ES 1.00 §4.5.2: mediump int (-2^10, 2^10), lowp (-2^8, 2^8); ES 3.00 §4.5.1: mediump
      // [-2^15, 2^15-1] (uint [0, 2^16-1]), lowp [-2^8, 2^8-1] (uint [0, 2^9-1]).
      l.int_bits = p == Precision::kLow ? 9u : (m_.version == 100 ? 11u : 16u);
    }
    return l;
  }

  /// The grain of a value no rounding touches: binary32, or binary64 in a binary64 module.
  int finest_grain() const { return m_.binary64 ? -1 : 0; }
  static bool is_float(ScalarType t) { return t == ScalarType::kFloat; }
  static bool is_integer(ScalarType t) { return t == ScalarType::kInt || t == ScalarType::kUint; }
  bool reduced(const Level& l, ScalarType t) const {
    return is_float(t) ? l.float_grain > finest_grain() : is_integer(t) && l.int_bits < 32;
  }
  /// Whether a value that is binary32 already (a constant, a uniform, an input, a texel)
  /// needs rounding to reach level l: not for binary32 itself.
  bool rounds_binary32(const Level& l, ScalarType t) const {
    return reduced(l, t) && !(is_float(t) && l.float_grain == 0);
  }
  /// Whether a value at level `have` is also representable at level `want`, for type t.
  static bool within(const Level& have, const Level& want, ScalarType t) {
    return is_float(t) ? have.float_grain >= want.float_grain : have.int_bits <= want.int_bits;
  }
  static Level coarser(const Level& a, const Level& c) {
    return Level{std::max(a.float_grain, c.float_grain), std::min(a.int_bits, c.int_bits)};
  }

  bool is_input_class(Reg r) const {
    RegClass c = m_.regs[r].cls;
    return c == RegClass::kUniform || c == RegClass::kInput || c == RegClass::kBuiltin;
  }

  /// The instruction that rounds `src` to `dst`'s level for `dst`'s type.
  Inst quantize_into(Reg dst, Reg src) {
    const RegInfo& d = m_.regs[dst];
    Level l = level(d.precision);
    return quantize_to(dst, src, l);
  }
  Inst quantize_to(Reg dst, Reg src, const Level& l) {
    Inst q;
    q.dst = dst;
    q.src[0] = src;
    ScalarType t = m_.regs[dst].type;
    if (is_float(t)) {
      q.op = l.float_grain >= 2 ? Op::kFQuantLowp : l.float_grain == 1 ? Op::kFQuantHalf : Op::kFQuantSingle;
    } else {
      q.op = t == ScalarType::kInt ? Op::kSWrap : Op::kUWrap;
      q.src[1] = b_.const_uint(l.int_bits);
    }
    return q;
  }

  /// A register read at its declared precision: uniforms, inputs and built-ins through their
  /// rounded entry copy, everything else as it is.
  Reg read(Reg r) {
    if (r == kNoReg || !is_input_class(r) || samplers_.count(r)) return r;
    if (exact_regs_.count(r)) return r;  // this uniform's or input's reads, exempt
    const RegInfo& info = m_.regs[r];
    if (!rounds_binary32(level(info.precision), info.type)) return r;
    auto it = entry_copies_.find(r);
    if (it != entry_copies_.end()) return it->second;
    Reg copy = b_.new_reg(info.type, info.precision, RegClass::kTemp);
    entry_copies_.emplace(r, copy);
    return copy;
  }

  /// Operands that carry a precision of their own (not constants, not precision-less).
  bool has_precision(Reg r) const {
    return r != kNoReg && m_.regs[r].cls != RegClass::kConstant && m_.regs[r].precision != Precision::kNone;
  }

  /// Ops whose result is representable at any level their operands are (so a value rounded
  /// once stays rounded through them).
  static bool preserves_level(Op op) {
    switch (op) {
      case Op::kMov: case Op::kSelect: case Op::kFNeg: case Op::kFAbs: case Op::kFSign: case Op::kFMin:
      case Op::kFMax: case Op::kFFloor: case Op::kFCeil: case Op::kFTrunc: case Op::kFRound:
      case Op::kFRoundEven: case Op::kSMin: case Op::kSMax: case Op::kUMin: case Op::kUMax:
      case Op::kSSign: return true;
      default: return false;
    }
  }

  /// The value operands of an op: the ones an operation precision is taken from.
  static int first_value_operand(Op op) { return op == Op::kSelect ? 1 : 0; }

  void block(Block& blk) {
    rewrite_statements(
        blk, [&](Inst& i, Block& out) { inst(i, out); },
        [&](Reg& r, const SourceLoc&, Block&) { r = read(r); });
  }

  void inst(Inst& i, Block& out) {
    const OpInfo& info = op_info(i.op);
    for (int k = 0; k < info.operand_count && k < 3; ++k) i.src[k] = read(i.src[k]);
    if (exact_.count(loc_key(i.loc))) {  // left at binary32 on purpose
      out.push_back(Stmt{i});
      return;
    }

    if (i.op == Op::kStoreIdx) {
      // The stored value is converted to the range's precision.
      const RegInfo& range = m_.regs[Reg(i.imm)];
      Level want = level(range.precision);
      Reg v = i.src[0];
      if (reduced(want, range.type) && !(has_precision(v) && within(level(m_.regs[v].precision), want, range.type))) {
        Reg t = b_.new_reg(range.type, range.precision);
        Inst q = quantize_to(t, v, want);
        q.loc = i.loc;
        q.origin = i.origin;
        out.push_back(Stmt{q});
        i.src[0] = t;
      }
      out.push_back(Stmt{i});
      return;
    }
    if (i.op == Op::kSample) {
      for_each_tex_operand(m_.tex_ops[size_t(i.imm)], [&](Reg& r) {
        if (r != m_.tex_ops[size_t(i.imm)].sampler) r = read(r);
      });
      if (policy_ == PrecisionPolicy::kFp32) out.push_back(Stmt{i});  // texels are binary32 already
      else round_results(i, 4, out);
      return;
    }
    if (i.dst == kNoReg) {
      out.push_back(Stmt{i});
      return;
    }

    // The operation's precision: the highest of its operands', else the destination's.
    const ScalarType dt = m_.regs[i.dst].type;
    Precision op_p = Precision::kNone;
    bool same_kind = true;  // operands of the result's kind (not a conversion)
    std::vector<int> valued;
    if (i.op == Op::kLoadIdx) {
      op_p = m_.regs[Reg(i.imm)].precision;
    } else {
      for (int k = first_value_operand(i.op); k < info.operand_count && k < 3; ++k) {
        Reg r = i.src[k];
        if (r == kNoReg) continue;
        ScalarType t = m_.regs[r].type;
        if (!is_float(t) && !is_integer(t)) continue;
        if ((i.op == Op::kShl || i.op == Op::kSShr || i.op == Op::kUShr) && k == 1) continue;  // a count
        valued.push_back(k);
        if (is_float(t) != is_float(dt)) same_kind = false;
        if (has_precision(r)) op_p = std::max(op_p, m_.regs[r].precision);
      }
    }
    if (op_p == Precision::kNone) op_p = m_.regs[i.dst].precision;

    // Operands without a precision of their own (constants) are rounded to the operation's.
    Level op_level = level(op_p);
    for (int k : valued) {
      Reg r = i.src[k];
      ScalarType t = m_.regs[r].type;
      if (!has_precision(r)) {
        if (rounds_binary32(op_level, t)) {
          Reg c = b_.new_reg(t, op_p);
          Inst q = quantize_to(c, r, op_level);
          q.loc = i.loc;
          q.origin = i.origin;
          out.push_back(Stmt{q});
          i.src[k] = c;
        }
      }
    }

    // The result: at the operation's precision, then at the destination's.
    Level want = level(m_.regs[i.dst].precision);
    if (same_kind && !valued.empty()) want = coarser(want, op_level);
    if (!reduced(want, dt)) {
      out.push_back(Stmt{i});
      return;
    }
    if (preserves_level(i.op)) {
      bool operands_at_level = true;
      for (int k : valued) {
        Reg r = i.src[k];
        ScalarType t = m_.regs[r].type;
        if (t != dt || !within(level(m_.regs[r].precision), want, dt)) operands_at_level = false;
      }
      if (operands_at_level && !valued.empty()) {
        out.push_back(Stmt{i});
        return;
      }
    }
    round_results(i, 1, out, &want);
  }

  /// Writes `count` results of `i` into fresh temporaries, then rounds each into its register.
  void round_results(Inst& i, int count, Block& out, const Level* forced = nullptr) {
    bool any = false;
    for (int k = 0; k < count; ++k) {
      const RegInfo& d = m_.regs[i.dst + Reg(k)];
      any = any || reduced(forced ? *forced : level(d.precision), d.type);
    }
    if (!any) {
      out.push_back(Stmt{i});
      return;
    }
    Reg first = i.dst;
    Reg temps = kNoReg;
    for (int k = 0; k < count; ++k) {
      const RegInfo d = m_.regs[first + Reg(k)];
      Reg t = b_.new_reg(d.type, d.precision);
      if (k == 0) temps = t;
      FC_CHECK(t == temps + Reg(k));  // consecutive, as a Sample's results must be
    }
    i.dst = temps;
    out.push_back(Stmt{i});
    for (int k = 0; k < count; ++k) {
      Reg dst = first + Reg(k);
      const RegInfo& d = m_.regs[dst];
      Level l = forced ? *forced : level(d.precision);
      if (!reduced(l, d.type)) {
        Inst mv;
        mv.op = Op::kMov;
        mv.dst = dst;
        mv.src[0] = temps + Reg(k);
        mv.loc = i.loc;
        mv.origin = i.origin;
        out.push_back(Stmt{mv});
        continue;
      }
      Inst q = quantize_to(dst, temps + Reg(k), l);
      q.loc = i.loc;
      q.origin = i.origin;
      out.push_back(Stmt{q});
    }
  }

  Module& m_;
  PrecisionPolicy policy_;
  Builder b_;
  std::unordered_set<Reg> samplers_;
  std::unordered_map<Reg, Reg> entry_copies_;  // uniform/input/built-in -> its rounded copy
  std::unordered_set<uint64_t> exact_;          // loc_keys left at binary32
  std::unordered_set<Reg> exact_regs_;          // interface registers read at binary32
};

}  // namespace

void lower_precision(Module& m, PrecisionPolicy policy, const std::vector<SourceLoc>& exact,
                     const std::vector<std::string>& exact_interface) {
  if (policy == PrecisionPolicy::kFp64) return;
  if (policy == PrecisionPolicy::kFp32 && !m.binary64) return;  // nothing to round
  // Desktop GLSL has no precisions to lower (every one is kNone); fp32 in binary64 rounds
  // every float whatever its precision.
  if (!m.es && policy != PrecisionPolicy::kFp32) return;
  LowerPrecision(m, policy, exact, exact_interface).run();
}

}  // namespace fragcheck::ir
