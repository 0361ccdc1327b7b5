// Built-in functions of GLSL ES 1.00 §8.1-8.8 and GLSL ES 3.00 §8.1-8.9 (and the few desktop
// ones fragcheck accepts). Primitives map to one IR op per component; the rest are lowered to
// primitives by the defining equations of the spec (the same expansions dEQP's precision
// tests assume, SPEC-NOTES A3). builtin() evaluates the arguments and hands the call to one
// function per family of the spec's chapter 8; texture lookups are lower_texture.cpp's.
#include <glslang/MachineIndependent/localintermediate.h>

#include <cmath>
#include <numbers>

#include "frontend/lower.h"

namespace fragcheck::frontend {

using glslang::TIntermTyped;
using glslang::TOperator;
using ir::Op;
using ir::Reg;
using ir::ScalarType;

namespace {

/// The GLSL name of the built-ins whose arguments or ops are checked for undefined results
/// (ir/passes/ub_checks.cpp names the finding after it); nullptr for the others.
const char* checked_builtin_name(TOperator op) {
  switch (op) {
    case glslang::EOpPow: return "pow";
    case glslang::EOpLog: return "log";
    case glslang::EOpLog2: return "log2";
    case glslang::EOpSqrt: return "sqrt";
    case glslang::EOpInverseSqrt: return "inversesqrt";
    case glslang::EOpNormalize: return "normalize";
    case glslang::EOpAsin: return "asin";
    case glslang::EOpAcos: return "acos";
    case glslang::EOpAtan: return "atan";
    case glslang::EOpMod: return "mod";
    case glslang::EOpSmoothStep: return "smoothstep";
    case glslang::EOpClamp: return "clamp";
    case glslang::EOpExp: return "exp";  // these four for overflow
    case glslang::EOpExp2: return "exp2";
    case glslang::EOpSinh: return "sinh";
    case glslang::EOpCosh: return "cosh";
    default: return nullptr;
  }
}

Reg comp(const Value& v, size_t k) { return v.regs.size() == 1 ? v.regs[0] : v.regs.at(k); }

// What the families emit with: float ops at the call's precision, constants, and the
// component-wise forms most built-ins are.
struct Ctx {
  Lowerer& L;
  BuiltinCall& call;
  Reg e(Op op, Reg a, Reg b = ir::kNoReg, Reg c = ir::kNoReg) {
    return L.emit(op, ScalarType::kFloat, call.precision, a, b, c);
  }
  Reg f(float v) { return L.fconst(v); }
  Reg dot(const std::vector<Reg>& a, const std::vector<Reg>& b) {
    Reg acc = e(Op::kFMul, a[0], b[0]);
    for (size_t k = 1; k < a.size(); ++k) acc = e(Op::kFAdd, acc, e(Op::kFMul, a[k], b[k]));
    return acc;
  }
  // One `o` per result component, on the matching components of the first argument (a scalar
  // argument serves every component).
  void map1(Op o) {
    const ir::Type& rt = call.result.type;
    for (uint32_t k = 0; k < rt.slot_count(); ++k)
      call.result.regs.push_back(L.emit(o, rt.slot_scalar(k), call.precision, comp(call.args[0], k)));
  }
  // The same on the first two arguments.
  void map2(Op o) {
    const ir::Type& rt = call.result.type;
    for (uint32_t k = 0; k < rt.slot_count(); ++k)
      call.result.regs.push_back(
          L.emit(o, rt.slot_scalar(k), call.precision, comp(call.args[0], k), comp(call.args[1], k)));
  }
};

// Determinant of the n x n matrix m[c][r] given as a column-major register list.
Reg determinant(Ctx& c, const std::vector<Reg>& m, int n) {
  auto at = [&](int col, int row) { return m[col * n + row]; };
  if (n == 1) return m[0];
  if (n == 2) return c.e(Op::kFSub, c.e(Op::kFMul, at(0, 0), at(1, 1)), c.e(Op::kFMul, at(1, 0), at(0, 1)));
  Reg acc = ir::kNoReg;
  for (int col = 0; col < n; ++col) {  // expand along row 0
    std::vector<Reg> minor;
    for (int cc = 0; cc < n; ++cc) {
      if (cc == col) continue;
      for (int r = 1; r < n; ++r) minor.push_back(at(cc, r));
    }
    Reg term = c.e(Op::kFMul, at(col, 0), determinant(c, minor, n - 1));
    if (acc == ir::kNoReg) acc = term;
    else acc = c.e(col % 2 ? Op::kFSub : Op::kFAdd, acc, term);
  }
  return acc;
}

}  // namespace

bool Lowerer::builtin(TOperator op, TIntermTyped* node, const std::vector<TIntermTyped*>& args,
                      Value* out) {
  const glslang::TSourceLoc& loc = node->getLoc();
  ir::Type rt = convert_type(node->getType(), loc);

  switch (op) {  // calls that do not take their arguments as values
    case glslang::EOpTexture:
    case glslang::EOpTextureProj:
    case glslang::EOpTextureLod:
    case glslang::EOpTextureProjLod:
    case glslang::EOpTextureOffset:
    case glslang::EOpTextureProjOffset:
    case glslang::EOpTextureLodOffset:
    case glslang::EOpTextureProjLodOffset:
    case glslang::EOpTextureGrad:
    case glslang::EOpTextureGradOffset:
    case glslang::EOpTextureProjGrad:
    case glslang::EOpTextureProjGradOffset:
    case glslang::EOpTextureFetch:
    case glslang::EOpTextureFetchOffset:
    case glslang::EOpTextureQuerySize:
      *out = texture(op, node, args);
      return true;
    case glslang::EOpModf:
      *out = builtin_modf(args, loc);
      return true;
    case glslang::EOpFtransform:
      *out = builtin_ftransform(loc);
      return true;
    default: break;
  }

  // The arguments are lowered before the op is known to be a built-in at all, so an argument
  // the frontend cannot handle is the error reported, not the op it feeds.
  BuiltinCall call;
  call.op = op;
  call.loc = loc;
  for (TIntermTyped* t : args) call.args.push_back(rvalue(t));
  set_loc(loc);
  if (const char* name = checked_builtin_name(op)) {
    call.origin = record_origin(loc, true, name);
    builder_.set_origin(call.origin);
  }
  call.precision = precision_of(node);
  for (const Value& v : call.args) call.precision = std::max(call.precision, v.precision);
  call.result = make_value(rt, call.precision);
  if (!call.args.empty()) call.scalar = m_.regs[call.args[0].regs[0]].type;

  // Each family returns false, having emitted nothing, for an op that is not its own.
  if (!builtin_angle(call) && !builtin_exponential(call) && !builtin_common(call) &&
      !builtin_packing(call) && !builtin_geometric(call) && !builtin_matrix(call) &&
      !builtin_vector_relational(call) && !builtin_derivative(call) && !builtin_noise(call))
    return false;
  *out = std::move(call.result);
  return true;
}

bool Lowerer::builtin_angle(BuiltinCall& call) {
  Ctx c{*this, call};
  const std::vector<Value>& a = call.args;
  std::vector<Reg>& r = call.result.regs;
  uint32_t n = call.result.type.slot_count();
  switch (call.op) {
    case glslang::EOpRadians:
      for (uint32_t k = 0; k < n; ++k) r.push_back(c.e(Op::kFMul, c.f(float(std::numbers::pi / 180.0)), a[0].regs[k]));
      break;
    case glslang::EOpDegrees:
      for (uint32_t k = 0; k < n; ++k) r.push_back(c.e(Op::kFMul, c.f(float(180.0 / std::numbers::pi)), a[0].regs[k]));
      break;
    case glslang::EOpSin: c.map1(Op::kFSin); break;
    case glslang::EOpCos: c.map1(Op::kFCos); break;
    case glslang::EOpTan: c.map1(Op::kFTan); break;
    case glslang::EOpAsin: c.map1(Op::kFAsin); break;
    case glslang::EOpAcos: c.map1(Op::kFAcos); break;
    case glslang::EOpAtan:
      if (a.size() == 2) c.map2(Op::kFAtan2);
      else c.map1(Op::kFAtan);
      break;
    case glslang::EOpSinh: c.map1(Op::kFSinh); break;
    case glslang::EOpCosh: c.map1(Op::kFCosh); break;
    case glslang::EOpTanh: c.map1(Op::kFTanh); break;
    case glslang::EOpAsinh: c.map1(Op::kFAsinh); break;
    case glslang::EOpAcosh: c.map1(Op::kFAcosh); break;
    case glslang::EOpAtanh: c.map1(Op::kFAtanh); break;
    default: return false;
  }
  return true;
}

bool Lowerer::builtin_exponential(BuiltinCall& call) {
  Ctx c{*this, call};
  switch (call.op) {
    case glslang::EOpPow: c.map2(Op::kFPow); break;
    case glslang::EOpExp: c.map1(Op::kFExp); break;
    case glslang::EOpLog: c.map1(Op::kFLog); break;
    case glslang::EOpExp2: c.map1(Op::kFExp2); break;
    case glslang::EOpLog2: c.map1(Op::kFLog2); break;
    case glslang::EOpSqrt: c.map1(Op::kFSqrt); break;
    case glslang::EOpInverseSqrt: c.map1(Op::kFInvSqrt); break;
    default: return false;
  }
  return true;
}

bool Lowerer::builtin_common(BuiltinCall& call) {
  Ctx c{*this, call};
  const std::vector<Value>& a = call.args;
  std::vector<Reg>& r = call.result.regs;
  const ir::Type& rt = call.result.type;
  uint32_t n = rt.slot_count();
  ir::Precision p = call.precision;
  ScalarType st = call.scalar;
  bool is_float = st == ScalarType::kFloat, is_int = st == ScalarType::kInt;
  switch (call.op) {
    case glslang::EOpAbs: c.map1(is_float ? Op::kFAbs : Op::kSAbs); break;
    case glslang::EOpSign: c.map1(is_float ? Op::kFSign : Op::kSSign); break;
    case glslang::EOpFloor: c.map1(Op::kFFloor); break;
    case glslang::EOpCeil: c.map1(Op::kFCeil); break;
    case glslang::EOpFract: c.map1(Op::kFFract); break;
    case glslang::EOpTrunc: c.map1(Op::kFTrunc); break;
    case glslang::EOpRound: c.map1(Op::kFRound); break;
    case glslang::EOpRoundEven: c.map1(Op::kFRoundEven); break;
    case glslang::EOpIsNan: c.map1(Op::kFIsNan); break;
    case glslang::EOpIsInf: c.map1(Op::kFIsInf); break;
    case glslang::EOpFloatBitsToInt:
    case glslang::EOpFloatBitsToUint: c.map1(Op::kFBits); break;
    case glslang::EOpIntBitsToFloat:
    case glslang::EOpUintBitsToFloat: c.map1(Op::kBitsF); break;
    case glslang::EOpMod:
      if (is_float) {
        for (uint32_t k = 0; k < n; ++k) {
          Reg x = comp(a[0], k), y = comp(a[1], k);
          r.push_back(c.e(Op::kFSub, x, c.e(Op::kFMul, y, c.e(Op::kFFloor, c.e(Op::kFDiv, x, y)))));
        }
      } else {
        c.map2(is_int ? Op::kSMod : Op::kUMod);
      }
      break;
    case glslang::EOpMin: c.map2(is_float ? Op::kFMin : is_int ? Op::kSMin : Op::kUMin); break;
    case glslang::EOpMax: c.map2(is_float ? Op::kFMax : is_int ? Op::kSMax : Op::kUMax); break;
    case glslang::EOpClamp: {
      Op mx = is_float ? Op::kFMax : is_int ? Op::kSMax : Op::kUMax;
      Op mn = is_float ? Op::kFMin : is_int ? Op::kSMin : Op::kUMin;
      Op lt = is_float ? Op::kFLt : is_int ? Op::kSLt : Op::kULt;
      for (uint32_t k = 0; k < n; ++k) {
        // GLSL: undefined when minVal > maxVal
        check_call(emit(lt, ScalarType::kBool, ir::Precision::kNone, comp(a[2], k), comp(a[1], k)),
                   "clamp(x, minVal, maxVal) with minVal > maxVal", call.origin, call.loc);
        r.push_back(emit(mn, st, p, emit(mx, st, p, comp(a[0], k), comp(a[1], k)), comp(a[2], k)));
      }
      break;
    }
    case glslang::EOpMix: {
      bool bool_select = m_.regs[a[2].regs[0]].type == ScalarType::kBool;
      for (uint32_t k = 0; k < n; ++k) {
        Reg x = comp(a[0], k), y = comp(a[1], k), t = comp(a[2], k);
        if (bool_select) {
          r.push_back(emit(Op::kSelect, rt.slot_scalar(k), p, t, y, x));
        } else {  // x * (1 - a) + y * a
          r.push_back(c.e(Op::kFAdd, c.e(Op::kFMul, x, c.e(Op::kFSub, c.f(1.0f), t)), c.e(Op::kFMul, y, t)));
        }
      }
      break;
    }
    case glslang::EOpStep:
      for (uint32_t k = 0; k < n; ++k) {
        Reg lt = emit(Op::kFLt, ScalarType::kBool, p, comp(a[1], k), comp(a[0], k));
        r.push_back(c.e(Op::kSelect, lt, c.f(0.0f), c.f(1.0f)));
      }
      break;
    case glslang::EOpSmoothStep:
      for (uint32_t k = 0; k < n; ++k) {
        Reg e0 = comp(a[0], k), e1 = comp(a[1], k), x = comp(a[2], k);
        // GLSL: undefined when edge0 >= edge1
        check_call(emit(Op::kFGe, ScalarType::kBool, ir::Precision::kNone, e0, e1),
                   "smoothstep(edge0, edge1, x) with edge0 >= edge1", call.origin, call.loc);
        Reg t = c.e(Op::kFDiv, c.e(Op::kFSub, x, e0), c.e(Op::kFSub, e1, e0));
        t = c.e(Op::kFMin, c.e(Op::kFMax, t, c.f(0.0f)), c.f(1.0f));
        r.push_back(c.e(Op::kFMul, c.e(Op::kFMul, t, t), c.e(Op::kFSub, c.f(3.0f), c.e(Op::kFMul, c.f(2.0f), t))));
      }
      break;
    default: return false;
  }
  return true;
}

Value Lowerer::builtin_modf(const std::vector<TIntermTyped*>& args, const glslang::TSourceLoc& loc) {
  Value x = rvalue(args[0]);
  LValue ip = lvalue(args[1]);
  set_loc(loc);
  Value whole = make_value(x.type, x.precision), frac = make_value(x.type, x.precision);
  for (Reg r : x.regs) {
    Reg t = emit(Op::kFTrunc, ScalarType::kFloat, x.precision, r);
    whole.regs.push_back(t);
    frac.regs.push_back(emit(Op::kFSub, ScalarType::kFloat, x.precision, r, t));
  }
  store(ip, whole);
  return frac;
}

bool Lowerer::builtin_packing(BuiltinCall& call) {
  Ctx c{*this, call};
  const std::vector<Value>& a = call.args;
  std::vector<Reg>& r = call.result.regs;
  ir::Precision p = call.precision;
  switch (call.op) {
    case glslang::EOpPackSnorm2x16:
    case glslang::EOpPackUnorm2x16: {
      bool snorm = call.op == glslang::EOpPackSnorm2x16;
      Reg halves[2];
      for (int k = 0; k < 2; ++k) {
        Reg x = c.e(Op::kFMin, c.e(Op::kFMax, a[0].regs[k], c.f(snorm ? -1.0f : 0.0f)), c.f(1.0f));
        Reg v = c.e(Op::kFRound, c.e(Op::kFMul, x, c.f(snorm ? 32767.0f : 65535.0f)));
        Reg bits = snorm ? emit(Op::kBitcast, ScalarType::kUint, p, emit(Op::kF2S, ScalarType::kInt, p, v))
                         : emit(Op::kF2U, ScalarType::kUint, p, v);
        halves[k] = emit(Op::kBitAnd, ScalarType::kUint, p, bits, builder_.const_uint(0xffffu));
      }
      r.push_back(emit(Op::kBitOr, ScalarType::kUint, p, halves[0],
                       emit(Op::kShl, ScalarType::kUint, p, halves[1], builder_.const_uint(16))));
      break;
    }
    case glslang::EOpUnpackSnorm2x16: {
      Reg w = emit(Op::kBitcast, ScalarType::kInt, p, a[0].regs[0]);
      Reg lo = emit(Op::kSShr, ScalarType::kInt, p, emit(Op::kShl, ScalarType::kInt, p, w, builder_.const_uint(16)), builder_.const_uint(16));
      Reg hi = emit(Op::kSShr, ScalarType::kInt, p, w, builder_.const_uint(16));
      for (Reg h : {lo, hi}) {
        Reg f = c.e(Op::kFDiv, emit(Op::kS2F, ScalarType::kFloat, p, h), c.f(32767.0f));
        r.push_back(c.e(Op::kFMin, c.e(Op::kFMax, f, c.f(-1.0f)), c.f(1.0f)));
      }
      break;
    }
    case glslang::EOpUnpackUnorm2x16: {
      Reg w = a[0].regs[0];
      Reg lo = emit(Op::kBitAnd, ScalarType::kUint, p, w, builder_.const_uint(0xffffu));
      Reg hi = emit(Op::kUShr, ScalarType::kUint, p, w, builder_.const_uint(16));
      for (Reg h : {lo, hi}) r.push_back(c.e(Op::kFDiv, emit(Op::kU2F, ScalarType::kFloat, p, h), c.f(65535.0f)));
      break;
    }
    case glslang::EOpPackHalf2x16: {
      Reg lo = emit(Op::kF2Half, ScalarType::kUint, p, a[0].regs[0]);
      Reg hi = emit(Op::kF2Half, ScalarType::kUint, p, a[0].regs[1]);
      r.push_back(emit(Op::kBitOr, ScalarType::kUint, p, lo, emit(Op::kShl, ScalarType::kUint, p, hi, builder_.const_uint(16))));
      break;
    }
    case glslang::EOpUnpackHalf2x16: {
      Reg w = a[0].regs[0];
      r.push_back(emit(Op::kHalf2F, ScalarType::kFloat, p, w));
      r.push_back(emit(Op::kHalf2F, ScalarType::kFloat, p, emit(Op::kUShr, ScalarType::kUint, p, w, builder_.const_uint(16))));
      break;
    }
    default: return false;
  }
  return true;
}

bool Lowerer::builtin_geometric(BuiltinCall& call) {
  Ctx c{*this, call};
  const std::vector<Value>& a = call.args;
  std::vector<Reg>& r = call.result.regs;
  ir::Precision p = call.precision;
  switch (call.op) {
    case glslang::EOpLength:
      if (a[0].regs.size() == 1) r.push_back(c.e(Op::kFAbs, a[0].regs[0]));
      else r.push_back(c.e(Op::kFSqrt, c.dot(a[0].regs, a[0].regs)));
      break;
    case glslang::EOpDistance: {
      std::vector<Reg> d;
      for (size_t k = 0; k < a[0].regs.size(); ++k) d.push_back(c.e(Op::kFSub, a[0].regs[k], a[1].regs[k]));
      if (d.size() == 1) r.push_back(c.e(Op::kFAbs, d[0]));
      else r.push_back(c.e(Op::kFSqrt, c.dot(d, d)));
      break;
    }
    case glslang::EOpDot:
      r.push_back(c.dot(a[0].regs, a[1].regs));
      break;
    case glslang::EOpCross: {
      const auto& x = a[0].regs;
      const auto& y = a[1].regs;
      for (int k = 0; k < 3; ++k) {
        int i = (k + 1) % 3, j = (k + 2) % 3;
        r.push_back(c.e(Op::kFSub, c.e(Op::kFMul, x[i], y[j]), c.e(Op::kFMul, y[i], x[j])));
      }
      break;
    }
    case glslang::EOpNormalize: {
      Reg inv = c.e(Op::kFInvSqrt, c.dot(a[0].regs, a[0].regs));
      for (Reg x : a[0].regs) r.push_back(c.e(Op::kFMul, x, inv));
      break;
    }
    case glslang::EOpFaceForward: {  // dot(Nref, I) < 0 ? N : -N
      Reg neg = emit(Op::kFLt, ScalarType::kBool, p, c.dot(a[2].regs, a[1].regs), c.f(0.0f));
      for (Reg x : a[0].regs) r.push_back(c.e(Op::kSelect, neg, x, c.e(Op::kFNeg, x)));
      break;
    }
    case glslang::EOpReflect: {  // I - 2 dot(N, I) N
      Reg d2 = c.e(Op::kFMul, c.dot(a[1].regs, a[0].regs), c.f(2.0f));
      for (size_t k = 0; k < a[0].regs.size(); ++k)
        r.push_back(c.e(Op::kFSub, a[0].regs[k], c.e(Op::kFMul, a[1].regs[k], d2)));
      break;
    }
    case glslang::EOpRefract: {
      Reg eta = a[2].regs[0];
      Reg d = c.dot(a[1].regs, a[0].regs);
      Reg k = c.e(Op::kFSub, c.f(1.0f), c.e(Op::kFMul, c.e(Op::kFMul, eta, eta), c.e(Op::kFSub, c.f(1.0f), c.e(Op::kFMul, d, d))));
      Reg neg = emit(Op::kFLt, ScalarType::kBool, p, k, c.f(0.0f));
      Reg s = c.e(Op::kFAdd, c.e(Op::kFMul, eta, d), c.e(Op::kFSqrt, c.e(Op::kFMax, k, c.f(0.0f))));
      for (size_t i = 0; i < a[0].regs.size(); ++i) {
        Reg v = c.e(Op::kFSub, c.e(Op::kFMul, eta, a[0].regs[i]), c.e(Op::kFMul, s, a[1].regs[i]));
        r.push_back(c.e(Op::kSelect, neg, c.f(0.0f), v));
      }
      break;
    }
    default: return false;
  }
  return true;
}

Value Lowerer::builtin_ftransform(const glslang::TSourceLoc& loc) {
  // gl_ModelViewProjectionMatrix * gl_Vertex, through the same interface variables the
  // shader would use if it spelled them out.
  auto find = [&](std::vector<ir::InterfaceVar>& list, const std::string& name,
                  const ir::Type& t, ir::RegClass cls) {
    for (auto& v : list)
      if (v.name == name) {
        v.static_use = true;
        return v.first;
      }
    ir::InterfaceVar iv;
    iv.name = name;
    iv.type = t;
    iv.precision = ir::Precision::kHigh;
    iv.first = builder_.new_variable(name, t, ir::Precision::kHigh, cls);
    iv.static_use = true;
    list.push_back(iv);
    return iv.first;
  };
  Reg mvp = find(m_.uniforms, "gl_ModelViewProjectionMatrix", ir::Type::matrix_of(4, 4), ir::RegClass::kUniform);
  Reg vtx = find(m_.inputs, "gl_Vertex", ir::Type::vector_of(ScalarType::kFloat, 4), ir::RegClass::kInput);
  Value m = make_value(ir::Type::matrix_of(4, 4), ir::Precision::kHigh), v = make_value(ir::Type::vector_of(ScalarType::kFloat, 4), ir::Precision::kHigh);
  for (Reg k = 0; k < 16; ++k) m.regs.push_back(mvp + k);
  for (Reg k = 0; k < 4; ++k) v.regs.push_back(vtx + k);
  return arith(glslang::EOpMatrixTimesVector, v.type, m, v, loc);
}

bool Lowerer::builtin_matrix(BuiltinCall& call) {
  Ctx c{*this, call};
  const std::vector<Value>& a = call.args;
  std::vector<Reg>& r = call.result.regs;
  switch (call.op) {
    case glslang::EOpTranspose: {
      int cols = a[0].type.cols, rows = a[0].type.rows;
      for (int cc = 0; cc < rows; ++cc)
        for (int rr = 0; rr < cols; ++rr) r.push_back(a[0].regs[rr * rows + cc]);
      break;
    }
    case glslang::EOpDeterminant:
      r.push_back(determinant(c, a[0].regs, a[0].type.cols));
      break;
    case glslang::EOpMatrixInverse: {  // adjugate / determinant
      int dim = a[0].type.cols;
      const auto& m = a[0].regs;
      Reg inv_det = c.e(Op::kFDiv, c.f(1.0f), determinant(c, m, dim));
      r.assign(size_t(dim * dim), ir::kNoReg);
      for (int col = 0; col < dim; ++col)
        for (int row = 0; row < dim; ++row) {
          // cofactor of m[col][row] goes to inverse[row][col]
          std::vector<Reg> minor;
          for (int cc = 0; cc < dim; ++cc) {
            if (cc == col) continue;
            for (int rr = 0; rr < dim; ++rr)
              if (rr != row) minor.push_back(m[cc * dim + rr]);
          }
          Reg cof = dim == 1 ? c.f(1.0f) : determinant(c, minor, dim - 1);
          if ((col + row) % 2) cof = c.e(Op::kFNeg, cof);
          r[row * dim + col] = c.e(Op::kFMul, cof, inv_det);
        }
      break;
    }
    case glslang::EOpOuterProduct: {  // result[j][i] = c[i] * r[j]
      for (size_t j = 0; j < a[1].regs.size(); ++j)
        for (size_t i = 0; i < a[0].regs.size(); ++i) r.push_back(c.e(Op::kFMul, a[0].regs[i], a[1].regs[j]));
      break;
    }
    default: return false;
  }
  return true;
}

bool Lowerer::builtin_vector_relational(BuiltinCall& call) {
  if (call.op != glslang::EOpAny && call.op != glslang::EOpAll) return false;
  const std::vector<Reg>& x = call.args[0].regs;
  Reg acc = x[0];
  for (size_t k = 1; k < x.size(); ++k)
    acc = emit(call.op == glslang::EOpAny ? Op::kBOr : Op::kBAnd, ScalarType::kBool, ir::Precision::kNone, acc, x[k]);
  call.result.regs.push_back(acc);
  return true;
}

bool Lowerer::builtin_derivative(BuiltinCall& call) {
  Ctx c{*this, call};
  switch (call.op) {
    case glslang::EOpDPdx:
    case glslang::EOpDPdxFine:
    case glslang::EOpDPdxCoarse: c.map1(Op::kDFdx); break;
    case glslang::EOpDPdy:
    case glslang::EOpDPdyFine:
    case glslang::EOpDPdyCoarse: c.map1(Op::kDFdy); break;
    case glslang::EOpFwidth:
    case glslang::EOpFwidthFine:
    case glslang::EOpFwidthCoarse: {
      const std::vector<Reg>& x = call.args[0].regs;
      for (uint32_t k = 0; k < call.result.type.slot_count(); ++k)
        call.result.regs.push_back(c.e(Op::kFAdd, c.e(Op::kFAbs, c.e(Op::kDFdx, x[k])), c.e(Op::kFAbs, c.e(Op::kDFdy, x[k]))));
      break;
    }
    default: return false;
  }
  return true;
}

bool Lowerer::builtin_noise(BuiltinCall& call) {
  if (call.op != glslang::EOpNoise) return false;
  for (uint32_t k = 0; k < call.result.type.slot_count(); ++k) call.result.regs.push_back(fconst(0.0f));
  return true;
}

}  // namespace fragcheck::frontend
