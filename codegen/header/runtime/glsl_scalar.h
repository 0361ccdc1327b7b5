// Runtime of the headers `fragcheck emit-cpp` writes: the scalar meaning of each IR op is
// ir/semantics.h itself (its text is pasted in, and the emitted code calls sem::<Op>), and
// the rest (register words, indexed loads, budgets) mirrors the interpreter (interp/exec.cpp),
// so an emitted function returns the interpreter's bits. The emitter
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
// Under fp64 (a header emitted with --precision fp64) such ranges hold 64-bit words: a double,
// or another type's 32 bits in the low half.
template <class T>
inline T from_bits(uint64_t w) {
  if constexpr (std::is_same_v<T, double>) return std::bit_cast<double>(w);
  else return from_bits<T>(uint32_t(w));
}
inline uint64_t to_bits(double v) { return std::bit_cast<uint64_t>(v); }
/// floatBitsToInt and friends: the same 32 bits as another type.
template <class To, class From>
inline To bitcast(From v) { return from_bits<To>(to_bits(v)); }

/// Dynamic index into a register range (the IR's LoadIdx): out of range reads give 0.
template <class T, size_t N>
inline T load_index(const std::array<T, N>& a, uint32_t offset, uint32_t length, uint32_t index) {
  return index < length ? a[offset + index] : T{};
}

/// The scalar meaning of every op: ir/semantics.h (pasted above this namespace in emitted
/// headers), called by the op's name: fragcheck_glsl::sem::FSign(x).
namespace sem = fragcheck::ir::sem;

}  // namespace fragcheck_glsl

#endif  // FRAGCHECK_GLSL_SCALAR_RUNTIME
