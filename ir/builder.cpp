#include "ir/builder.h"

#include <bit>

#include "base/check.h"

namespace fragcheck::ir {

const char* stage_name(Stage s) { return s == Stage::kVertex ? "vertex" : "fragment"; }

Builder::Builder(Module& m) : m_(m) {
  blocks_.push_back(&m_.body);
  for (Reg r = 0; r < m_.regs.size(); ++r) {
    const RegInfo& info = m_.regs[r];
    if (info.cls == RegClass::kConstant)
      constants_.emplace((uint64_t(info.type) << 32) | info.const_bits, r);
  }
}

Reg Builder::new_reg(ScalarType t, Precision p, RegClass cls, int var) {
  RegInfo info;
  info.type = t;
  info.precision = p;
  info.cls = cls;
  info.var = var;
  m_.regs.push_back(info);
  return Reg(m_.regs.size() - 1);
}

Reg Builder::new_regs(const Type& type, Precision p, RegClass cls, int var) {
  uint32_t n = type.slot_count();
  Reg first = Reg(m_.regs.size());
  for (uint32_t k = 0; k < n; ++k) new_reg(type.slot_scalar(k), p, cls, var);
  return n ? first : kNoReg;
}

Reg Builder::new_variable(const std::string& name, const Type& type, Precision p, RegClass cls) {
  int var = int(m_.vars.size());
  Variable v;
  v.name = name;
  v.type = type;
  v.cls = cls;
  m_.vars.push_back(v);
  Reg first = new_regs(type, p, cls, var);
  m_.vars[var].first = first;
  return first;
}

Reg Builder::const_bits(ScalarType t, uint32_t bits) {
  uint64_t key = (uint64_t(t) << 32) | bits;
  auto it = constants_.find(key);
  if (it != constants_.end()) return it->second;
  Reg r = new_reg(t, Precision::kNone, RegClass::kConstant);
  m_.regs[r].const_bits = bits;
  constants_.emplace(key, r);
  return r;
}

void Builder::check(Reg violated, const std::string& what, SourceLoc at) {
  m_.checks.push_back(CheckSite{at, what});
  Inst i;
  i.op = Op::kCheck;
  i.src[0] = violated;
  i.imm = int32_t(m_.checks.size() - 1);
  i.loc = loc_;
  i.origin = origin_;
  append(Stmt{i});
}

Reg Builder::const_float(float v) { return const_bits(ScalarType::kFloat, std::bit_cast<uint32_t>(v)); }
Reg Builder::const_int(int32_t v) { return const_bits(ScalarType::kInt, uint32_t(v)); }
Reg Builder::const_uint(uint32_t v) { return const_bits(ScalarType::kUint, v); }
Reg Builder::const_bool(bool v) { return const_bits(ScalarType::kBool, v ? 1u : 0u); }

Reg Builder::emit(Op op, ScalarType t, Precision p, Reg a, Reg b, Reg c) {
  Reg dst = new_reg(t, p);
  emit_to(op, dst, a, b, c);
  return dst;
}

void Builder::emit_to(Op op, Reg dst, Reg a, Reg b, Reg c) {
  Inst i;
  i.op = op;
  i.dst = dst;
  i.src = {a, b, c};
  i.loc = loc_;
  i.origin = origin_;
  append(Stmt{i});
}

Reg Builder::load_indexed(Reg range_first, uint32_t range_len, Reg index, Precision p) {
  FC_CHECK(range_len > 0);
  Reg dst = new_reg(m_.regs[range_first].type, p);
  Inst i;
  i.op = Op::kLoadIdx;
  i.dst = dst;
  i.src = {index, kNoReg, kNoReg};
  i.imm = int32_t(range_first);
  i.imm2 = int32_t(range_len);
  i.loc = loc_;
  i.origin = origin_;
  append(Stmt{i});
  return dst;
}

void Builder::store_indexed(Reg range_first, uint32_t range_len, Reg index, Reg value, Reg valid) {
  Inst i;
  i.op = Op::kStoreIdx;
  i.src = {value, index, valid};
  i.imm = int32_t(range_first);
  i.imm2 = int32_t(range_len);
  i.loc = loc_;
  i.origin = origin_;
  append(Stmt{i});
}

Reg Builder::sample(uint32_t tex, ScalarType t, Precision p) {
  Reg first = new_reg(t, p);
  for (int k = 1; k < 4; ++k) new_reg(t, p);
  Inst i;
  i.op = Op::kSample;
  i.dst = first;
  i.imm = int32_t(tex);
  i.loc = loc_;
  i.origin = origin_;
  append(Stmt{i});
  return first;
}

void Builder::append(Stmt s) {
  ++appended_;
  blocks_.back()->push_back(std::move(s));
}

void Builder::jump(JumpKind k) {
  JumpStmt j;
  j.kind = k;
  j.loc = loc_;
  append(Stmt{j});
}

}  // namespace fragcheck::ir
