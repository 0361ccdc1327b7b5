// Runtime header of the emitted batch kernels (codegen/emit_batch.cpp): the per-lane meaning
// of every IR op on 32-bit slot words, written to match interp/exec.cpp's kernels bit for bit
// (the scalar rules themselves come from ir/semantics.h, which the interpreter and the
// constant folder share). Emitted code includes only this header and interp/stage_kernel.h;
// it links against nothing of fragcheck's. Compiled with -ffp-contract=off and without
// -ffast-math, so each float op is the one IEEE operation the interpreter performs.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "interp/stage_kernel.h"
#include "ir/semantics.h"

namespace fc {

namespace sem = fragcheck::ir::sem;
using fragcheck::interp::KernelContext;

constexpr int kLanes = 64;

inline float F(uint32_t x) { return std::bit_cast<float>(x); }
inline int32_t I(uint32_t x) { return int32_t(x); }
inline uint32_t U(float x) { return std::bit_cast<uint32_t>(x); }
inline uint32_t U(int32_t x) { return uint32_t(x); }
inline uint32_t B(bool x) { return x ? 1u : 0u; }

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
inline uint32_t FAbs(uint32_t a) { return U(std::fabs(F(a))); }
inline uint32_t FSign(uint32_t a) { return U(sem::f_sign(F(a))); }
inline uint32_t FFloor(uint32_t a) { return U(std::floor(F(a))); }
inline uint32_t FCeil(uint32_t a) { return U(std::ceil(F(a))); }
inline uint32_t FFract(uint32_t a) { return U(sem::f_fract(F(a))); }
inline uint32_t FTrunc(uint32_t a) { return U(std::trunc(F(a))); }
inline uint32_t FRound(uint32_t a) { return U(sem::f_round(F(a))); }
inline uint32_t FRoundEven(uint32_t a) { return U(sem::f_round_even(F(a))); }
inline uint32_t FMin(uint32_t a, uint32_t b) { return U(sem::f_min(F(a), F(b))); }
inline uint32_t FMax(uint32_t a, uint32_t b) { return U(sem::f_max(F(a), F(b))); }
inline uint32_t FSqrt(uint32_t a) { return U(std::sqrt(F(a))); }
inline uint32_t FInvSqrt(uint32_t a) { return U(sem::f_invsqrt(F(a))); }
inline uint32_t FExp(uint32_t a) { return U(std::exp(F(a))); }
inline uint32_t FExp2(uint32_t a) { return U(std::exp2(F(a))); }
inline uint32_t FLog(uint32_t a) { return U(std::log(F(a))); }
inline uint32_t FLog2(uint32_t a) { return U(std::log2(F(a))); }
inline uint32_t FPow(uint32_t a, uint32_t b) { return U(std::pow(F(a), F(b))); }
inline uint32_t FSin(uint32_t a) { return U(std::sin(F(a))); }
inline uint32_t FCos(uint32_t a) { return U(std::cos(F(a))); }
inline uint32_t FTan(uint32_t a) { return U(std::tan(F(a))); }
inline uint32_t FAsin(uint32_t a) { return U(std::asin(F(a))); }
inline uint32_t FAcos(uint32_t a) { return U(std::acos(F(a))); }
inline uint32_t FAtan(uint32_t a) { return U(std::atan(F(a))); }
inline uint32_t FAtan2(uint32_t y, uint32_t x) { return U(std::atan2(F(y), F(x))); }
inline uint32_t FSinh(uint32_t a) { return U(std::sinh(F(a))); }
inline uint32_t FCosh(uint32_t a) { return U(std::cosh(F(a))); }
inline uint32_t FTanh(uint32_t a) { return U(std::tanh(F(a))); }
inline uint32_t FAsinh(uint32_t a) { return U(std::asinh(F(a))); }
inline uint32_t FAcosh(uint32_t a) { return U(std::acosh(F(a))); }
inline uint32_t FAtanh(uint32_t a) { return U(std::atanh(F(a))); }
inline uint32_t FIsNan(uint32_t a) { return B(std::isnan(F(a))); }
inline uint32_t FIsInf(uint32_t a) { return B(std::isinf(F(a))); }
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
  for (int l = 0; l < kLanes; ++l) words[l] = 0u - uint32_t((mask >> l) & 1u);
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
