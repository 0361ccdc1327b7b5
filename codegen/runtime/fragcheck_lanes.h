// Runtime header of the emitted batch kernels (codegen/emit_batch.cpp): the per-lane meaning
// of every IR op on 32-bit slot words, written to match interp/exec.cpp's kernels bit for bit.
// It includes nothing heavier than <cstdint>: <cmath> alone triples the host compiler's time
// per shader, so the float functions are GCC's builtins, which are what the std:: float
// overloads the interpreter calls expand to (floor of a float is __builtin_floorf, sin is
// sinf, ...). The scalar rules come from ir/semantics.h itself, which is written the same way;
// tests/codegen/lanes_semantics_test.cpp checks every op here against ir/semantics.h and the
// interpreter's expressions on edge cases and random words.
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

inline float F(uint32_t x) { return __builtin_bit_cast(float, x); }
inline int32_t I(uint32_t x) { return int32_t(x); }
inline uint32_t U(float x) { return __builtin_bit_cast(uint32_t, x); }
inline uint32_t U(int32_t x) { return uint32_t(x); }
inline uint32_t B(bool x) { return x ? 1u : 0u; }

/// The scalar rules: ir/semantics.h itself, the file the interpreter and the folder use.
namespace sem = fragcheck::ir::sem;

// Data movement
inline uint32_t Mov(uint32_t a) { return a; }
inline uint32_t Bitcast(uint32_t a) { return a; }
inline uint32_t Select(uint32_t c, uint32_t a, uint32_t b) { return c ? a : b; }

// Float arithmetic (fp32 policy: rounding to binary32 is the identity)
inline uint32_t FAdd(uint32_t a, uint32_t b) { return U(F(a) + F(b)); }
inline uint32_t FSub(uint32_t a, uint32_t b) { return U(F(a) - F(b)); }
inline uint32_t FMul(uint32_t a, uint32_t b) { return U(F(a) * F(b)); }
inline uint32_t FDiv(uint32_t a, uint32_t b) { return U(F(a) / F(b)); }
inline uint32_t FNeg(uint32_t a) { return U(-F(a)); }
inline uint32_t FAbs(uint32_t a) { return U(__builtin_fabsf(F(a))); }
inline uint32_t FSign(uint32_t a) { return U(sem::f_sign(F(a))); }
inline uint32_t FFloor(uint32_t a) { return U(__builtin_floorf(F(a))); }
inline uint32_t FCeil(uint32_t a) { return U(__builtin_ceilf(F(a))); }
inline uint32_t FFract(uint32_t a) { return U(sem::f_fract(F(a))); }
inline uint32_t FTrunc(uint32_t a) { return U(__builtin_truncf(F(a))); }
inline uint32_t FRound(uint32_t a) { return U(sem::f_round(F(a))); }
inline uint32_t FRoundEven(uint32_t a) { return U(sem::f_round_even(F(a))); }
inline uint32_t FMin(uint32_t a, uint32_t b) { return U(sem::f_min(F(a), F(b))); }
inline uint32_t FMax(uint32_t a, uint32_t b) { return U(sem::f_max(F(a), F(b))); }
inline uint32_t FSqrt(uint32_t a) { return U(__builtin_sqrtf(F(a))); }
inline uint32_t FInvSqrt(uint32_t a) { return U(sem::f_invsqrt(F(a))); }
inline uint32_t FExp(uint32_t a) { return U(__builtin_expf(F(a))); }
inline uint32_t FExp2(uint32_t a) { return U(__builtin_exp2f(F(a))); }
inline uint32_t FLog(uint32_t a) { return U(__builtin_logf(F(a))); }
inline uint32_t FLog2(uint32_t a) { return U(__builtin_log2f(F(a))); }
inline uint32_t FPow(uint32_t a, uint32_t b) { return U(__builtin_powf(F(a), F(b))); }
inline uint32_t FSin(uint32_t a) { return U(__builtin_sinf(F(a))); }
inline uint32_t FCos(uint32_t a) { return U(__builtin_cosf(F(a))); }
inline uint32_t FTan(uint32_t a) { return U(__builtin_tanf(F(a))); }
inline uint32_t FAsin(uint32_t a) { return U(__builtin_asinf(F(a))); }
inline uint32_t FAcos(uint32_t a) { return U(__builtin_acosf(F(a))); }
inline uint32_t FAtan(uint32_t a) { return U(__builtin_atanf(F(a))); }
inline uint32_t FAtan2(uint32_t y, uint32_t x) { return U(__builtin_atan2f(F(y), F(x))); }
inline uint32_t FSinh(uint32_t a) { return U(__builtin_sinhf(F(a))); }
inline uint32_t FCosh(uint32_t a) { return U(__builtin_coshf(F(a))); }
inline uint32_t FTanh(uint32_t a) { return U(__builtin_tanhf(F(a))); }
inline uint32_t FAsinh(uint32_t a) { return U(__builtin_asinhf(F(a))); }
inline uint32_t FAcosh(uint32_t a) { return U(__builtin_acoshf(F(a))); }
inline uint32_t FAtanh(uint32_t a) { return U(__builtin_atanhf(F(a))); }
inline uint32_t FIsNan(uint32_t a) { return B(__builtin_isnan(F(a))); }
inline uint32_t FIsInf(uint32_t a) { return B(__builtin_isinf(F(a))); }
inline uint32_t FLt(uint32_t a, uint32_t b) { return B(F(a) < F(b)); }
inline uint32_t FLe(uint32_t a, uint32_t b) { return B(F(a) <= F(b)); }
inline uint32_t FGt(uint32_t a, uint32_t b) { return B(F(a) > F(b)); }
inline uint32_t FGe(uint32_t a, uint32_t b) { return B(F(a) >= F(b)); }
inline uint32_t FEq(uint32_t a, uint32_t b) { return B(F(a) == F(b)); }
inline uint32_t FNe(uint32_t a, uint32_t b) { return B(F(a) != F(b)); }

// Integer arithmetic: total, as ir/semantics.h defines it
inline uint32_t IAdd(uint32_t a, uint32_t b) { return sem::i_add(a, b); }
inline uint32_t ISub(uint32_t a, uint32_t b) { return sem::i_sub(a, b); }
inline uint32_t IMul(uint32_t a, uint32_t b) { return sem::i_mul(a, b); }
inline uint32_t INeg(uint32_t a) { return 0u - a; }
inline uint32_t SDiv(uint32_t a, uint32_t b) { return U(sem::s_div(I(a), I(b))); }
inline uint32_t SMod(uint32_t a, uint32_t b) { return U(sem::s_mod(I(a), I(b))); }
inline uint32_t UDiv(uint32_t a, uint32_t b) { return sem::u_div(a, b); }
inline uint32_t UMod(uint32_t a, uint32_t b) { return sem::u_mod(a, b); }
inline uint32_t SMin(uint32_t a, uint32_t b) { return I(b) < I(a) ? b : a; }
inline uint32_t SMax(uint32_t a, uint32_t b) { return I(a) < I(b) ? b : a; }
inline uint32_t UMin(uint32_t a, uint32_t b) { return b < a ? b : a; }
inline uint32_t UMax(uint32_t a, uint32_t b) { return a < b ? b : a; }
inline uint32_t SAbs(uint32_t a) { return U(sem::s_abs(I(a))); }
inline uint32_t SSign(uint32_t a) { return U(sem::s_sign(I(a))); }
inline uint32_t Shl(uint32_t a, uint32_t n) { return sem::shl(a, n); }
inline uint32_t SShr(uint32_t a, uint32_t n) { return U(sem::s_shr(I(a), n)); }
inline uint32_t UShr(uint32_t a, uint32_t n) { return sem::u_shr(a, n); }
inline uint32_t BitAnd(uint32_t a, uint32_t b) { return a & b; }
inline uint32_t BitOr(uint32_t a, uint32_t b) { return a | b; }
inline uint32_t BitXor(uint32_t a, uint32_t b) { return a ^ b; }
inline uint32_t BitNot(uint32_t a) { return ~a; }
inline uint32_t SLt(uint32_t a, uint32_t b) { return B(I(a) < I(b)); }
inline uint32_t SLe(uint32_t a, uint32_t b) { return B(I(a) <= I(b)); }
inline uint32_t SGt(uint32_t a, uint32_t b) { return B(I(a) > I(b)); }
inline uint32_t SGe(uint32_t a, uint32_t b) { return B(I(a) >= I(b)); }
inline uint32_t ULt(uint32_t a, uint32_t b) { return B(a < b); }
inline uint32_t ULe(uint32_t a, uint32_t b) { return B(a <= b); }
inline uint32_t UGt(uint32_t a, uint32_t b) { return B(a > b); }
inline uint32_t UGe(uint32_t a, uint32_t b) { return B(a >= b); }
inline uint32_t IEq(uint32_t a, uint32_t b) { return B(a == b); }
inline uint32_t INe(uint32_t a, uint32_t b) { return B(a != b); }

// Booleans: any non-zero word is true, results are 0 or 1
inline uint32_t BAnd(uint32_t a, uint32_t b) { return B(a && b); }
inline uint32_t BOr(uint32_t a, uint32_t b) { return B(a || b); }
inline uint32_t BXor(uint32_t a, uint32_t b) { return B((a != 0) != (b != 0)); }
inline uint32_t BNot(uint32_t a) { return B(a == 0); }
inline uint32_t BEq(uint32_t a, uint32_t b) { return B((a != 0) == (b != 0)); }

// Conversions
inline uint32_t F2S(uint32_t a) { return U(sem::f2s(F(a))); }
inline uint32_t F2U(uint32_t a) { return sem::f2u(F(a)); }
inline uint32_t S2F(uint32_t a) { return U(float(I(a))); }
inline uint32_t U2F(uint32_t a) { return U(float(a)); }
inline uint32_t B2F(uint32_t a) { return U(a ? 1.0f : 0.0f); }
inline uint32_t B2N(uint32_t a) { return a ? 1u : 0u; }
inline uint32_t F2B(uint32_t a) { return B(F(a) != 0.0f); }
inline uint32_t N2B(uint32_t a) { return B(a != 0); }
inline uint32_t F2Half(uint32_t a) { return sem::f2half(F(a)); }
inline uint32_t Half2F(uint32_t a) { return U(sem::half2f(a & 0xffffu)); }

/// Lanes whose condition word is non-zero (Executor::mask_of).
inline uint64_t mask_of(const uint32_t* c) {
  uint64_t m = 0;
  for (int l = 0; l < kLanes; ++l) m |= uint64_t(c[l] != 0) << l;
  return m;
}

/// Per-lane all-ones/zero words of a lane mask, so masked writes are blends the compiler can
/// vectorize: d = (v & m) | (d & ~m) stores the old word where a lane is off.
inline void expand_mask(uint64_t mask, uint32_t* words) {
  // Two 32-lane halves with 32-bit shifts: a per-lane variable shift the AVX2 clone does eight
  // lanes at a time (a 64-bit shift per lane stays scalar, and its narrow stores then stall
  // the wide loads of the loop that reads the words).
  const uint32_t halves[2] = {uint32_t(mask), uint32_t(mask >> 32)};
  for (int h = 0; h < 2; ++h)
    for (int l = 0; l < 32; ++l) words[32 * h + l] = 0u - ((halves[h] >> l) & 1u);
}

/// The lanes a masked slot write reaches (Executor::inst): every lane when the whole batch is
/// active (the interpreter then writes the slot directly, unused lanes included), else `exec`.
inline uint64_t write_mask(uint64_t exec, uint64_t batch) {
  return (exec | ~batch) == ~0ull ? ~0ull : exec;
}

// Quad derivatives, fine differencing (lane 4q + x + 2y), for all lanes as Executor::inst.
inline void dfdx(const uint32_t* a, uint32_t* d) {
  for (int q = 0; q < kLanes; q += 4) {
    float top = F(a[q + 1]) - F(a[q]), bottom = F(a[q + 3]) - F(a[q + 2]);
    d[q] = d[q + 1] = U(top);
    d[q + 2] = d[q + 3] = U(bottom);
  }
}
inline void dfdy(const uint32_t* a, uint32_t* d) {
  for (int q = 0; q < kLanes; q += 4) {
    float left = F(a[q + 2]) - F(a[q]), right = F(a[q + 3]) - F(a[q + 1]);
    d[q] = d[q + 2] = U(left);
    d[q + 1] = d[q + 3] = U(right);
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
