// Vector relational functions (GLSL ES 1.00 §8.6, GLSL ES 3.00 §8.6) and the ES 3.00
// floating-point pack/unpack functions (§8.4 of GLSL ES 3.00).
//   lessThan ... notEqual, any, all, not    exact ("correct result", A2); a subnormal input
//                                          may be flushed, a zero's sign ignored
//   packSnorm2x16    round(clamp(c, -1, 1) * 32767.0): the product correctly rounded (either
//                    neighbour), round() may go either way on a .5 tie
//   packUnorm2x16    round(clamp(c, 0, 1) * 65535.0), likewise
//   unpackSnorm2x16  clamp(f / 32767.0, -1, 1);  unpackUnorm2x16  f / 65535.0: 2.5 ULP divisions
//   packHalf2x16     a correctly rounded conversion to binary16 (either neighbour: the rounding
//                    mode is undefined); past the binary16 range +-inf or +-max (GLSL ES 3.00
//                    §4.5.2 lets conversions clamp either way); subnormal halves may be flushed
//   unpackHalf2x16   exact (every binary16 value is a binary32 value)
// The binary16 encoder and decoder below are written from the IEEE definition, independently
// of the engine's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/support/precision.h"

namespace fragcheck::testing {
namespace {

using V = std::vector<double>;
const char* kSwz[5] = {"", ".x", ".xy", ".xyz", ""};
constexpr float kInf = std::numeric_limits<float>::infinity();

// ---- relational --------------------------------------------------------------------------------

template <class T>
bool compare(const std::string& fn, T x, T y) {
  if (fn == "lessThan") return x < y;
  if (fn == "lessThanEqual") return x <= y;
  if (fn == "greaterThan") return x > y;
  if (fn == "greaterThanEqual") return x >= y;
  if (fn == "equal") return x == y;
  return x != y;
}

const char* const kRelational[] = {"lessThan", "lessThanEqual", "greaterThan", "greaterThanEqual", "equal", "notEqual"};

TEST(BuiltinRelational, FloatVectors) {
  std::vector<float> vals = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 1e-40f, -1e-40f, 1e30f, kInf, -kInf, 1.0000001f, 0.99999994f};
  auto p = all_pairs(vals, vals);
  std::vector<Word4> av = pack_floats(p[0]), bv = pack_floats(p[1]);
  for (Lang lang : {Lang::kEs100, Lang::kEs300})
    for (const char* fn : kRelational)
      for (int n = 2; n <= 4; ++n) {
        Kernel k;
        k.lang = lang;
        k.args = {"vec4", "vec4"};
        k.body = std::string("r0") + (n == 4 ? "" : kSwz[n]) + " = vec" + std::to_string(n) + "(" + fn + "(a" + kSwz[n] + ", b" + kSwz[n] + "));";
        KernelResult r = run_kernel(k, {av, bv});
        ASSERT_TRUE(r.ok) << r.log;
        Checker chk(std::string(lang_name(lang)) + " " + k.body);
        for (size_t i = 0; i < av.size(); ++i)
          for (int c = 0; c < n; ++c) {
            float x = float_of(av[i][c]), y = float_of(bv[i][c]);
            chk.expect(r.f(i, c), over_variants({x, y}, [&](const V& v) { return Allowed(Interval(compare(fn, v[0], v[1]) ? 1.0 : 0.0)); }),
                       std::string(fn) + args_str({x, y}));
          }
      }
}

TEST(BuiltinRelational, IntAndUintVectors) {
  std::vector<int32_t> is = {0, 1, -1, 2, INT32_MAX, INT32_MIN, 65536, -65536, 7};
  std::vector<Word4> av, bv;
  std::vector<uint32_t> flat_a, flat_b;
  for (int32_t x : is)
    for (int32_t y : is) {
      flat_a.push_back(uint32_t(x));
      flat_b.push_back(uint32_t(y));
    }
  av = pack_words(flat_a);
  bv = pack_words(flat_b);
  for (Lang lang : {Lang::kEs100, Lang::kEs300})
    for (const char* type : {"ivec", "uvec"}) {
      if (lang == Lang::kEs100 && std::string(type) == "uvec") continue;
      for (const char* fn : kRelational)
        for (int n = 2; n <= 4; ++n) {
          Kernel k;
          k.lang = lang;
          k.args = {std::string(type) + "4", std::string(type) + "4"};
          k.body = std::string("r0") + (n == 4 ? "" : kSwz[n]) + " = vec" + std::to_string(n) + "(" + fn + "(a" + kSwz[n] + ", b" + kSwz[n] + "));";
          std::vector<Word4> a = av, b = bv;
          if (lang == Lang::kEs100)  // ES 1.00 ints are only promised +-2^16
            for (auto* w : {&a, &b})
              for (Word4& x : *w)
                for (uint32_t& c : x) c = uint32_t(int32_t(c) % 65536);
          KernelResult r = run_kernel(k, {a, b});
          ASSERT_TRUE(r.ok) << r.log;
          Checker chk(std::string(lang_name(lang)) + " " + k.body);
          bool is_u = type[0] == 'u';
          for (size_t i = 0; i < a.size(); ++i)
            for (int c = 0; c < n; ++c) {
              bool want = is_u ? compare(fn, a[i][c], b[i][c]) : compare(fn, int32_t(a[i][c]), int32_t(b[i][c]));
              chk.expect(r.f(i, c), Interval(want ? 1.0 : 0.0), std::string(fn) + " " + std::to_string(int32_t(a[i][c])) + ", " + std::to_string(int32_t(b[i][c])));
            }
        }
    }
}

TEST(BuiltinRelational, BoolVectorsAnyAllNot) {
  std::vector<Word4> av, bv;
  for (int m = 0; m < 256; ++m) {
    av.push_back(iv(m & 1, (m >> 1) & 1, (m >> 2) & 1, (m >> 3) & 1));
    bv.push_back(iv((m >> 4) & 1, (m >> 5) & 1, (m >> 6) & 1, (m >> 7) & 1));
  }
  for (Lang lang : {Lang::kEs100, Lang::kEs300})
    for (int n = 2; n <= 4; ++n) {
      std::string s = kSwz[n], bt = "bvec" + std::to_string(n);
      Kernel k;
      k.lang = lang;
      k.args = {"ivec4", "ivec4"};
      k.outputs = 2;
      k.body = bt + " x = " + bt + "(a" + s + "), y = " + bt + "(b" + s + ");\n" +
               "r0.x = float(any(x)); r0.y = float(all(x)); r0.z = float(equal(x, y) == not(notEqual(x, y)));\n" +
               "r0.w = float(not(x) == " + bt + "(ivec" + std::to_string(n) + "(1) - a" + s + "));\n";
      k.body += "r1" + (n == 4 ? std::string() : s) + " = vec" + std::to_string(n) + "(equal(x, y));";
      KernelResult r = run_kernel(k, {av, bv});
      ASSERT_TRUE(r.ok) << r.log;
      Checker chk(std::string(lang_name(lang)) + " bvec" + std::to_string(n) + " any/all/not/equal");
      for (size_t i = 0; i < av.size(); ++i) {
        bool any = false, all = true;
        for (int c = 0; c < n; ++c) {
          any = any || av[i][c];
          all = all && av[i][c];
        }
        std::string in = "mask " + std::to_string(i);
        chk.expect(r.f(i, 0), Interval(any ? 1.0 : 0.0), "any " + in);
        chk.expect(r.f(i, 1), Interval(all ? 1.0 : 0.0), "all " + in);
        chk.expect(r.f(i, 2), Interval(1.0), "equal == not(notEqual) " + in);
        chk.expect(r.f(i, 3), Interval(1.0), "not " + in);
        for (int c = 0; c < n; ++c) chk.expect(r.f(i, c, 1), Interval(av[i][c] == bv[i][c] ? 1.0 : 0.0), "equal(bvec) " + in);
      }
    }
}

// ---- packing -----------------------------------------------------------------------------------

/// round() of every value the correctly rounded product x * scale may take.
std::vector<int> rounded_products(double x, double scale) {
  Interval p = Interval(x) * Interval(scale);
  std::vector<int> out;
  for (double v : {p.lo, p.hi}) {
    double f = std::floor(v);
    if (v - f == 0.5) {
      out.push_back(int(f));
      out.push_back(int(f) + 1);
    } else {
      out.push_back(int(v - f < 0.5 ? f : f + 1));
    }
  }
  return out;
}

std::vector<float> pack_inputs() {
  std::vector<float> v = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 2.0f, -2.0f, 1e-40f, 1e-5f, -1e-5f, 0.99999994f,
                          kInf, -kInf, 0.333333f, -0.7f, 1.0f / 65535, 1.5f / 65535, 0.5f / 32767, -1.5f / 32767, 100.0f};
  for (float x : random_floats(100, -1.2f, 1.2f, 77)) v.push_back(x);
  return v;
}

TEST(BuiltinPacking, PackSnormUnorm2x16) {
  std::vector<float> xs = pack_inputs();
  std::vector<Word4> av;
  for (size_t k = 0; k + 1 < xs.size(); ++k) av.push_back(fv(xs[k], xs[xs.size() - 1 - k]));
  Kernel k;
  k.outputs = 1;
  k.body = "r0.x = uintBitsToFloat(packSnorm2x16(a.xy)); r0.y = uintBitsToFloat(packUnorm2x16(a.xy));";
  KernelResult r = run_kernel(k, {av});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("packSnorm2x16 / packUnorm2x16");
  for (size_t i = 0; i < av.size(); ++i) {
    for (int half = 0; half < 2; ++half) {
      float x = float_of(av[i][half]);
      std::string in = args_str({float_of(av[i][0]), float_of(av[i][1])}) + " half " + std::to_string(half);
      int got_s = int16_t(r.u(i, 0) >> (16 * half));
      int got_u = int((r.u(i, 1) >> (16 * half)) & 0xffffu);
      auto accept = [&](const std::vector<int>& ok, int got) { return std::find(ok.begin(), ok.end(), got) != ok.end(); };
      std::vector<int> ok_s, ok_u;
      for (float xv : {x, flush(x)}) {
        for (int v : rounded_products(std::clamp(double(xv), -1.0, 1.0), 32767.0)) ok_s.push_back(v);
        for (int v : rounded_products(std::clamp(double(xv), 0.0, 1.0), 65535.0)) ok_u.push_back(v);
      }
      chk.expect_true(accept(ok_s, got_s), "packSnorm2x16" + in + " -> " + std::to_string(got_s) + ", want " + std::to_string(ok_s[0]));
      chk.expect_true(accept(ok_u, got_u), "packUnorm2x16" + in + " -> " + std::to_string(got_u) + ", want " + std::to_string(ok_u[0]));
    }
  }
}

TEST(BuiltinPacking, UnpackSnormUnorm2x16) {
  std::vector<uint32_t> hs = {0x0000, 0x0001, 0xffff, 0x7fff, 0x8000, 0x8001, 0x3039, 0xcfc7, 0x4000, 0xc000, 0x0100, 0xfeff};
  std::vector<Word4> av;
  for (uint32_t lo : hs)
    for (uint32_t hi : hs) av.push_back(uv(lo | (hi << 16)));
  Kernel k;
  k.args = {"uvec4"};
  k.body = "r0.xy = unpackSnorm2x16(a.x); r0.zw = unpackUnorm2x16(a.x);";
  KernelResult r = run_kernel(k, {av});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("unpackSnorm2x16 / unpackUnorm2x16");
  for (size_t i = 0; i < av.size(); ++i)
    for (int half = 0; half < 2; ++half) {
      uint32_t h = (av[i][0] >> (16 * half)) & 0xffffu;
      char in[32];
      std::snprintf(in, sizeof in, "0x%08x half %d", av[i][0], half);
      chk.expect(r.f(i, half), clamp_iv(Interval(double(int16_t(h))) / Interval(32767.0), -1.0, 1.0), std::string("unpackSnorm2x16 ") + in);
      chk.expect(r.f(i, 2 + half), Interval(double(h)) / Interval(65535.0), std::string("unpackUnorm2x16 ") + in);
    }
}

/// Bits of a value exactly representable in binary16 (normal, subnormal, zero or inf).
uint32_t half_bits(double v) {
  uint32_t sign = std::signbit(v) ? 0x8000u : 0u;
  v = std::fabs(v);
  if (std::isinf(v)) return sign | 0x7c00u;
  if (v == 0) return sign;
  int e = std::ilogb(v);
  if (e < -14) return sign | uint32_t(v / std::ldexp(1.0, -24));  // subnormal: m * 2^-24
  uint32_t m = uint32_t(v / std::ldexp(1.0, e - 10)) - 1024u;
  return sign | (uint32_t(e + 15) << 10) | m;
}
double half_value(uint32_t h) {
  double s = (h & 0x8000u) ? -1 : 1;
  int e = int((h >> 10) & 0x1fu);
  int m = int(h & 0x3ffu);
  if (e == 31) return m ? std::nan("") : s * std::numeric_limits<double>::infinity();
  if (e == 0) return s * std::ldexp(double(m), -24);
  return s * std::ldexp(1024.0 + m, e - 25);
}
/// The binary16 encodings a conversion of x may produce.
std::vector<uint32_t> half_candidates(double x) {
  std::vector<uint32_t> out;
  if (std::isinf(x)) return {half_bits(x)};
  double a = std::fabs(x);
  if (a > 65504.0) {  // beyond the largest half: rounding may still land on it, or +-inf
    if (a < 65520.0) out.push_back(half_bits(std::copysign(65504.0, x)));
    out.push_back(half_bits(std::copysign(65504.0, x)));  // clamping to +-max is allowed too
    out.push_back(half_bits(std::copysign(std::numeric_limits<double>::infinity(), x)));
    return out;
  }
  double step = a < std::ldexp(1.0, -14) ? std::ldexp(1.0, -24) : std::ldexp(1.0, std::ilogb(a) - 10);
  double lo = std::floor(a / step) * step, hi = std::ceil(a / step) * step;
  for (double v : {lo, hi}) out.push_back(half_bits(std::copysign(v, x)));
  if (a < std::ldexp(1.0, -14)) {  // subnormal results may be flushed
    out.push_back(half_bits(std::copysign(0.0, x)));
    out.push_back(half_bits(0.0));
  }
  if (x == 0) out.push_back(half_bits(-x));  // the sign of a zero may be either
  return out;
}

TEST(BuiltinPacking, PackHalf2x16) {
  std::vector<float> xs = pack_inputs();
  for (float x : {65504.0f, 65519.0f, 65520.0f, 1e6f, -1e6f, 6.1035156e-05f, 6.0e-05f, 5.9604645e-08f, 2.9802322e-08f,
                  2.98023259e-08f, 1e-10f, 1.0009766f, 1.00048828125f, 1.00146484375f, 2049.0f, 2051.0f, 0.1f, -3.14159f})
    xs.push_back(x);
  std::vector<Word4> av;
  for (size_t k = 0; k < xs.size(); ++k) av.push_back(fv(xs[k], xs[(k * 7 + 3) % xs.size()]));
  Kernel k;
  k.body = "r0.x = uintBitsToFloat(packHalf2x16(a.xy));";
  KernelResult r = run_kernel(k, {av});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("packHalf2x16");
  for (size_t i = 0; i < av.size(); ++i)
    for (int half = 0; half < 2; ++half) {
      float x = float_of(av[i][half]);
      uint32_t got = (r.u(i, 0) >> (16 * half)) & 0xffffu;
      std::vector<uint32_t> ok = half_candidates(x);
      if (is_subnormal(x))
        for (uint32_t h : half_candidates(flush(x))) ok.push_back(h);
      char buf[64];
      std::snprintf(buf, sizeof buf, " -> 0x%04x, want 0x%04x", got, ok[0]);
      chk.expect_true(std::find(ok.begin(), ok.end(), got) != ok.end(), "packHalf2x16 " + describe(x) + " half " + std::to_string(half) + buf);
    }
}

TEST(BuiltinPacking, PackHalfTiesCandidatesAreBothNeighbours) {
  // 1 + 2^-11 lies halfway between two binary16 values: both are accepted, nothing else.
  std::vector<uint32_t> c = half_candidates(1.00048828125);
  EXPECT_NE(std::find(c.begin(), c.end(), 0x3c00u), c.end());
  EXPECT_NE(std::find(c.begin(), c.end(), 0x3c01u), c.end());
  EXPECT_EQ(std::find(c.begin(), c.end(), 0x3c02u), c.end());
  EXPECT_EQ(half_value(half_bits(-2.5)), -2.5);
}

TEST(BuiltinPacking, UnpackHalf2x16Exact) {
  // every binary16 encoding, two per case
  std::vector<Word4> av;
  for (uint32_t h = 0; h < 0x10000u; h += 2) av.push_back(uv(h | ((h + 1) << 16)));
  Kernel k;
  k.args = {"uvec4"};
  k.body = "r0.xy = unpackHalf2x16(a.x);";
  KernelResult r = run_kernel(k, {av});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("unpackHalf2x16");
  for (size_t i = 0; i < av.size(); ++i)
    for (int half = 0; half < 2; ++half) {
      uint32_t h = (av[i][0] >> (16 * half)) & 0xffffu;
      double want = half_value(h);
      float got = r.f(i, half);
      char in[32];
      std::snprintf(in, sizeof in, "0x%04x", h);
      if (std::isnan(want)) chk.expect_true(std::isnan(got), std::string("unpackHalf2x16 NaN ") + in + " -> " + describe(got));
      else chk.expect(got, Interval(want), std::string("unpackHalf2x16 ") + in);
    }
}

TEST(BuiltinPacking, RoundTrips) {
  // unpack(pack(v)) within the quantization step: a second, looser view of the same functions
  std::vector<float> xs = random_floats(256, -1.0f, 1.0f, 99);
  Kernel k;
  k.body = R"(r0.xy = unpackSnorm2x16(packSnorm2x16(a.xy));
r0.zw = unpackUnorm2x16(packUnorm2x16(abs(a.zw)));)";
  std::vector<Word4> av = pack_floats(xs);
  KernelResult r = run_kernel(k, {av});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("pack/unpack round trips");
  for (size_t i = 0; i < av.size(); ++i)
    for (int c = 0; c < 4; ++c) {
      double x = float_of(av[i][c]);
      if (c >= 2) x = std::fabs(x);
      double step = c < 2 ? 1.0 / 32767 : 1.0 / 65535;
      chk.expect(r.f(i, c), Interval(x - 0.5 * step - 1e-7, x + 0.5 * step + 1e-7), "round trip " + describe(float(x)));
    }
}

}  // namespace
}  // namespace fragcheck::testing
