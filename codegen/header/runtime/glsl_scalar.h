// Runtime of the headers `fragcheck emit-cpp` writes: the scalar meaning of each IR op that
// plain C++ does not already give bit for bit. It mirrors ir/semantics.h and the interpreter's
// kernels (interp/exec.cpp) exactly, so an emitted function returns the interpreter's bits;
// tests/codegen/header_runtime_test.cpp checks every function here against them. The emitter
// pastes this file into each header (the guard lets several headers share one translation
// unit), so an emitted header needs nothing but GLM and the standard library.
#ifndef FRAGCHECK_GLSL_SCALAR_RUNTIME
#define FRAGCHECK_GLSL_SCALAR_RUNTIME

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#if defined(__FAST_MATH__)
#error "fragcheck headers need IEEE float semantics: do not compile them with -ffast-math"
#endif

namespace fragcheck_glsl {

/// Thrown when a loop exceeds the interpreter's budgets (interp/renderer.h Budget): the
/// function would not have terminated, or not in reasonable time.
struct BudgetExceeded : std::runtime_error {
  BudgetExceeded(const std::string& what, int l) : std::runtime_error(what), line(l) {}
  int line;  // source line of the loop
};
// The interpreter's defaults: iterations per loop entry, instructions per call.
inline constexpr uint64_t kMaxLoopIterations = uint64_t(1) << 20;
inline constexpr uint64_t kMaxInstructions = uint64_t(1) << 32;

inline void count_iteration(uint64_t& iterations, const char* where, int line) {
  if (++iterations > kMaxLoopIterations)
    throw BudgetExceeded(std::string(where) + ": loop ran more than " + std::to_string(kMaxLoopIterations) +
                             " iterations (endless loop?)",
                         line);
}
inline void charge(uint64_t& executed, uint64_t n, const char* where, int line) {
  executed += n;
  if (executed > kMaxInstructions)
    throw BudgetExceeded(std::string(where) + ": instruction budget of " + std::to_string(kMaxInstructions) +
                             " exceeded (endless loop?)",
                         line);
}

// ---- 32-bit words: registers of mixed type indexed together are kept as words
template <class T>
inline T from_bits(uint32_t w) {
  if constexpr (std::is_same_v<T, bool>) return w != 0;
  else return std::bit_cast<T>(w);
}
inline uint32_t to_bits(bool v) { return v ? 1u : 0u; }
inline uint32_t to_bits(float v) { return std::bit_cast<uint32_t>(v); }
inline uint32_t to_bits(int32_t v) { return uint32_t(v); }
inline uint32_t to_bits(uint32_t v) { return v; }
/// floatBitsToInt and friends: the same 32 bits as another type.
template <class To, class From>
inline To bitcast(From v) { return from_bits<To>(to_bits(v)); }

/// Dynamic index into a register range (the IR's LoadIdx): out of range reads give 0.
template <class T, size_t N>
inline T load_index(const std::array<T, N>& a, uint32_t offset, uint32_t length, uint32_t index) {
  return index < length ? a[offset + index] : T{};
}

// Values the optimizer must not see through: GCC folds sinf, powf, ... of constants with
// MPFR (correctly rounded), which can differ in the last bit from glibc's binary32 libm that
// the interpreter calls at run time.
inline float opaque(float x) {
#if defined(__GNUC__)
  __asm__("" : "+m"(x));
#endif
  return x;
}

// ---- float (ir/semantics.h)
inline float f_sign(float x) { return x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f * x); }
inline float f_fract(float x) { return x - std::floor(x); }
inline float f_min(float x, float y) { return y < x ? y : x; }  // GLSL: y < x ? y : x
inline float f_max(float x, float y) { return x < y ? y : x; }  // GLSL: x < y ? y : x
inline float f_round(float x) { return std::round(x); }         // halfway away from zero
inline float f_round_even(float x) { return std::nearbyint(x); }
inline float f_invsqrt(float x) { return 1.0f / std::sqrt(x); }
inline float f_exp(float x) { return std::exp(opaque(x)); }
inline float f_exp2(float x) { return std::exp2(opaque(x)); }
inline float f_log(float x) { return std::log(opaque(x)); }
inline float f_log2(float x) { return std::log2(opaque(x)); }
inline float f_pow(float x, float y) { return std::pow(opaque(x), opaque(y)); }
inline float f_sin(float x) { return std::sin(opaque(x)); }
inline float f_cos(float x) { return std::cos(opaque(x)); }
inline float f_tan(float x) { return std::tan(opaque(x)); }
inline float f_asin(float x) { return std::asin(opaque(x)); }
inline float f_acos(float x) { return std::acos(opaque(x)); }
inline float f_atan(float x) { return std::atan(opaque(x)); }
inline float f_atan2(float y, float x) { return std::atan2(opaque(y), opaque(x)); }
inline float f_sinh(float x) { return std::sinh(opaque(x)); }
inline float f_cosh(float x) { return std::cosh(opaque(x)); }
inline float f_tanh(float x) { return std::tanh(opaque(x)); }
inline float f_asinh(float x) { return std::asinh(opaque(x)); }
inline float f_acosh(float x) { return std::acosh(opaque(x)); }
inline float f_atanh(float x) { return std::atanh(opaque(x)); }

// ---- integers: two's complement, wrapping, never trapping (docs/semantics.md)
template <class T>
inline T i_add(uint32_t a, uint32_t b) { return T(a + b); }
template <class T>
inline T i_sub(uint32_t a, uint32_t b) { return T(a - b); }
template <class T>
inline T i_mul(uint32_t a, uint32_t b) { return T(a * b); }
template <class T>
inline T i_neg(uint32_t a) { return T(0u - a); }
template <class T>
inline T bit_and(uint32_t a, uint32_t b) { return T(a & b); }
template <class T>
inline T bit_or(uint32_t a, uint32_t b) { return T(a | b); }
template <class T>
inline T bit_xor(uint32_t a, uint32_t b) { return T(a ^ b); }
template <class T>
inline T bit_not(uint32_t a) { return T(~a); }
template <class T>
inline T shl(uint32_t a, uint32_t n) { return T(a << (n & 31u)); }  // shift count mod 32
inline int32_t s_shr(int32_t a, uint32_t n) { return a >> (n & 31u); }
inline uint32_t u_shr(uint32_t a, uint32_t n) { return a >> (n & 31u); }

inline int32_t s_div(int32_t a, int32_t b) {
  if (b == 0) return a < 0 ? 1 : -1;  // what most GPUs return; undefined in GLSL
  if (a == std::numeric_limits<int32_t>::min() && b == -1) return a;
  return a / b;
}
inline int32_t s_mod(int32_t a, int32_t b) {
  if (b == 0 || (a == std::numeric_limits<int32_t>::min() && b == -1)) return 0;
  return a % b;
}
inline uint32_t u_div(uint32_t a, uint32_t b) { return b == 0 ? 0xffffffffu : a / b; }
inline uint32_t u_mod(uint32_t a, uint32_t b) { return b == 0 ? a : a % b; }
inline int32_t s_min(int32_t x, int32_t y) { return y < x ? y : x; }
inline int32_t s_max(int32_t x, int32_t y) { return x < y ? y : x; }
inline uint32_t u_min(uint32_t x, uint32_t y) { return y < x ? y : x; }
inline uint32_t u_max(uint32_t x, uint32_t y) { return x < y ? y : x; }
inline int32_t s_abs(int32_t a) { return a < 0 ? int32_t(0u - uint32_t(a)) : a; }
inline int32_t s_sign(int32_t a) { return a > 0 ? 1 : (a < 0 ? -1 : 0); }

// ---- conversions: float to integer truncates toward zero and saturates; NaN gives 0
inline int32_t f2s(float x) {
  if (!(x == x)) return 0;
  if (x >= 2147483648.0f) return std::numeric_limits<int32_t>::max();
  if (x <= -2147483648.0f) return std::numeric_limits<int32_t>::min();
  return static_cast<int32_t>(x);
}
inline uint32_t f2u(float x) {
  if (!(x == x) || x <= 0.0f) return 0;
  if (x >= 4294967296.0f) return 0xffffffffu;
  return static_cast<uint32_t>(x);
}

/// binary32 -> binary16 bits, round to nearest even, overflow to infinity, NaN kept.
inline uint32_t f2half(float f) {
  uint32_t x = std::bit_cast<uint32_t>(f);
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

/// binary16 bits (the low 16 of h) -> binary32.
inline float half2f(uint32_t h) {
  h &= 0xffffu;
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
  return std::bit_cast<float>(bits);
}

}  // namespace fragcheck_glsl

#endif  // FRAGCHECK_GLSL_SCALAR_RUNTIME
