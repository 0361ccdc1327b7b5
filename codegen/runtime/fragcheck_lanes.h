// Runtime header of the emitted batch kernels (codegen/emit_batch.cpp): the per-lane meaning
// of every IR op on slot words (32-bit; 64-bit in fc64:: for a module lowered at fp64), which is ir/semantics.h's function for the op (the one
// the interpreter calls), and the masks, derivatives and budget exits of interp/exec.cpp.
// It includes nothing heavier than <cstdint>: <cmath> alone triples the host compiler's time
// per shader, and ir/semantics.h is written the same way.
// Compiled with -ffp-contract=off and without -ffast-math, so each float op is the one IEEE
// operation the interpreter performs. Emitted code links against nothing of fragcheck's.
#pragma once

#include <cstdint>

#include "interp/stage_kernel.h"
#include "ir/semantics.h"

// As interp/kernel_clones.h does for the interpreter's loops: an AVX2 copy of each kernel,
// chosen at load time where the CPU has it. The same IEEE operations run on wider registers
// (-ffp-contract=off forbids FMA contraction), so results do not change.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define FC_KERNEL_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define FC_KERNEL_CLONES
#endif

namespace fc {

using fragcheck::interp::KernelContext;

constexpr int kLanes = 64;

/// The scalar rules: ir/semantics.h itself, the file the interpreter and the folder use.
namespace sem = fragcheck::ir::sem;

// Every scalar op as a function of words, named after the op (the emitted code calls
// fc::FAdd(a, b)): ir/semantics.h's function through sem::Words, the table the interpreter and
// the constant folder are generated from too.
#define OP(name, mnemonic, nsrc, sig)                            \
  template <class... W>                                          \
  [[gnu::always_inline]] inline uint32_t name(W... w) {          \
    return sem::Words<&sem::name<>>::call(uint32_t(w)...);       \
  }
#define OP_NONSCALAR(name, mnemonic, nsrc, sig)
#include "ir/ops.def"
#undef OP_NONSCALAR
#undef OP

}  // namespace fc

/// The same ops on the 64-bit words of the fp64 policy (interp/policy.h): float registers hold
/// binary64 values, and each op is semantics.h's function at double.
namespace fc64 {
namespace sem = fragcheck::ir::sem;
#define OP(name, mnemonic, nsrc, sig)                                         \
  template <class... W>                                                       \
  [[gnu::always_inline]] inline uint64_t name(W... w) {                       \
    return sem::Words<&sem::name<double>, uint64_t>::call(uint64_t(w)...);    \
  }
#define OP_NONSCALAR(name, mnemonic, nsrc, sig)
#include "ir/ops.def"
#undef OP_NONSCALAR
#undef OP
}  // namespace fc64

namespace fc {

/// Lanes whose condition word is non-zero (Executor::mask_of).
template <class Word>
inline uint64_t mask_of(const Word* c) {
  uint64_t m = 0;
  for (int l = 0; l < kLanes; ++l) m |= uint64_t(c[l] != 0) << l;
  return m;
}

/// Per-lane all-ones/zero words of a lane mask, so masked writes are blends the compiler can
/// vectorize: d = (v & m) | (d & ~m) stores the old word where a lane is off.
template <class Word>
inline void expand_mask(uint64_t mask, Word* words) {
  // Two 32-lane halves with 32-bit shifts: a per-lane variable shift the AVX2 clone does eight
  // lanes at a time (a 64-bit shift per lane stays scalar, and its narrow stores then stall
  // the wide loads of the loop that reads the words).
  const uint32_t halves[2] = {uint32_t(mask), uint32_t(mask >> 32)};
  for (int h = 0; h < 2; ++h)
    for (int l = 0; l < 32; ++l) words[32 * h + l] = Word(0) - Word((halves[h] >> l) & 1u);
}

/// The lanes a masked slot write reaches (Executor::inst): every lane when the whole batch is
/// active (the interpreter then writes the slot directly, unused lanes included), else `exec`.
inline uint64_t write_mask(uint64_t exec, uint64_t batch) {
  return (exec | ~batch) == ~0ull ? ~0ull : exec;
}

// Quad derivatives, fine differencing (lane 4q + x + 2y), for all lanes as Executor::inst, on
// 32-bit words (binary32) or fp64's 64-bit ones (binary64).
template <class Word>
inline void dfdx(const Word* a, Word* d) {
  using R = typename sem::RealOf<Word>::type;
  auto at = [&](int l) { return sem::from_word<R>(a[l]); };
  for (int q = 0; q < kLanes; q += 4) {
    const Word top = Word(sem::to_word(sem::FSub(at(q + 1), at(q))));
    const Word bottom = Word(sem::to_word(sem::FSub(at(q + 3), at(q + 2))));
    d[q] = d[q + 1] = top;
    d[q + 2] = d[q + 3] = bottom;
  }
}
template <class Word>
inline void dfdy(const Word* a, Word* d) {
  using R = typename sem::RealOf<Word>::type;
  auto at = [&](int l) { return sem::from_word<R>(a[l]); };
  for (int q = 0; q < kLanes; q += 4) {
    const Word left = Word(sem::to_word(sem::FSub(at(q + 2), at(q))));
    const Word right = Word(sem::to_word(sem::FSub(at(q + 3), at(q + 1))));
    d[q] = d[q + 2] = left;
    d[q + 1] = d[q + 3] = right;
  }
}

/// Records where a budget ran out and returns the status for the kernel to return.
inline int32_t fail(KernelContext* ctx, int32_t status, uint32_t file, uint32_t line, uint32_t column) {
  ctx->error_file = file;
  ctx->error_line = line;
  ctx->error_column = column;
  return status;
}

}  // namespace fc
