// Runtime of the headers `fragcheck emit-cpp` writes: the scalar meaning of each IR op that
// plain C++ does not already give bit for bit. The scalar rules are ir/semantics.h itself
// (its text is pasted in), the rest mirrors the interpreter's kernels (interp/exec.cpp), so
// an emitted function returns the interpreter's bits;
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

#include "ir/semantics.h"  // replaced by its text in emitted headers (embed_runtime.cmake)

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

// ---- the scalar rules of ir/semantics.h (pasted above this namespace in emitted headers)
using fragcheck::ir::sem::f2half;
using fragcheck::ir::sem::f2s;
using fragcheck::ir::sem::f2u;
using fragcheck::ir::sem::f_fract;
using fragcheck::ir::sem::f_invsqrt;
using fragcheck::ir::sem::f_max;
using fragcheck::ir::sem::f_min;
using fragcheck::ir::sem::f_round;
using fragcheck::ir::sem::f_round_even;
using fragcheck::ir::sem::f_sign;
using fragcheck::ir::sem::half2f;
using fragcheck::ir::sem::s_abs;
using fragcheck::ir::sem::s_div;
using fragcheck::ir::sem::s_mod;
using fragcheck::ir::sem::s_shr;
using fragcheck::ir::sem::s_sign;
using fragcheck::ir::sem::u_div;
using fragcheck::ir::sem::u_mod;
using fragcheck::ir::sem::u_shr;

// ---- float functions the interpreter takes from binary32 libm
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

inline int32_t s_min(int32_t x, int32_t y) { return y < x ? y : x; }
inline int32_t s_max(int32_t x, int32_t y) { return x < y ? y : x; }
inline uint32_t u_min(uint32_t x, uint32_t y) { return y < x ? y : x; }
inline uint32_t u_max(uint32_t x, uint32_t y) { return x < y ? y : x; }

}  // namespace fragcheck_glsl

#endif  // FRAGCHECK_GLSL_SCALAR_RUNTIME
