// Expressions: operators, conversions, constructors and access chains. Values are flattened
// into scalar registers; operations are scalarized component by component with scalar
// operands broadcast, as GLSL's operator rules say.
#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>

#include "frontend/lower.h"
#include "base/check.h"

namespace fragcheck::frontend {

using glslang::TIntermBinary;
using glslang::TIntermTyped;
using glslang::TOperator;
using ir::Op;
using ir::Reg;
using ir::ScalarType;

namespace {

bool is_index_op(TOperator op) {
  return op == glslang::EOpIndexDirect || op == glslang::EOpIndexIndirect ||
         op == glslang::EOpIndexDirectStruct || op == glslang::EOpVectorSwizzle;
}

/// A symbol or an index/swizzle chain ending in one: can be read through an l-value.
bool is_access_chain(TIntermTyped* n) {
  if (n->getAsSymbolNode()) return true;
  TIntermBinary* b = n->getAsBinaryNode();
  return b && is_index_op(b->getOp()) && is_access_chain(b->getLeft());
}

ir::Precision max_precision(ir::Precision a, ir::Precision b) { return a > b ? a : b; }

Reg zero_of(ir::Builder& b, ScalarType t) { return b.const_bits(t, 0); }

}  // namespace

Value Lowerer::make_value(const ir::Type& t, ir::Precision p) {
  Value v;
  v.type = t;
  v.precision = p;
  return v;
}

void Lowerer::snapshot(Value& v) {
  for (Reg& r : v.regs)
    if (m_.regs[r].cls != ir::RegClass::kConstant) r = emit(Op::kMov, m_.regs[r].type, v.precision, r);
}

Reg Lowerer::contiguous(const Value& v) {
  bool ok = !v.regs.empty();
  for (size_t k = 1; ok && k < v.regs.size(); ++k) ok = v.regs[k] == v.regs[0] + k;
  if (ok) return v.regs[0];
  Reg first = builder_.new_regs(v.type, v.precision, ir::RegClass::kVariable);
  check_limits(glslang::TSourceLoc{});
  for (size_t k = 0; k < v.regs.size(); ++k) builder_.move(first + Reg(k), v.regs[k]);
  return first;
}

Reg Lowerer::convert_scalar(Reg r, ScalarType to, ir::Precision p) {
  ScalarType from = m_.regs[r].type;
  if (from == to) return r;
  using S = ScalarType;
  switch (from) {
    case S::kFloat:
      return emit(to == S::kInt ? Op::kF2S : to == S::kUint ? Op::kF2U : Op::kF2B, to, p, r);
    case S::kInt:
    case S::kUint:
      if (to == S::kFloat) return emit(from == S::kInt ? Op::kS2F : Op::kU2F, to, p, r);
      if (to == S::kBool) return emit(Op::kN2B, to, p, r);
      return emit(Op::kBitcast, to, p, r);
    case S::kBool:
      if (to == S::kFloat) return emit(Op::kB2F, to, p, r);
      return emit(Op::kB2N, to, p, r);
  }
  return r;
}

Value Lowerer::convert(const Value& v, const ir::Type& to) {
  Value out = make_value(to, v.precision);
  uint32_t n = to.slot_count();
  for (uint32_t k = 0; k < n; ++k) {
    Reg src = v.regs.size() == 1 ? v.regs[0] : v.regs.at(k);
    out.regs.push_back(convert_scalar(src, to.slot_scalar(k), v.precision));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// L-values

LValue Lowerer::lvalue(TIntermTyped* n) {
  NestingGuard nesting(*this, n->getLoc());
  set_loc(n->getLoc());
  if (auto* s = n->getAsSymbolNode()) {
    VarInfo& v = symbol(s);
    LValue lv;
    lv.type = v.type;
    lv.precision = v.precision;
    for (uint32_t k = 0; k < v.type.slot_count(); ++k) {
      Slot slot;
      slot.reg = v.first + k;
      lv.slots.push_back(slot);
    }
    return lv;
  }
  TIntermBinary* bn = n->getAsBinaryNode();
  if (!bn || !is_index_op(bn->getOp()))
    fail("expression is not an l-value", n->getLoc());
  LValue base = lvalue(bn->getLeft());
  set_loc(bn->getLoc());
  LValue out;
  out.type = convert_type(n->getType(), n->getLoc());
  out.precision = max_precision(base.precision, precision_of(n));
  const ir::Type& bt = base.type;
  switch (bn->getOp()) {
    case glslang::EOpIndexDirect: {
      int idx = bn->getRight()->getAsConstantUnion()->getConstArray()[0].getIConst();
      uint32_t stride = out.type.slot_count();
      uint32_t count = stride ? uint32_t(base.slots.size()) / stride : 0;
      if (idx < 0 || uint32_t(idx) >= count) fail("index " + std::to_string(idx) + " out of range", bn->getLoc());
      out.slots.assign(base.slots.begin() + idx * stride, base.slots.begin() + (idx + 1) * stride);
      return out;
    }
    case glslang::EOpIndexDirectStruct: {
      int field = bn->getRight()->getAsConstantUnion()->getConstArray()[0].getIConst();
      uint32_t offset = 0;
      for (int f = 0; f < field; ++f) offset += (*bt.fields)[f].type.slot_count();
      uint32_t len = out.type.slot_count();
      out.slots.assign(base.slots.begin() + offset, base.slots.begin() + offset + len);
      return out;
    }
    case glslang::EOpVectorSwizzle: {
      for (TIntermNode* c : bn->getRight()->getAsAggregate()->getSequence()) {
        int k = c->getAsConstantUnion()->getConstArray()[0].getIConst();
        out.slots.push_back(base.slots.at(k));
      }
      return out;
    }
    case glslang::EOpIndexIndirect: {
      Value iv = rvalue(bn->getRight());
      set_loc(bn->getLoc());
      Reg index = convert_scalar(iv.regs[0], ScalarType::kInt, ir::Precision::kHigh);
      uint32_t stride = out.type.slot_count();
      uint32_t count = stride ? uint32_t(base.slots.size()) / stride : 0;
      if (count == 0) fail("indexing an empty value", bn->getLoc());
      bool all_static = true, contiguous_regs = true;
      for (size_t k = 0; k < base.slots.size(); ++k) {
        all_static = all_static && !base.slots[k].dynamic();
        contiguous_regs = contiguous_regs && base.slots[k].reg == base.slots[0].reg + k;
      }
      Reg scaled = stride == 1 ? index
                               : emit(Op::kIMul, ScalarType::kInt, ir::Precision::kHigh, index,
                                      builder_.const_int(int32_t(stride)));
      if (all_static && !contiguous_regs) {  // a swizzle: pick among its registers
        for (uint32_t c = 0; c < stride; ++c) {
          Slot s;
          s.index = index;
          for (uint32_t k = 0; k < count; ++k) s.choices.push_back(base.slots[k * stride + c].reg);
          out.slots.push_back(s);
        }
        return out;
      }
      if (all_static) {
        for (uint32_t c = 0; c < stride; ++c) {
          Slot s;
          s.range_first = base.slots[0].reg;
          s.range_len = uint32_t(base.slots.size());
          s.index = c == 0 ? scaled
                           : emit(Op::kIAdd, ScalarType::kInt, ir::Precision::kHigh, scaled,
                                  builder_.const_int(int32_t(c)));
          out.slots.push_back(s);
        }
        return out;
      }
      // Nested dynamic index: the outer range stays; this level adds its own bounds check.
      Reg in_range = emit(Op::kULt, ScalarType::kBool, ir::Precision::kNone,
                          emit(Op::kBitcast, ScalarType::kUint, ir::Precision::kHigh, index),
                          builder_.const_uint(count));
      for (uint32_t c = 0; c < stride; ++c) {
        const Slot& first = base.slots[0];
        Slot s = first;
        Reg off = emit(Op::kIAdd, ScalarType::kInt, ir::Precision::kHigh, first.index, scaled);
        s.index = c == 0 ? off
                         : emit(Op::kIAdd, ScalarType::kInt, ir::Precision::kHigh, off,
                                builder_.const_int(int32_t(c)));
        s.valid = first.valid == ir::kNoReg
                      ? in_range
                      : emit(Op::kBAnd, ScalarType::kBool, ir::Precision::kNone, first.valid, in_range);
        out.slots.push_back(s);
      }
      return out;
    }
    default: break;
  }
  fail("expression is not an l-value", n->getLoc());
}

Value Lowerer::load(const LValue& lv) {
  Value v = make_value(lv.type, lv.precision);
  for (const Slot& s : lv.slots) {
    if (!s.dynamic()) {
      v.regs.push_back(s.reg);
      continue;
    }
    if (!s.choices.empty()) {
      Reg r = s.choices[0];
      for (size_t k = 1; k < s.choices.size(); ++k) {
        Reg is_k = emit(Op::kIEq, ScalarType::kBool, ir::Precision::kNone, s.index, builder_.const_int(int32_t(k)));
        r = emit(Op::kSelect, m_.regs[r].type, lv.precision, is_k, s.choices[k], r);
      }
      v.regs.push_back(r);
      continue;
    }
    Reg r = builder_.load_indexed(s.range_first, s.range_len, s.index, lv.precision);
    if (s.valid != ir::kNoReg)
      r = emit(Op::kSelect, m_.regs[r].type, lv.precision, s.valid, r, zero_of(builder_, m_.regs[r].type));
    v.regs.push_back(r);
  }
  return v;
}

void Lowerer::store(const LValue& lv, const Value& value) {
  Value v = value;
  if (v.regs.size() == 1 && lv.slots.size() > 1) v.regs.assign(lv.slots.size(), v.regs[0]);
  FC_CHECK(v.regs.size() == lv.slots.size());
  // When the value reads registers this store writes (v.xy = v.yx, a[i] = a[0].yx), copy it
  // first so no slot reads a register an earlier slot already overwrote.
  bool overlap = false;
  for (Reg r : v.regs) {
    for (const Slot& s : lv.slots) {
      bool hit = !s.dynamic() ? s.reg == r
                 : !s.choices.empty() ? std::find(s.choices.begin(), s.choices.end(), r) != s.choices.end()
                                      : (r >= s.range_first && r < s.range_first + s.range_len);
      if (hit) {
        overlap = true;
        break;
      }
    }
    if (overlap) break;
  }
  if (overlap) snapshot(v);
  for (size_t k = 0; k < lv.slots.size(); ++k) {
    const Slot& s = lv.slots[k];
    Reg src = v.regs[k];
    if (!s.dynamic()) {
      ir::RegClass c = m_.regs[s.reg].cls;
      if (c == ir::RegClass::kConstant || c == ir::RegClass::kUniform)
        fail("assignment to a read-only variable", glslang::TSourceLoc{});
      builder_.move(s.reg, src);
    } else if (!s.choices.empty()) {
      for (size_t c = 0; c < s.choices.size(); ++c) {
        Reg is_c = emit(Op::kIEq, ScalarType::kBool, ir::Precision::kNone, s.index, builder_.const_int(int32_t(c)));
        builder_.move(s.choices[c], emit(Op::kSelect, m_.regs[src].type, lv.precision, is_c, src, s.choices[c]));
      }
    } else {
      builder_.store_indexed(s.range_first, s.range_len, s.index, src, s.valid);
    }
  }
}

Value Lowerer::index_value(const Value& base, Reg index, const glslang::TSourceLoc& loc) {
  // Dynamic index of an r-value (a call result, a constant array): copy into one range.
  const ir::Type& bt = base.type;
  ir::Type et;
  if (bt.is_array()) et = *bt.element;
  else if (bt.is_matrix()) et = ir::Type::vector_of(ScalarType::kFloat, bt.rows);
  else et = ir::Type::scalar_of(bt.scalar);
  uint32_t stride = et.slot_count();
  Reg first = contiguous(base);
  Reg scaled = stride == 1 ? index
                           : emit(Op::kIMul, ScalarType::kInt, ir::Precision::kHigh, index,
                                  builder_.const_int(int32_t(stride)));
  Value out = make_value(et, base.precision);
  for (uint32_t c = 0; c < stride; ++c) {
    Reg idx = c == 0 ? scaled
                     : emit(Op::kIAdd, ScalarType::kInt, ir::Precision::kHigh, scaled,
                            builder_.const_int(int32_t(c)));
    out.regs.push_back(builder_.load_indexed(first, uint32_t(base.regs.size()), idx, base.precision));
  }
  (void)loc;
  return out;
}

// ---------------------------------------------------------------------------------------------
// R-values

Value Lowerer::rvalue(TIntermTyped* n) {
  NestingGuard nesting(*this, n->getLoc());
  set_loc(n->getLoc());
  check_limits(n->getLoc());
  if (auto* s = n->getAsSymbolNode()) {
    if (s->getType().getQualifier().storage == glslang::EvqConst && !s->getConstArray().empty())
      return constant_value(s->getType(), s->getConstArray(), s->getLoc(), false);
    VarInfo& v = symbol(s);
    Value out = make_value(v.type, v.precision);
    for (uint32_t k = 0; k < v.type.slot_count(); ++k) out.regs.push_back(v.first + k);
    return out;
  }
  if (auto* c = n->getAsConstantUnion()) {
    // Arrays of constants indexed dynamically need a contiguous range; scalars are interned.
    return constant_value(c->getType(), c->getConstArray(), c->getLoc(), c->getType().isArray());
  }
  if (auto* b = n->getAsBinaryNode()) return binary(b);
  if (auto* u = n->getAsUnaryNode()) return unary(u);
  if (auto* a = n->getAsAggregate()) return aggregate(a);
  if (auto* sel = n->getAsSelectionNode()) return selection_value(sel);
  unsupported("expression node", n->getLoc());
}

bool Lowerer::has_side_effects(TIntermNode* n) {
  if (!n) return false;
  if (n->getAsSymbolNode() || n->getAsConstantUnion()) return false;
  if (auto* b = n->getAsBinaryNode()) {
    TOperator op = b->getOp();
    if (op >= glslang::EOpAssign && op <= glslang::EOpRightShiftAssign) return true;
    return has_side_effects(b->getLeft()) || has_side_effects(b->getRight());
  }
  if (auto* u = n->getAsUnaryNode()) {
    TOperator op = u->getOp();
    if (op == glslang::EOpPostIncrement || op == glslang::EOpPostDecrement ||
        op == glslang::EOpPreIncrement || op == glslang::EOpPreDecrement)
      return true;
    return has_side_effects(u->getOperand());
  }
  if (auto* a = n->getAsAggregate()) {
    if (a->getOp() == glslang::EOpFunctionCall) return true;
    for (TIntermNode* c : a->getSequence())
      if (has_side_effects(c)) return true;
    return false;
  }
  if (auto* s = n->getAsSelectionNode())
    return has_side_effects(s->getCondition()) || has_side_effects(s->getTrueBlock()) ||
           has_side_effects(s->getFalseBlock());
  return true;
}

namespace {

Op component_op(TOperator op, ScalarType t, bool* lowered_mod) {
  bool f = t == ScalarType::kFloat, s = t == ScalarType::kInt;
  *lowered_mod = false;
  switch (op) {
    case glslang::EOpAdd: return f ? Op::kFAdd : Op::kIAdd;
    case glslang::EOpSub: return f ? Op::kFSub : Op::kISub;
    case glslang::EOpMul:
    case glslang::EOpVectorTimesScalar:
    case glslang::EOpMatrixTimesScalar: return f ? Op::kFMul : Op::kIMul;
    case glslang::EOpDiv: return f ? Op::kFDiv : (s ? Op::kSDiv : Op::kUDiv);
    case glslang::EOpMod:
      if (f) *lowered_mod = true;
      return s ? Op::kSMod : Op::kUMod;
    case glslang::EOpAnd: return Op::kBitAnd;
    case glslang::EOpInclusiveOr: return Op::kBitOr;
    case glslang::EOpExclusiveOr: return Op::kBitXor;
    case glslang::EOpLeftShift: return Op::kShl;
    case glslang::EOpRightShift: return s ? Op::kSShr : Op::kUShr;
    default: return Op::kMov;
  }
}

TOperator base_of_assign(TOperator op) {
  switch (op) {
    case glslang::EOpAddAssign: return glslang::EOpAdd;
    case glslang::EOpSubAssign: return glslang::EOpSub;
    case glslang::EOpMulAssign: return glslang::EOpMul;
    case glslang::EOpVectorTimesMatrixAssign: return glslang::EOpVectorTimesMatrix;
    case glslang::EOpVectorTimesScalarAssign: return glslang::EOpVectorTimesScalar;
    case glslang::EOpMatrixTimesScalarAssign: return glslang::EOpMatrixTimesScalar;
    case glslang::EOpMatrixTimesMatrixAssign: return glslang::EOpMatrixTimesMatrix;
    case glslang::EOpDivAssign: return glslang::EOpDiv;
    case glslang::EOpModAssign: return glslang::EOpMod;
    case glslang::EOpAndAssign: return glslang::EOpAnd;
    case glslang::EOpInclusiveOrAssign: return glslang::EOpInclusiveOr;
    case glslang::EOpExclusiveOrAssign: return glslang::EOpExclusiveOr;
    case glslang::EOpLeftShiftAssign: return glslang::EOpLeftShift;
    case glslang::EOpRightShiftAssign: return glslang::EOpRightShift;
    default: return glslang::EOpNull;
  }
}

}  // namespace

Value Lowerer::arith(TOperator op, const ir::Type& result, const Value& a, const Value& b,
                     const glslang::TSourceLoc& loc) {
  ir::Precision p = max_precision(a.precision, b.precision);
  Value out = make_value(result, p);
  auto comp = [](const Value& v, uint32_t k) { return v.regs.size() == 1 ? v.regs[0] : v.regs.at(k); };
  switch (op) {
    case glslang::EOpMatrixTimesVector: {  // (M v)[r] = sum_c M[c][r] v[c]
      int cols = a.type.cols, rows = a.type.rows;
      for (int r = 0; r < rows; ++r) {
        Reg acc = emit(Op::kFMul, ScalarType::kFloat, p, a.regs[r], b.regs[0]);
        for (int c = 1; c < cols; ++c)
          acc = emit(Op::kFAdd, ScalarType::kFloat, p, acc,
                     emit(Op::kFMul, ScalarType::kFloat, p, a.regs[c * rows + r], b.regs[c]));
        out.regs.push_back(acc);
      }
      return out;
    }
    case glslang::EOpVectorTimesMatrix: {  // (v M)[c] = sum_r v[r] M[c][r]
      int cols = b.type.cols, rows = b.type.rows;
      for (int c = 0; c < cols; ++c) {
        Reg acc = emit(Op::kFMul, ScalarType::kFloat, p, a.regs[0], b.regs[c * rows]);
        for (int r = 1; r < rows; ++r)
          acc = emit(Op::kFAdd, ScalarType::kFloat, p, acc,
                     emit(Op::kFMul, ScalarType::kFloat, p, a.regs[r], b.regs[c * rows + r]));
        out.regs.push_back(acc);
      }
      return out;
    }
    case glslang::EOpMatrixTimesMatrix: {  // (A B)[c][r] = sum_k A[k][r] B[c][k]
      int inner = a.type.cols, rows = a.type.rows, cols = b.type.cols;
      for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows; ++r) {
          Reg acc = emit(Op::kFMul, ScalarType::kFloat, p, a.regs[r], b.regs[c * inner]);
          for (int k = 1; k < inner; ++k)
            acc = emit(Op::kFAdd, ScalarType::kFloat, p, acc,
                       emit(Op::kFMul, ScalarType::kFloat, p, a.regs[k * rows + r], b.regs[c * inner + k]));
          out.regs.push_back(acc);
        }
      return out;
    }
    default: break;
  }
  uint32_t n = result.slot_count();
  for (uint32_t k = 0; k < n; ++k) {
    Reg x = comp(a, k), y = comp(b, k);
    ScalarType t = m_.regs[x].type;
    bool lowered_mod = false;
    Op o = component_op(op, t, &lowered_mod);
    if (o == Op::kMov && !lowered_mod) unsupported("operator " + std::to_string(int(op)), loc);
    if (lowered_mod) {  // GLSL mod: x - y * floor(x / y)
      Reg q = emit(Op::kFFloor, t, p, emit(Op::kFDiv, t, p, x, y));
      out.regs.push_back(emit(Op::kFSub, t, p, x, emit(Op::kFMul, t, p, y, q)));
      continue;
    }
    out.regs.push_back(emit(o, t, p, x, y));
  }
  return out;
}

Value Lowerer::compare_all(bool equal, const Value& a, const Value& b) {
  Reg acc = ir::kNoReg;
  for (size_t k = 0; k < a.regs.size(); ++k) {
    ScalarType t = m_.regs[a.regs[k]].type;
    Op o = t == ScalarType::kFloat ? Op::kFEq : t == ScalarType::kBool ? Op::kBEq : Op::kIEq;
    Reg e = emit(o, ScalarType::kBool, ir::Precision::kNone, a.regs[k], b.regs[k]);
    acc = acc == ir::kNoReg ? e : emit(Op::kBAnd, ScalarType::kBool, ir::Precision::kNone, acc, e);
  }
  if (acc == ir::kNoReg) acc = builder_.const_bool(true);
  if (!equal) acc = emit(Op::kBNot, ScalarType::kBool, ir::Precision::kNone, acc);
  Value out = make_value(ir::Type::scalar_of(ScalarType::kBool), ir::Precision::kNone);
  out.regs.push_back(acc);
  return out;
}

namespace {

Op relational_op(TOperator op, ScalarType t) {
  bool f = t == ScalarType::kFloat, s = t == ScalarType::kInt;
  switch (op) {
    case glslang::EOpLessThan: return f ? Op::kFLt : s ? Op::kSLt : Op::kULt;
    case glslang::EOpGreaterThan: return f ? Op::kFGt : s ? Op::kSGt : Op::kUGt;
    case glslang::EOpLessThanEqual: return f ? Op::kFLe : s ? Op::kSLe : Op::kULe;
    case glslang::EOpGreaterThanEqual: return f ? Op::kFGe : s ? Op::kSGe : Op::kUGe;
    case glslang::EOpVectorEqual: return f ? Op::kFEq : t == ScalarType::kBool ? Op::kBEq : Op::kIEq;
    case glslang::EOpVectorNotEqual: return f ? Op::kFNe : t == ScalarType::kBool ? Op::kBXor : Op::kINe;
    default: return Op::kMov;
  }
}

}  // namespace

Value Lowerer::binary(TIntermBinary* n) {
  TOperator op = n->getOp();
  const glslang::TSourceLoc& loc = n->getLoc();
  const int32_t origin = record_origin(loc, false);
  if (op == glslang::EOpAssign) {
    LValue lv = lvalue(n->getLeft());
    Value v = rvalue(n->getRight());
    set_loc(loc, origin);
    if (v.type != lv.type && v.type.is_numeric()) v = convert(v, lv.type);
    store(lv, v);
    return v;
  }
  if (TOperator base = base_of_assign(op); base != glslang::EOpNull) {
    LValue lv = lvalue(n->getLeft());
    Value cur = load(lv);
    if (has_side_effects(n->getRight())) snapshot(cur);
    Value rhs = rvalue(n->getRight());
    set_loc(loc, origin);
    Value res = arith(base, lv.type, cur, rhs, loc);
    store(lv, res);
    return res;
  }
  if (is_index_op(op)) {
    if (is_access_chain(n)) return load(lvalue(n));
    Value base = rvalue(n->getLeft());
    set_loc(loc, origin);
    ir::Type rt = convert_type(n->getType(), loc);
    Value out = make_value(rt, base.precision);
    switch (op) {
      case glslang::EOpIndexDirect: {
        int idx = n->getRight()->getAsConstantUnion()->getConstArray()[0].getIConst();
        uint32_t stride = rt.slot_count();
        if (idx < 0 || (idx + 1) * stride > base.regs.size()) fail("index out of range", loc);
        out.regs.assign(base.regs.begin() + idx * stride, base.regs.begin() + (idx + 1) * stride);
        return out;
      }
      case glslang::EOpIndexDirectStruct: {
        int field = n->getRight()->getAsConstantUnion()->getConstArray()[0].getIConst();
        uint32_t offset = 0;
        for (int f = 0; f < field; ++f) offset += (*base.type.fields)[f].type.slot_count();
        out.regs.assign(base.regs.begin() + offset, base.regs.begin() + offset + rt.slot_count());
        return out;
      }
      case glslang::EOpVectorSwizzle:
        for (TIntermNode* c : n->getRight()->getAsAggregate()->getSequence())
          out.regs.push_back(base.regs.at(c->getAsConstantUnion()->getConstArray()[0].getIConst()));
        return out;
      case glslang::EOpIndexIndirect: {
        Value iv = rvalue(n->getRight());
        set_loc(loc, origin);
        Reg index = convert_scalar(iv.regs[0], ScalarType::kInt, ir::Precision::kHigh);
        return index_value(base, index, loc);
      }
      default: break;
    }
  }
  if (op == glslang::EOpLogicalAnd || op == glslang::EOpLogicalOr) {
    Value a = rvalue(n->getLeft());
    set_loc(loc, origin);
    if (!has_side_effects(n->getRight())) {
      Value bv = rvalue(n->getRight());
      set_loc(loc, origin);
      Value out = make_value(ir::Type::scalar_of(ScalarType::kBool), ir::Precision::kNone);
      out.regs.push_back(emit(op == glslang::EOpLogicalAnd ? Op::kBAnd : Op::kBOr, ScalarType::kBool,
                              ir::Precision::kNone, a.regs[0], bv.regs[0]));
      return out;
    }
    // Short circuit: the right side (with its side effects) runs only on lanes that need it.
    Reg result = builder_.new_reg(ScalarType::kBool, ir::Precision::kNone, ir::RegClass::kVariable);
    builder_.move(result, a.regs[0]);
    ir::IfStmt s;
    s.loc = builder_.loc();
    s.cond = op == glslang::EOpLogicalAnd ? a.regs[0]
                                          : emit(Op::kBNot, ScalarType::kBool, ir::Precision::kNone, a.regs[0]);
    builder_.push_block(&s.then_block);
    Value bv = rvalue(n->getRight());
    builder_.move(result, bv.regs[0]);
    builder_.pop_block();
    builder_.append(ir::Stmt{std::move(s)});
    Value out = make_value(ir::Type::scalar_of(ScalarType::kBool), ir::Precision::kNone);
    out.regs.push_back(result);
    return out;
  }
  Value a = rvalue(n->getLeft());
  if (has_side_effects(n->getRight())) snapshot(a);
  Value bv = rvalue(n->getRight());
  set_loc(loc, origin);
  switch (op) {
    case glslang::EOpEqual: return compare_all(true, a, bv);
    case glslang::EOpNotEqual: return compare_all(false, a, bv);
    case glslang::EOpLogicalXor: {
      Value out = make_value(ir::Type::scalar_of(ScalarType::kBool), ir::Precision::kNone);
      out.regs.push_back(emit(Op::kBXor, ScalarType::kBool, ir::Precision::kNone, a.regs[0], bv.regs[0]));
      return out;
    }
    case glslang::EOpLessThan:
    case glslang::EOpGreaterThan:
    case glslang::EOpLessThanEqual:
    case glslang::EOpGreaterThanEqual: {
      ir::Type rt = convert_type(n->getType(), loc);
      Value out = make_value(rt, ir::Precision::kNone);
      for (size_t k = 0; k < a.regs.size(); ++k)
        out.regs.push_back(emit(relational_op(op, m_.regs[a.regs[k]].type), ScalarType::kBool,
                                ir::Precision::kNone, a.regs[k], bv.regs[k]));
      return out;
    }
    default: break;
  }
  Value out = arith(op, convert_type(n->getType(), loc), a, bv, loc);
  out.precision = max_precision(out.precision, precision_of(n));
  return out;
}

Value Lowerer::unary(glslang::TIntermUnary* n) {
  TOperator op = n->getOp();
  const glslang::TSourceLoc& loc = n->getLoc();
  switch (op) {
    case glslang::EOpPreIncrement:
    case glslang::EOpPreDecrement:
    case glslang::EOpPostIncrement:
    case glslang::EOpPostDecrement: {
      LValue lv = lvalue(n->getOperand());
      set_loc(loc);
      Value cur = load(lv);
      bool post = op == glslang::EOpPostIncrement || op == glslang::EOpPostDecrement;
      bool inc = op == glslang::EOpPreIncrement || op == glslang::EOpPostIncrement;
      if (post) snapshot(cur);
      Value res = make_value(lv.type, lv.precision);
      for (Reg r : cur.regs) {
        ScalarType t = m_.regs[r].type;
        Reg one = t == ScalarType::kFloat ? fconst(1.0f) : builder_.const_bits(t, 1);
        Op o = t == ScalarType::kFloat ? (inc ? Op::kFAdd : Op::kFSub) : (inc ? Op::kIAdd : Op::kISub);
        res.regs.push_back(emit(o, t, lv.precision, r, one));
      }
      store(lv, res);
      return post ? cur : res;
    }
    default: break;
  }
  Value v = rvalue(n->getOperand());
  set_loc(loc);
  ir::Type rt = convert_type(n->getType(), loc);
  Value out = make_value(rt, max_precision(v.precision, precision_of(n)));
  switch (op) {
    case glslang::EOpNegative:
      for (Reg r : v.regs) {
        ScalarType t = m_.regs[r].type;
        out.regs.push_back(emit(t == ScalarType::kFloat ? Op::kFNeg : Op::kINeg, t, out.precision, r));
      }
      return out;
    case glslang::EOpLogicalNot:
    case glslang::EOpVectorLogicalNot:
      for (Reg r : v.regs) out.regs.push_back(emit(Op::kBNot, ScalarType::kBool, ir::Precision::kNone, r));
      return out;
    case glslang::EOpBitwiseNot:
      for (Reg r : v.regs) out.regs.push_back(emit(Op::kBitNot, m_.regs[r].type, out.precision, r));
      return out;
    default: break;
  }
  if (op >= glslang::EOpConvInt8ToBool && op <= glslang::EOpConvDoubleToFloat) return convert(v, rt);
  Value result;
  std::vector<TIntermTyped*> args{n->getOperand()};
  if (builtin(op, n, args, &result)) return result;
  unsupported(std::string("operator ") + std::to_string(int(op)), loc);
}

Value Lowerer::aggregate(glslang::TIntermAggregate* n) {
  TOperator op = n->getOp();
  const glslang::TSourceLoc& loc = n->getLoc();
  if (op == glslang::EOpFunctionCall) return call(n);
  if (op == glslang::EOpComma) {
    Value last;
    for (TIntermNode* c : n->getSequence()) {
      if (auto* t = c->getAsTyped()) last = rvalue(t);
      else statement(c);
    }
    return last;
  }
  if ((op >= glslang::EOpConstructGuardStart && op < glslang::EOpConstructGuardEnd) ||
      op == glslang::EOpConstructStruct)
    return construct(n);
  std::vector<TIntermTyped*> args;
  for (TIntermNode* c : n->getSequence()) args.push_back(c->getAsTyped());
  if (op == glslang::EOpLessThan || op == glslang::EOpGreaterThan || op == glslang::EOpLessThanEqual ||
      op == glslang::EOpGreaterThanEqual || op == glslang::EOpVectorEqual ||
      op == glslang::EOpVectorNotEqual) {
    Value a = rvalue(args[0]);
    Value bv = rvalue(args[1]);
    set_loc(loc);
    Value out = make_value(convert_type(n->getType(), loc), ir::Precision::kNone);
    for (size_t k = 0; k < a.regs.size(); ++k)
      out.regs.push_back(emit(relational_op(op, m_.regs[a.regs[k]].type), ScalarType::kBool,
                              ir::Precision::kNone, a.regs[k], bv.regs[k]));
    return out;
  }
  if (op == glslang::EOpMul) {  // matrixCompMult
    Value a = rvalue(args[0]);
    Value bv = rvalue(args[1]);
    set_loc(loc);
    return arith(glslang::EOpMul, a.type, a, bv, loc);
  }
  Value result;
  if (builtin(op, n, args, &result)) return result;
  unsupported("built-in operation " + std::to_string(int(op)), loc);
}

Value Lowerer::construct(glslang::TIntermAggregate* n) {
  const glslang::TSourceLoc& loc = n->getLoc();
  const int32_t origin = record_origin(loc, true);
  ir::Type rt = convert_type(n->getType(), loc);
  std::vector<Value> args;
  const auto& seq = n->getSequence();
  for (size_t i = 0; i < seq.size(); ++i) {
    args.push_back(rvalue(seq[i]->getAsTyped()));
    bool later_effects = false;
    for (size_t j = i + 1; j < seq.size(); ++j) later_effects = later_effects || has_side_effects(seq[j]);
    if (later_effects) snapshot(args.back());
  }
  set_loc(loc, origin);
  ir::Precision p = precision_of(n);
  for (const Value& a : args) p = max_precision(p, a.precision);
  Value out = make_value(rt, p);
  if (rt.is_struct() || rt.is_array()) {
    for (const Value& a : args) out.regs.insert(out.regs.end(), a.regs.begin(), a.regs.end());
    if (out.regs.size() != rt.slot_count()) fail("constructor has the wrong number of components", loc);
    return out;
  }
  std::vector<Reg> comps;
  for (const Value& a : args) comps.insert(comps.end(), a.regs.begin(), a.regs.end());
  if (comps.empty()) fail("constructor without arguments", loc);
  ScalarType st = rt.scalar;
  if (rt.is_matrix()) {
    int cols = rt.cols, rows = rt.rows;
    if (args.size() == 1 && args[0].type.is_matrix()) {  // from a matrix: overlap, identity elsewhere
      const Value& m = args[0];
      for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows; ++r) {
          if (c < m.type.cols && r < m.type.rows) out.regs.push_back(m.regs[c * m.type.rows + r]);
          else out.regs.push_back(fconst(c == r ? 1.0f : 0.0f));
        }
      return out;
    }
    if (comps.size() == 1) {  // diagonal
      Reg d = convert_scalar(comps[0], ScalarType::kFloat, p);
      for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows; ++r) out.regs.push_back(c == r ? d : fconst(0.0f));
      return out;
    }
    if (comps.size() < size_t(cols * rows)) fail("too few components in matrix constructor", loc);
    for (int k = 0; k < cols * rows; ++k) out.regs.push_back(convert_scalar(comps[k], ScalarType::kFloat, p));
    return out;
  }
  uint32_t n_out = rt.slot_count();
  if (comps.size() == 1 && args[0].type.is_scalar()) {
    Reg c = convert_scalar(comps[0], st, p);
    out.regs.assign(n_out, c);
    return out;
  }
  if (comps.size() < n_out) fail("too few components in constructor", loc);
  for (uint32_t k = 0; k < n_out; ++k) out.regs.push_back(convert_scalar(comps[k], st, p));
  return out;
}

Value Lowerer::selection_value(glslang::TIntermSelection* n) {
  const glslang::TSourceLoc& loc = n->getLoc();
  if (auto* c = n->getCondition()->getAsConstantUnion()) {
    TIntermTyped* taken = (c->getConstArray()[0].getBConst() ? n->getTrueBlock() : n->getFalseBlock())->getAsTyped();
    if (taken) return rvalue(taken);
  }
  Value cond = rvalue(n->getCondition());
  set_loc(loc);
  TIntermTyped* t = n->getTrueBlock()->getAsTyped();
  TIntermTyped* f = n->getFalseBlock()->getAsTyped();
  if (!t || !f) unsupported("?: with a non-expression arm", loc);
  ir::Type rt = convert_type(n->getType(), loc);
  if (!has_side_effects(t) && !has_side_effects(f)) {
    Value a = rvalue(t);
    Value bv = rvalue(f);
    set_loc(loc);
    Value out = make_value(rt, max_precision(a.precision, bv.precision));
    for (size_t k = 0; k < a.regs.size(); ++k)
      out.regs.push_back(emit(Op::kSelect, m_.regs[a.regs[k]].type, out.precision, cond.regs[0], a.regs[k], bv.regs[k]));
    return out;
  }
  Reg first = builder_.new_regs(rt, precision_of(n), ir::RegClass::kVariable);
  check_limits(loc);
  LValue lv;
  lv.type = rt;
  for (uint32_t k = 0; k < rt.slot_count(); ++k) {
    Slot s;
    s.reg = first + k;
    lv.slots.push_back(s);
  }
  ir::IfStmt s;
  s.loc = builder_.loc();
  s.cond = cond.regs[0];
  builder_.push_block(&s.then_block);
  store(lv, rvalue(t));
  builder_.pop_block();
  builder_.push_block(&s.else_block);
  store(lv, rvalue(f));
  builder_.pop_block();
  builder_.append(ir::Stmt{std::move(s)});
  return load(lv);
}

}  // namespace fragcheck::frontend
