// Scalar meaning of each IR op, shared by the constant folder and the interpreter's fp32
// policy so a folded constant is bit-identical to what the interpreter would have computed.
// Integer ops are total: GLSL leaves x/0, INT_MIN/-1 and oversized shifts undefined, and an
// evaluator of untrusted shaders must not trap on them (see docs/semantics.md).
//
// The batch kernels' runtime (codegen/runtime/fragcheck_lanes.h) includes this file and the
// emitted C++/GLM headers carry a copy of it (codegen/header/embed_runtime.cmake), so every
// engine computes these rules from one text. Hence: nothing but <cstdint> (the host compiler
// builds a kernel three times faster without <cmath>), GCC/Clang builtins for floor, round and
// sqrt (the same correctly rounded operations std:: calls), and an include guard, since
// several emitted headers may share one translation unit.
#ifndef FRAGCHECK_IR_SEMANTICS_H
#define FRAGCHECK_IR_SEMANTICS_H

#include <cstdint>

namespace fragcheck::ir::sem {

inline constexpr int32_t kIntMin = -2147483647 - 1;
inline constexpr int32_t kIntMax = 2147483647;

inline float f_sign(float x) { return x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f * x); }
inline float f_fract(float x) { return x - __builtin_floorf(x); }
// GLSL min/max are defined as y < x ? y : x and x < y ? y : x.
inline float f_min(float x, float y) { return y < x ? y : x; }
inline float f_max(float x, float y) { return x < y ? y : x; }
inline float f_round(float x) { return __builtin_roundf(x); }  // halfway away from zero
inline float f_round_even(float x) { return __builtin_nearbyintf(x); }
inline float f_invsqrt(float x) { return 1.0f / __builtin_sqrtf(x); }

inline int32_t s_div(int32_t a, int32_t b) {
  if (b == 0) return a < 0 ? 1 : -1;  // what most GPUs return; undefined in GLSL
  if (a == kIntMin && b == -1) return a;
  return a / b;
}
inline int32_t s_mod(int32_t a, int32_t b) {
  if (b == 0 || (a == kIntMin && b == -1)) return 0;
  return a % b;
}
inline uint32_t u_div(uint32_t a, uint32_t b) { return b == 0 ? 0xffffffffu : a / b; }
inline uint32_t u_mod(uint32_t a, uint32_t b) { return b == 0 ? a : a % b; }
inline uint32_t i_add(uint32_t a, uint32_t b) { return a + b; }
inline uint32_t i_sub(uint32_t a, uint32_t b) { return a - b; }
inline uint32_t i_mul(uint32_t a, uint32_t b) { return a * b; }
inline uint32_t shl(uint32_t a, uint32_t n) { return a << (n & 31u); }
inline int32_t s_shr(int32_t a, uint32_t n) { return a >> (n & 31u); }
inline uint32_t u_shr(uint32_t a, uint32_t n) { return a >> (n & 31u); }
inline int32_t s_abs(int32_t a) { return a < 0 ? int32_t(0u - uint32_t(a)) : a; }
inline int32_t s_sign(int32_t a) { return a > 0 ? 1 : (a < 0 ? -1 : 0); }

// Float to integer: truncate toward zero, saturate at the type's range, NaN gives 0.
inline int32_t f2s(float x) {
  if (!(x == x)) return 0;
  if (x >= 2147483648.0f) return kIntMax;
  if (x <= -2147483648.0f) return kIntMin;
  return static_cast<int32_t>(x);
}
inline uint32_t f2u(float x) {
  if (!(x == x) || x <= 0.0f) return 0;
  if (x >= 4294967296.0f) return 0xffffffffu;
  return static_cast<uint32_t>(x);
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

}  // namespace fragcheck::ir::sem

#endif  // FRAGCHECK_IR_SEMANTICS_H
