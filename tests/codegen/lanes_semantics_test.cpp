// codegen/runtime/fragcheck_lanes.h restates ir/semantics.h with GCC builtins (so emitted
// kernels compile without <cmath>); this checks every restated op against ir/semantics.h and
// the interpreter's own expressions (interp/exec.cpp) on edge-case and random words, bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <vector>

#include "codegen/runtime/fragcheck_lanes.h"
#include "ir/semantics.h"

namespace fragcheck {
namespace {

namespace sem = ir::sem;

std::vector<uint32_t> words() {
  std::vector<uint32_t> w = {0u, 0x80000000u, 0x3f800000u, 0xbf800000u, 0x3f000000u, 0xbf000000u,
                             0x3fc00000u, 0xbfc00000u, 0x40200000u, 0x7f800000u, 0xff800000u, 0x7fc00000u,
                             0xffc00001u, 0x00000001u, 0x80000001u, 0x007fffffu, 0x7f7fffffu, 0xff7fffffu,
                             0x4f000000u, 0xcf000000u, 0x4f800000u, 0x477fe000u, 0x477ff000u, 0x33800000u,
                             0x33000000u, 0x38800000u, 0x387fc000u, 1u, 2u, 3u, 31u, 32u, 33u, 0xffffffffu,
                             0xfffffffeu, 0x7fffffffu, 0x80000000u, 100u, 0xffffff9cu};
  std::mt19937 rng(1234);
  for (int k = 0; k < 4000; ++k) w.push_back(uint32_t(rng()));
  for (int k = 0; k < 2000; ++k) w.push_back(std::bit_cast<uint32_t>(float(int(rng() % 2001) - 1000) * 0.25f));
  return w;
}

uint32_t U(float f) { return std::bit_cast<uint32_t>(f); }
float F(uint32_t u) { return std::bit_cast<float>(u); }
int32_t I(uint32_t u) { return int32_t(u); }

TEST(LanesSemantics, UnaryOpsMatchTheInterpreter) {
  int bad = 0;
  for (uint32_t a : words()) {
    float x = F(a);
    auto check = [&](const char* op, uint32_t got, uint32_t want) {
      // NaN results: any NaN payload is the same value, but the interpreter's is kept here too.
      if (got != want && bad++ < 10) ADD_FAILURE() << op << "(0x" << std::hex << a << "): " << got << " vs " << want;
    };
    check("FNeg", fc::FNeg(a), U(-x));
    check("FAbs", fc::FAbs(a), U(std::fabs(x)));
    check("FSign", fc::FSign(a), U(sem::f_sign(x)));
    check("FFloor", fc::FFloor(a), U(std::floor(x)));
    check("FCeil", fc::FCeil(a), U(std::ceil(x)));
    check("FFract", fc::FFract(a), U(sem::f_fract(x)));
    check("FTrunc", fc::FTrunc(a), U(std::trunc(x)));
    check("FRound", fc::FRound(a), U(sem::f_round(x)));
    check("FRoundEven", fc::FRoundEven(a), U(sem::f_round_even(x)));
    check("FSqrt", fc::FSqrt(a), U(std::sqrt(x)));
    check("FInvSqrt", fc::FInvSqrt(a), U(sem::f_invsqrt(x)));
    check("FExp", fc::FExp(a), U(std::exp(x)));
    check("FExp2", fc::FExp2(a), U(std::exp2(x)));
    check("FLog", fc::FLog(a), U(std::log(x)));
    check("FLog2", fc::FLog2(a), U(std::log2(x)));
    check("FSin", fc::FSin(a), U(std::sin(x)));
    check("FCos", fc::FCos(a), U(std::cos(x)));
    check("FTan", fc::FTan(a), U(std::tan(x)));
    check("FAsin", fc::FAsin(a), U(std::asin(x)));
    check("FAcos", fc::FAcos(a), U(std::acos(x)));
    check("FAtan", fc::FAtan(a), U(std::atan(x)));
    check("FSinh", fc::FSinh(a), U(std::sinh(x)));
    check("FCosh", fc::FCosh(a), U(std::cosh(x)));
    check("FTanh", fc::FTanh(a), U(std::tanh(x)));
    check("FAsinh", fc::FAsinh(a), U(std::asinh(x)));
    check("FAcosh", fc::FAcosh(a), U(std::acosh(x)));
    check("FAtanh", fc::FAtanh(a), U(std::atanh(x)));
    check("FIsNan", fc::FIsNan(a), uint32_t(std::isnan(x)));
    check("FIsInf", fc::FIsInf(a), uint32_t(std::isinf(x)));
    check("INeg", fc::INeg(a), 0u - a);
    check("SAbs", fc::SAbs(a), uint32_t(sem::s_abs(I(a))));
    check("SSign", fc::SSign(a), uint32_t(sem::s_sign(I(a))));
    check("BitNot", fc::BitNot(a), ~a);
    check("BNot", fc::BNot(a), uint32_t(a == 0));
    check("F2S", fc::F2S(a), uint32_t(sem::f2s(x)));
    check("F2U", fc::F2U(a), sem::f2u(x));
    check("S2F", fc::S2F(a), U(float(I(a))));
    check("U2F", fc::U2F(a), U(float(a)));
    check("B2F", fc::B2F(a), U(a ? 1.0f : 0.0f));
    check("B2N", fc::B2N(a), a ? 1u : 0u);
    check("F2B", fc::F2B(a), uint32_t(x != 0.0f));
    check("N2B", fc::N2B(a), uint32_t(a != 0));
    check("F2Half", fc::F2Half(a), sem::f2half(x));
    check("Half2F", fc::Half2F(a), U(sem::half2f(a & 0xffffu)));
  }
  EXPECT_EQ(bad, 0);
}

TEST(LanesSemantics, BinaryOpsMatchTheInterpreter) {
  std::vector<uint32_t> w = words();
  std::mt19937 rng(99);
  int bad = 0;
  for (int k = 0; k < 30000; ++k) {
    uint32_t a = w[rng() % w.size()], b = w[rng() % w.size()];
    float x = F(a), y = F(b);
    auto check = [&](const char* op, uint32_t got, uint32_t want) {
      if (got != want && bad++ < 10)
        ADD_FAILURE() << op << "(0x" << std::hex << a << ", 0x" << b << "): " << got << " vs " << want;
    };
    check("FAdd", fc::FAdd(a, b), U(x + y));
    check("FSub", fc::FSub(a, b), U(x - y));
    check("FMul", fc::FMul(a, b), U(x * y));
    check("FDiv", fc::FDiv(a, b), U(x / y));
    check("FMin", fc::FMin(a, b), U(sem::f_min(x, y)));
    check("FMax", fc::FMax(a, b), U(sem::f_max(x, y)));
    check("FPow", fc::FPow(a, b), U(std::pow(x, y)));
    check("FAtan2", fc::FAtan2(a, b), U(std::atan2(x, y)));
    check("FLt", fc::FLt(a, b), uint32_t(x < y));
    check("FLe", fc::FLe(a, b), uint32_t(x <= y));
    check("FGt", fc::FGt(a, b), uint32_t(x > y));
    check("FGe", fc::FGe(a, b), uint32_t(x >= y));
    check("FEq", fc::FEq(a, b), uint32_t(x == y));
    check("FNe", fc::FNe(a, b), uint32_t(x != y));
    check("IAdd", fc::IAdd(a, b), sem::i_add(a, b));
    check("ISub", fc::ISub(a, b), sem::i_sub(a, b));
    check("IMul", fc::IMul(a, b), sem::i_mul(a, b));
    check("SDiv", fc::SDiv(a, b), uint32_t(sem::s_div(I(a), I(b))));
    check("SMod", fc::SMod(a, b), uint32_t(sem::s_mod(I(a), I(b))));
    check("UDiv", fc::UDiv(a, b), sem::u_div(a, b));
    check("UMod", fc::UMod(a, b), sem::u_mod(a, b));
    check("SMin", fc::SMin(a, b), uint32_t(I(b) < I(a) ? I(b) : I(a)));
    check("SMax", fc::SMax(a, b), uint32_t(I(a) < I(b) ? I(b) : I(a)));
    check("UMin", fc::UMin(a, b), b < a ? b : a);
    check("UMax", fc::UMax(a, b), a < b ? b : a);
    check("Shl", fc::Shl(a, b), sem::shl(a, b));
    check("SShr", fc::SShr(a, b), uint32_t(sem::s_shr(I(a), b)));
    check("UShr", fc::UShr(a, b), sem::u_shr(a, b));
    check("SLt", fc::SLt(a, b), uint32_t(I(a) < I(b)));
    check("SGe", fc::SGe(a, b), uint32_t(I(a) >= I(b)));
    check("ULe", fc::ULe(a, b), uint32_t(a <= b));
    check("UGt", fc::UGt(a, b), uint32_t(a > b));
    check("IEq", fc::IEq(a, b), uint32_t(a == b));
    check("BAnd", fc::BAnd(a, b), uint32_t(a && b));
    check("BOr", fc::BOr(a, b), uint32_t(a || b));
    check("BXor", fc::BXor(a, b), uint32_t((a != 0) != (b != 0)));
    check("BEq", fc::BEq(a, b), uint32_t((a != 0) == (b != 0)));
    check("Select", fc::Select(a & 1u, a, b), (a & 1u) ? a : b);
  }
  EXPECT_EQ(bad, 0);
}

}  // namespace
}  // namespace fragcheck
