// The scalar meaning of every IR op (ir/ops.def): one function per op, named after it, on
// the op's operand types. The constant folder (ir/eval.cpp), the interpreter (interp/exec.cpp),
// the batch kernels (codegen/runtime/fragcheck_lanes.h) and the emitted C++/GLM headers
// (codegen/header, which paste this file in) all call these functions, and tables generated
// from ops.def make a missing one a compile error, so no two evaluators can give an op two
// meanings. A precision policy is an IR pass (ir/passes/lower_precision.cpp) that inserts the
// rounding ops defined here; it never edits these functions.
//
// Every op is a template over the real type R: float for the fp32, fp16 and es-min policies,
// double for fp64, where every float register holds a binary64 value (docs/precision.md,
// "fp64"). One body serves both, so fp64 cannot give an op a second meaning either; ops
// without float operands ignore R, and are templates only so that the generated tables can
// name any op's instance alike: &sem::FAdd<double>, &sem::SDiv<double>.
//
// Integer ops are total: GLSL leaves x/0, INT_MIN/-1 and oversized shifts undefined, and an
// evaluator of untrusted shaders must not trap on them (docs/semantics.md).
//
// Emitted kernels and headers include this file, hence: nothing but <cstdint> (the host compiler
// builds a kernel three times faster without <cmath>), GCC/Clang builtins for libm (the very
// functions the std:: float overloads call: __builtin_sinf is sinf), and an include guard, since
// several emitted headers may share one translation unit.
#ifndef FRAGCHECK_IR_SEMANTICS_H
#define FRAGCHECK_IR_SEMANTICS_H

#include <cstdint>

// Every op function is always inlined: the emitted kernels are one large function each, past
// the size where GCC's -O2 inliner stops, and an out-of-line call per lane keeps the loop
// around it from vectorizing.
#ifndef FC_SEM_OP
#define FC_SEM_OP [[gnu::always_inline]] inline
#endif

namespace fragcheck::ir::sem {

inline constexpr int32_t kIntMin = -2147483647 - 1;
inline constexpr int32_t kIntMax = 2147483647;

/// A value the optimizer must not see through: GCC folds sinf, powf, ... of constants with MPFR
/// (correctly rounded), which can differ in the last bit from glibc's binary32 libm that runs
/// when the operand is only known at run time. Every libm op goes through it, so an emitted
/// header compiled with constant arguments computes the interpreter's bits.
template <class R>
inline R opaque(R x) {
  __asm__("" : "+m"(x));
  return x;
}

/// The register word of a policy: 32 bits, or 64 under fp64 (a binary64 value, or another
/// type's 32-bit value in the low half). Mov and Select move whole words.
template <class R>
struct WordOf {
  using type = uint32_t;
};
template <>
struct WordOf<double> {
  using type = uint64_t;
};
template <class R>
using word_t = typename WordOf<R>::type;
/// The inverse: the real type a register word holds.
template <class W>
struct RealOf {
  using type = float;
};
template <>
struct RealOf<uint64_t> {
  using type = double;
};

// The libm and IEEE functions at the real type: the binary32 functions for float, binary64
// (glibc's double libm) for double.
#define FC_SEM_REAL(fn)                                        \
  template <class R>                                           \
  FC_SEM_OP R real_##fn(R a) {                                 \
    if constexpr (sizeof(R) == 4) return __builtin_##fn##f(a); \
    else return __builtin_##fn(a);                             \
  }
FC_SEM_REAL(fabs)
FC_SEM_REAL(floor)
FC_SEM_REAL(ceil)
FC_SEM_REAL(trunc)
FC_SEM_REAL(round)
FC_SEM_REAL(nearbyint)
FC_SEM_REAL(sqrt)
#undef FC_SEM_REAL
// Ops that call libm, their operands made opaque (see opaque()).
#define FC_SEM_LIBM1(Name, fn)                                           \
  template <class R = float>                                             \
  FC_SEM_OP R Name(R a) {                                                \
    if constexpr (sizeof(R) == 4) return __builtin_##fn##f(opaque(a));   \
    else return __builtin_##fn(opaque(a));                               \
  }
#define FC_SEM_LIBM2(Name, fn)                                                     \
  template <class R = float>                                                       \
  FC_SEM_OP R Name(R a, R b) {                                                     \
    if constexpr (sizeof(R) == 4) return __builtin_##fn##f(opaque(a), opaque(b));  \
    else return __builtin_##fn(opaque(a), opaque(b));                              \
  }

/// binary32 -> binary16 bits, round to nearest even, overflow to infinity, NaN kept.
inline uint32_t f2half(float f) {
  uint32_t x = __builtin_bit_cast(uint32_t, f);
  uint32_t sign = (x >> 16) & 0x8000u;
  uint32_t exp = (x >> 23) & 0xffu;
  uint32_t man = x & 0x7fffffu;
  if (exp == 0xffu) return sign | 0x7c00u | (man ? 0x200u | (man >> 13) : 0u);
  int32_t e = int32_t(exp) - 127 + 15;
  if (e >= 31) return sign | 0x7c00u;
  if (e <= 0) {
    if (e < -10) return sign;  // rounds to zero
    man |= 0x800000u;
    uint32_t shift = uint32_t(14 - e);
    uint32_t half = man >> shift;
    uint32_t rem = man & ((1u << shift) - 1u);
    uint32_t mid = 1u << (shift - 1u);
    if (rem > mid || (rem == mid && (half & 1u))) ++half;
    return sign | half;
  }
  uint32_t half = sign | (uint32_t(e) << 10) | (man >> 13);
  uint32_t rem = man & 0x1fffu;
  if (rem > 0x1000u || (rem == 0x1000u && (half & 1u))) ++half;  // may carry into the exponent
  return half;
}

inline float half2f(uint32_t h) {
  uint32_t sign = (h & 0x8000u) << 16;
  uint32_t exp = (h >> 10) & 0x1fu;
  uint32_t man = h & 0x3ffu;
  uint32_t bits;
  if (exp == 0) {
    if (man == 0) {
      bits = sign;
    } else {  // subnormal half: normalize
      int e = -1;
      do {
        ++e;
        man <<= 1;
      } while ((man & 0x400u) == 0);
      bits = sign | (uint32_t(127 - 15 - e) << 23) | ((man & 0x3ffu) << 13);
    }
  } else if (exp == 31) {
    bits = sign | 0x7f800000u | (man << 13);
  } else {
    bits = sign | ((exp - 15 + 127) << 23) | (man << 13);
  }
  return __builtin_bit_cast(float, bits);
}

// ---- Data movement (words: any register word)
template <class R = float>
FC_SEM_OP word_t<R> Mov(word_t<R> a) { return a; }
template <class R = float>
FC_SEM_OP word_t<R> Select(bool c, word_t<R> a, word_t<R> b) { return c ? a : b; }
template <class R = float>
FC_SEM_OP uint32_t Bitcast(uint32_t a) { return a; }  // int <-> uint
/// floatBitsToInt/Uint: the binary32 encoding (of the value rounded to binary32 under fp64).
template <class R = float>
FC_SEM_OP uint32_t FBits(R a) { return __builtin_bit_cast(uint32_t, float(a)); }
/// intBitsToFloat/uintBitsToFloat: the binary32 value of the bits.
template <class R = float>
FC_SEM_OP R BitsF(uint32_t a) { return R(__builtin_bit_cast(float, a)); }

// ---- Float arithmetic at R, round to nearest even (the IEEE operation itself)
template <class R = float>
FC_SEM_OP R FAdd(R a, R b) { return a + b; }
template <class R = float>
FC_SEM_OP R FSub(R a, R b) { return a - b; }
template <class R = float>
FC_SEM_OP R FMul(R a, R b) { return a * b; }
template <class R = float>
FC_SEM_OP R FDiv(R a, R b) { return a / b; }
template <class R = float>
FC_SEM_OP R FNeg(R a) { return -a; }
template <class R = float>
FC_SEM_OP R FAbs(R a) { return real_fabs(a); }
template <class R = float>
FC_SEM_OP R FSign(R x) { return x > R(0) ? R(1) : (x < R(0) ? R(-1) : R(0) * x); }  // sign(±0) = ±0
template <class R = float>
FC_SEM_OP R FFloor(R a) { return real_floor(a); }
template <class R = float>
FC_SEM_OP R FCeil(R a) { return real_ceil(a); }
template <class R = float>
FC_SEM_OP R FFract(R x) { return x - real_floor(x); }  // GLSL: x - floor(x)
template <class R = float>
FC_SEM_OP R FTrunc(R a) { return real_trunc(a); }
template <class R = float>
FC_SEM_OP R FRound(R x) { return real_round(x); }  // halfway away from zero
template <class R = float>
FC_SEM_OP R FRoundEven(R x) { return real_nearbyint(x); }
// GLSL min/max are defined as y < x ? y : x and x < y ? y : x.
template <class R = float>
FC_SEM_OP R FMin(R x, R y) { return y < x ? y : x; }
template <class R = float>
FC_SEM_OP R FMax(R x, R y) { return x < y ? y : x; }
template <class R = float>
FC_SEM_OP R FSqrt(R a) { return real_sqrt(a); }
template <class R = float>
FC_SEM_OP R FInvSqrt(R x) { return R(1) / real_sqrt(x); }
FC_SEM_LIBM1(FExp, exp)
FC_SEM_LIBM1(FExp2, exp2)
FC_SEM_LIBM1(FLog, log)
FC_SEM_LIBM1(FLog2, log2)
FC_SEM_LIBM2(FPow, pow)
FC_SEM_LIBM1(FSin, sin)
FC_SEM_LIBM1(FCos, cos)
FC_SEM_LIBM1(FTan, tan)
FC_SEM_LIBM1(FAsin, asin)
FC_SEM_LIBM1(FAcos, acos)
FC_SEM_LIBM1(FAtan, atan)
FC_SEM_LIBM2(FAtan2, atan2)  // atan(y, x)
FC_SEM_LIBM1(FSinh, sinh)
FC_SEM_LIBM1(FCosh, cosh)
FC_SEM_LIBM1(FTanh, tanh)
FC_SEM_LIBM1(FAsinh, asinh)
FC_SEM_LIBM1(FAcosh, acosh)
FC_SEM_LIBM1(FAtanh, atanh)
template <class R = float>
FC_SEM_OP bool FIsNan(R a) { return __builtin_isnan(a); }
template <class R = float>
FC_SEM_OP bool FIsInf(R a) { return __builtin_isinf(a); }
template <class R = float>
FC_SEM_OP bool FLt(R a, R b) { return a < b; }
template <class R = float>
FC_SEM_OP bool FLe(R a, R b) { return a <= b; }
template <class R = float>
FC_SEM_OP bool FGt(R a, R b) { return a > b; }
template <class R = float>
FC_SEM_OP bool FGe(R a, R b) { return a >= b; }
template <class R = float>
FC_SEM_OP bool FEq(R a, R b) { return a == b; }
template <class R = float>
FC_SEM_OP bool FNe(R a, R b) { return a != b; }

// ---- Integers: two's complement words, wrapping ("n" ops serve int and uint alike)
template <class R = float>
FC_SEM_OP uint32_t IAdd(uint32_t a, uint32_t b) { return a + b; }
template <class R = float>
FC_SEM_OP uint32_t ISub(uint32_t a, uint32_t b) { return a - b; }
template <class R = float>
FC_SEM_OP uint32_t IMul(uint32_t a, uint32_t b) { return a * b; }
template <class R = float>
FC_SEM_OP uint32_t INeg(uint32_t a) { return 0u - a; }
template <class R = float>
FC_SEM_OP int32_t SDiv(int32_t a, int32_t b) {
  if (b == 0) return a < 0 ? 1 : -1;  // what most GPUs return; undefined in GLSL
  if (a == kIntMin && b == -1) return a;
  return a / b;
}
template <class R = float>
FC_SEM_OP int32_t SMod(int32_t a, int32_t b) {
  if (b == 0 || (a == kIntMin && b == -1)) return 0;
  return a % b;
}
template <class R = float>
FC_SEM_OP uint32_t UDiv(uint32_t a, uint32_t b) { return b == 0 ? 0xffffffffu : a / b; }
template <class R = float>
FC_SEM_OP uint32_t UMod(uint32_t a, uint32_t b) { return b == 0 ? a : a % b; }
template <class R = float>
FC_SEM_OP int32_t SMin(int32_t x, int32_t y) { return y < x ? y : x; }
template <class R = float>
FC_SEM_OP int32_t SMax(int32_t x, int32_t y) { return x < y ? y : x; }
template <class R = float>
FC_SEM_OP uint32_t UMin(uint32_t x, uint32_t y) { return y < x ? y : x; }
template <class R = float>
FC_SEM_OP uint32_t UMax(uint32_t x, uint32_t y) { return x < y ? y : x; }
template <class R = float>
FC_SEM_OP int32_t SAbs(int32_t a) { return a < 0 ? int32_t(0u - uint32_t(a)) : a; }
template <class R = float>
FC_SEM_OP int32_t SSign(int32_t a) { return a > 0 ? 1 : (a < 0 ? -1 : 0); }
template <class R = float>
FC_SEM_OP uint32_t Shl(uint32_t a, uint32_t n) { return a << (n & 31u); }  // shift count mod 32
template <class R = float>
FC_SEM_OP int32_t SShr(int32_t a, uint32_t n) { return a >> (n & 31u); }
template <class R = float>
FC_SEM_OP uint32_t UShr(uint32_t a, uint32_t n) { return a >> (n & 31u); }
template <class R = float>
FC_SEM_OP uint32_t BitAnd(uint32_t a, uint32_t b) { return a & b; }
template <class R = float>
FC_SEM_OP uint32_t BitOr(uint32_t a, uint32_t b) { return a | b; }
template <class R = float>
FC_SEM_OP uint32_t BitXor(uint32_t a, uint32_t b) { return a ^ b; }
template <class R = float>
FC_SEM_OP uint32_t BitNot(uint32_t a) { return ~a; }
template <class R = float>
FC_SEM_OP bool SLt(int32_t a, int32_t b) { return a < b; }
template <class R = float>
FC_SEM_OP bool SLe(int32_t a, int32_t b) { return a <= b; }
template <class R = float>
FC_SEM_OP bool SGt(int32_t a, int32_t b) { return a > b; }
template <class R = float>
FC_SEM_OP bool SGe(int32_t a, int32_t b) { return a >= b; }
template <class R = float>
FC_SEM_OP bool ULt(uint32_t a, uint32_t b) { return a < b; }
template <class R = float>
FC_SEM_OP bool ULe(uint32_t a, uint32_t b) { return a <= b; }
template <class R = float>
FC_SEM_OP bool UGt(uint32_t a, uint32_t b) { return a > b; }
template <class R = float>
FC_SEM_OP bool UGe(uint32_t a, uint32_t b) { return a >= b; }
template <class R = float>
FC_SEM_OP bool IEq(uint32_t a, uint32_t b) { return a == b; }
template <class R = float>
FC_SEM_OP bool INe(uint32_t a, uint32_t b) { return a != b; }

// ---- Booleans
template <class R = float>
FC_SEM_OP bool BAnd(bool a, bool b) { return a && b; }
template <class R = float>
FC_SEM_OP bool BOr(bool a, bool b) { return a || b; }
template <class R = float>
FC_SEM_OP bool BXor(bool a, bool b) { return a != b; }
template <class R = float>
FC_SEM_OP bool BNot(bool a) { return !a; }
template <class R = float>
FC_SEM_OP bool BEq(bool a, bool b) { return a == b; }

// ---- Conversions
// Float to integer: truncate toward zero, saturate at the type's range, NaN gives 0.
template <class R = float>
FC_SEM_OP int32_t F2S(R x) {
  if (!(x == x)) return 0;
  if (x >= R(2147483648.0)) return kIntMax;
  if (x <= R(-2147483648.0)) return kIntMin;
  return static_cast<int32_t>(x);
}
template <class R = float>
FC_SEM_OP uint32_t F2U(R x) {
  if (!(x == x) || x <= R(0)) return 0;
  if (x >= R(4294967296.0)) return 0xffffffffu;
  return static_cast<uint32_t>(x);
}
template <class R = float>
FC_SEM_OP R S2F(int32_t a) { return R(a); }
template <class R = float>
FC_SEM_OP R U2F(uint32_t a) { return R(a); }
template <class R = float>
FC_SEM_OP R B2F(bool a) { return a ? R(1) : R(0); }
template <class R = float>
FC_SEM_OP uint32_t B2N(bool a) { return a ? 1u : 0u; }
template <class R = float>
FC_SEM_OP bool F2B(R a) { return a != R(0); }
template <class R = float>
FC_SEM_OP bool N2B(uint32_t a) { return a != 0; }
template <class R = float>
FC_SEM_OP uint32_t F2Half(R a) { return f2half(float(a)); }  // via binary32 under fp64
template <class R = float>
FC_SEM_OP R Half2F(uint32_t a) { return R(half2f(a & 0xffffu)); }  // the low 16 bits

// ---- Precision rounding, inserted by ir/passes/lower_precision.cpp (docs/precision.md)
/// binary32 to the nearest binary16 value (round to nearest even, overflow to ±inf, subnormals
/// kept), as binary32: the value half2f(f2half(a)) has, NaN excepted (a NaN stays the same
/// NaN). Written without branches, so that the loops over lanes vectorize: it runs after
/// every mediump op under the fp16 policy.
template <class R = float>
FC_SEM_OP R FQuantHalf(R a) {
  // fp64 never inserts the rounding ops; their double forms round through binary32.
  if constexpr (sizeof(R) == 8) return R(FQuantHalf(float(a)));
  else {
  // Integer masks rather than float ?: so that GCC vectorizes the lane loop (it if-converts
  // these; float compares feeding selects it left as branches).
  const uint32_t bits = __builtin_bit_cast(uint32_t, a);
  const uint32_t sign = bits & 0x80000000u, mag = bits & 0x7fffffffu;
  // Normal binary16 range: keep 10 fraction bits, ties to even (a carry moves the exponent).
  const uint32_t normal = (mag + 0xfffu + ((mag >> 13) & 1u)) & ~0x1fffu;
  // Below 2^-14, binary16 steps by 2^-24, the ulp of 0.5: adding 0.5 rounds to that step.
  const uint32_t subnormal = __builtin_bit_cast(uint32_t, (__builtin_bit_cast(float, mag) + 0.5f) - 0.5f);
  const uint32_t is_subnormal = 0u - uint32_t(mag < 0x38800000u);  // below 2^-14
  const uint32_t is_overflow = 0u - uint32_t(mag >= 0x477ff000u);  // from 65520, the tie with 2^16
  const uint32_t is_nan = 0u - uint32_t(mag > 0x7f800000u);
  uint32_t r = (subnormal & is_subnormal) | (normal & ~is_subnormal);
  r = (0x7f800000u & is_overflow) | (r & ~is_overflow);
  r = (mag & is_nan) | (r & ~is_nan);
  return __builtin_bit_cast(float, r | sign);
  }
}

/// GLSL ES lowp at its minimum (ES 1.00 §4.5.2, ES 3.00 §4.5.1): fixed point, step 2^-8, range
/// (-2, 2). Rounds to the nearest step (ties to even) and saturates at ±2; NaN stays NaN.
/// Branch-free like FQuantHalf: 1.5 * 2^15 has an ulp of 2^-8 across ±2 around it, so adding
/// and subtracting it rounds to the step.
template <class R = float>
FC_SEM_OP R FQuantLowp(R x) {
  if constexpr (sizeof(R) == 8) return R(FQuantLowp(float(x)));
  else {
  float c = x < 2.0f ? x : 2.0f;   // min and max in GLSL's form, which vectorizes; a NaN
  c = -2.0f < c ? c : -2.0f;       // operand comes out as the bound and is put back below
  const uint32_t r = __builtin_bit_cast(uint32_t, (c + 49152.0f) - 49152.0f);
  const uint32_t bits = __builtin_bit_cast(uint32_t, x);
  const uint32_t is_nan = 0u - uint32_t((bits & 0x7fffffffu) > 0x7f800000u);
  return __builtin_bit_cast(float, (bits & is_nan) | (r & ~is_nan));
  }
}

/// To the nearest binary32 value: nothing at float; under fp64 the rounding of one fp32 place
/// that the stability report's attribution puts into a binary64 evaluation.
template <class R = float>
FC_SEM_OP R FQuantSingle(R a) { return R(float(a)); }

/// Signed integer of `width` bits (1..32), two's complement: the low bits, sign-extended.
template <class R = float>
FC_SEM_OP int32_t SWrap(int32_t a, uint32_t width) {
  if (width - 1u >= 31u) return a;
  uint32_t s = 32u - width;
  return int32_t(uint32_t(a) << s) >> s;
}
/// Unsigned integer of `width` bits (1..32): the low bits.
template <class R = float>
FC_SEM_OP uint32_t UWrap(uint32_t a, uint32_t width) {
  if (width - 1u >= 31u) return a;
  return a & ((1u << width) - 1u);
}

// ---- Findings
/// An overflow: r is infinite though its operands a and b are not (a unary op passes its
/// operand twice). NaN operands give false.
template <class R = float>
FC_SEM_OP bool FNewInf(R r, R a, R b) {
  return __builtin_isinf(r) && !__builtin_isinf(a) && !__builtin_isinf(b);
}

// ---- Words: how the register file holds each operand type. Evaluators call an op through
// Words<&Op<R>, W>: it reads each operand's register word (W: uint32_t, or uint64_t under fp64)
// as the op's parameter type and writes the result back as a word. A 32-bit type sits in the
// low half of a 64-bit word.
template <class T, class W>
FC_SEM_OP T from_word(W w) {
  if constexpr (sizeof(T) == 1) return w != 0;  // bool: any non-zero word is true
  else if constexpr (sizeof(T) == 8) return __builtin_bit_cast(T, uint64_t(w));
  else return __builtin_bit_cast(T, uint32_t(w));
}
FC_SEM_OP uint32_t to_word(float v) { return __builtin_bit_cast(uint32_t, v); }
FC_SEM_OP uint64_t to_word(double v) { return __builtin_bit_cast(uint64_t, v); }
FC_SEM_OP uint32_t to_word(int32_t v) { return uint32_t(v); }
FC_SEM_OP uint32_t to_word(uint32_t v) { return v; }
FC_SEM_OP uint64_t to_word(uint64_t v) { return v; }
FC_SEM_OP uint32_t to_word(bool v) { return v ? 1u : 0u; }

template <auto F, class W = uint32_t>
struct Words;
template <class R, class... A, R (*F)(A...), class W>
struct Words<F, W> {
  static constexpr int kArity = sizeof...(A);
  template <class... V>
  [[gnu::always_inline]] static W call(V... w) {
    static_assert(sizeof...(V) == sizeof...(A), "wrong operand count for this op");
    return W(to_word(F(from_word<A>(W(w))...)));
  }
};

#undef FC_SEM_LIBM1
#undef FC_SEM_LIBM2

}  // namespace fragcheck::ir::sem

#endif  // FRAGCHECK_IR_SEMANTICS_H
