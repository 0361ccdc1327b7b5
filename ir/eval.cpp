#include "ir/eval.h"

#include <bit>
#include <cmath>

#include "ir/semantics.h"

namespace fragcheck::ir {

bool is_pure_scalar_op(Op op) {
  switch (op) {
    case Op::kLoadIdx:
    case Op::kStoreIdx:
    case Op::kSample:
    case Op::kDFdx:
    case Op::kDFdy: return false;
    default: return true;
  }
}

bool eval_scalar_op(Op op, ScalarType operand_type, const uint32_t* a, uint32_t* out) {
  auto F = [&](int k) { return std::bit_cast<float>(a[k]); };
  auto I = [&](int k) { return int32_t(a[k]); };
  auto U = [&](int k) { return a[k]; };
  auto setf = [&](float v) { *out = std::bit_cast<uint32_t>(v); };
  auto setb = [&](bool v) { *out = v ? 1u : 0u; };
  switch (op) {
    case Op::kMov:
    case Op::kBitcast: *out = a[0]; return true;
    case Op::kSelect: *out = a[0] ? a[1] : a[2]; return true;
    case Op::kFAdd: setf(F(0) + F(1)); return true;
    case Op::kFSub: setf(F(0) - F(1)); return true;
    case Op::kFMul: setf(F(0) * F(1)); return true;
    case Op::kFDiv: setf(F(0) / F(1)); return true;
    case Op::kFNeg: setf(-F(0)); return true;
    case Op::kFAbs: setf(std::fabs(F(0))); return true;
    case Op::kFSign: setf(sem::f_sign(F(0))); return true;
    case Op::kFFloor: setf(std::floor(F(0))); return true;
    case Op::kFCeil: setf(std::ceil(F(0))); return true;
    case Op::kFFract: setf(sem::f_fract(F(0))); return true;
    case Op::kFTrunc: setf(std::trunc(F(0))); return true;
    case Op::kFRound: setf(sem::f_round(F(0))); return true;
    case Op::kFRoundEven: setf(sem::f_round_even(F(0))); return true;
    case Op::kFMin: setf(sem::f_min(F(0), F(1))); return true;
    case Op::kFMax: setf(sem::f_max(F(0), F(1))); return true;
    case Op::kFSqrt: setf(std::sqrt(F(0))); return true;
    case Op::kFInvSqrt: setf(sem::f_invsqrt(F(0))); return true;
    case Op::kFExp: setf(std::exp(F(0))); return true;
    case Op::kFExp2: setf(std::exp2(F(0))); return true;
    case Op::kFLog: setf(std::log(F(0))); return true;
    case Op::kFLog2: setf(std::log2(F(0))); return true;
    case Op::kFPow: setf(std::pow(F(0), F(1))); return true;
    case Op::kFSin: setf(std::sin(F(0))); return true;
    case Op::kFCos: setf(std::cos(F(0))); return true;
    case Op::kFTan: setf(std::tan(F(0))); return true;
    case Op::kFAsin: setf(std::asin(F(0))); return true;
    case Op::kFAcos: setf(std::acos(F(0))); return true;
    case Op::kFAtan: setf(std::atan(F(0))); return true;
    case Op::kFAtan2: setf(std::atan2(F(0), F(1))); return true;
    case Op::kFSinh: setf(std::sinh(F(0))); return true;
    case Op::kFCosh: setf(std::cosh(F(0))); return true;
    case Op::kFTanh: setf(std::tanh(F(0))); return true;
    case Op::kFAsinh: setf(std::asinh(F(0))); return true;
    case Op::kFAcosh: setf(std::acosh(F(0))); return true;
    case Op::kFAtanh: setf(std::atanh(F(0))); return true;
    case Op::kFIsNan: setb(std::isnan(F(0))); return true;
    case Op::kFIsInf: setb(std::isinf(F(0))); return true;
    case Op::kFLt: setb(F(0) < F(1)); return true;
    case Op::kFLe: setb(F(0) <= F(1)); return true;
    case Op::kFGt: setb(F(0) > F(1)); return true;
    case Op::kFGe: setb(F(0) >= F(1)); return true;
    case Op::kFEq: setb(F(0) == F(1)); return true;
    case Op::kFNe: setb(F(0) != F(1)); return true;
    case Op::kIAdd: *out = sem::i_add(U(0), U(1)); return true;
    case Op::kISub: *out = sem::i_sub(U(0), U(1)); return true;
    case Op::kIMul: *out = sem::i_mul(U(0), U(1)); return true;
    case Op::kINeg: *out = 0u - U(0); return true;
    case Op::kSDiv: *out = uint32_t(sem::s_div(I(0), I(1))); return true;
    case Op::kSMod: *out = uint32_t(sem::s_mod(I(0), I(1))); return true;
    case Op::kUDiv: *out = sem::u_div(U(0), U(1)); return true;
    case Op::kUMod: *out = sem::u_mod(U(0), U(1)); return true;
    case Op::kSMin: *out = uint32_t(I(1) < I(0) ? I(1) : I(0)); return true;
    case Op::kSMax: *out = uint32_t(I(0) < I(1) ? I(1) : I(0)); return true;
    case Op::kUMin: *out = U(1) < U(0) ? U(1) : U(0); return true;
    case Op::kUMax: *out = U(0) < U(1) ? U(1) : U(0); return true;
    case Op::kSAbs: *out = uint32_t(sem::s_abs(I(0))); return true;
    case Op::kSSign: *out = uint32_t(sem::s_sign(I(0))); return true;
    case Op::kShl: *out = sem::shl(U(0), U(1)); return true;
    case Op::kSShr: *out = uint32_t(sem::s_shr(I(0), U(1))); return true;
    case Op::kUShr: *out = sem::u_shr(U(0), U(1)); return true;
    case Op::kBitAnd: *out = U(0) & U(1); return true;
    case Op::kBitOr: *out = U(0) | U(1); return true;
    case Op::kBitXor: *out = U(0) ^ U(1); return true;
    case Op::kBitNot: *out = ~U(0); return true;
    case Op::kSLt: setb(I(0) < I(1)); return true;
    case Op::kSLe: setb(I(0) <= I(1)); return true;
    case Op::kSGt: setb(I(0) > I(1)); return true;
    case Op::kSGe: setb(I(0) >= I(1)); return true;
    case Op::kULt: setb(U(0) < U(1)); return true;
    case Op::kULe: setb(U(0) <= U(1)); return true;
    case Op::kUGt: setb(U(0) > U(1)); return true;
    case Op::kUGe: setb(U(0) >= U(1)); return true;
    case Op::kIEq: setb(U(0) == U(1)); return true;
    case Op::kINe: setb(U(0) != U(1)); return true;
    case Op::kBAnd: setb(a[0] && a[1]); return true;
    case Op::kBOr: setb(a[0] || a[1]); return true;
    case Op::kBXor: setb((a[0] != 0) != (a[1] != 0)); return true;
    case Op::kBNot: setb(!a[0]); return true;
    case Op::kBEq: setb((a[0] != 0) == (a[1] != 0)); return true;
    case Op::kF2S: *out = uint32_t(sem::f2s(F(0))); return true;
    case Op::kF2U: *out = sem::f2u(F(0)); return true;
    case Op::kS2F: setf(float(I(0))); return true;
    case Op::kU2F: setf(float(U(0))); return true;
    case Op::kB2F: setf(a[0] ? 1.0f : 0.0f); return true;
    case Op::kB2N: *out = a[0] ? 1u : 0u; return true;
    case Op::kF2B: setb(F(0) != 0.0f); return true;
    case Op::kN2B: setb(a[0] != 0); return true;
    case Op::kF2Half: *out = sem::f2half(F(0)); return true;
    case Op::kHalf2F: setf(sem::half2f(U(0) & 0xffffu)); return true;
    default: (void)operand_type; return false;
  }
}

}  // namespace fragcheck::ir
