// Common functions: GLSL ES 1.00 §8.3 and GLSL ES 3.00 §8.3, evaluated by the interpreter on
// uniform inputs and checked against double references within the highp precision of
// GLSL ES 3.00 §4.5.1 (SPEC-NOTES A2). abs, sign, floor, trunc, round, roundEven, ceil, min,
// max, clamp, step, the bit casts and isnan/isinf are exact (dEQP treats them the same, A3);
// fract, mod, mix and smoothstep inherit the errors of their defining equations, which are
// evaluated on binary32 intervals (tests/support/precision.h).
#include <gtest/gtest.h>

#include <cfloat>
#include <climits>
#include <cmath>
#include <limits>

#include "tests/support/precision.h"

namespace fragcheck::testing {
namespace {

using V = std::vector<double>;
constexpr float kInf = std::numeric_limits<float>::infinity();
const float kDenorm = 1e-40f;  // subnormal: may be flushed to 0

/// Values around the integers and halves that rounding functions distinguish, plus zeros,
/// subnormals, values at and past 2^23 (no fraction bits left) and large magnitudes.
std::vector<float> rounding_inputs() {
  std::vector<float> v = {0.0f, -0.0f, 0.5f, -0.5f, 1.5f, -1.5f, 2.5f, -2.5f, 3.5f, -3.5f, 1.0f, -1.0f,
                          0.49999997f, -0.49999997f, 0.50000006f, -0.50000006f, 1e-8f, -1e-8f,
                          kDenorm, -kDenorm, 3.7f, -3.7f, 1000000.5f, -1000000.5f, 8388607.5f,
                          -8388607.5f, 8388608.0f, -8388609.0f, 16777216.0f, 1e20f, -1e20f,
                          123.456f, -0.999999f, 0.999999f, FLT_MAX, -FLT_MAX, 1e-30f, -4.25f};
  for (int k = -40; k <= 40; ++k) v.push_back(float(k) * 0.25f + 0.125f * float(k % 3));
  return v;
}

Allowed exact(double v) { return Interval(v); }

// ---- exact functions ------------------------------------------------------------------------

TEST(BuiltinCommon, AbsSignFloorCeilExact) {
  std::vector<float> xs = rounding_inputs();
  xs.push_back(kInf);
  xs.push_back(-kInf);  // IEEE results, which A2 requires for infinities
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "abs(%a)", {xs}, [](const V& a) { return exact(std::fabs(a[0])); });
    check_componentwise(lang, "sign(%a)", {xs}, [](const V& a) { return exact(a[0] > 0 ? 1.0 : a[0] < 0 ? -1.0 : 0.0); });
    check_componentwise(lang, "floor(%a)", {xs}, [](const V& a) { return exact(std::floor(a[0])); });
    check_componentwise(lang, "ceil(%a)", {xs}, [](const V& a) { return exact(std::ceil(a[0])); });
  }
}

TEST(BuiltinCommon, TruncRoundRoundEvenExact) {
  std::vector<float> xs = rounding_inputs();
  xs.push_back(kInf);
  xs.push_back(-kInf);
  check_componentwise(Lang::kEs300, "trunc(%a)", {xs}, [](const V& a) { return exact(std::trunc(a[0])); });
  // round: "a fractional part of 0.5 will round in a direction chosen by the implementation"
  check_componentwise(Lang::kEs300, "round(%a)", {xs}, [](const V& a) {
    double f = std::floor(a[0]);
    if (a[0] - f == 0.5) return Allowed(Interval(f)) |= Allowed(Interval(f + 1));
    return exact(a[0] - f < 0.5 ? f : f + 1);
  });
  // roundEven: halves go to the nearest even integer
  check_componentwise(Lang::kEs300, "roundEven(%a)", {xs}, [](const V& a) {
    double f = std::floor(a[0]);
    if (a[0] - f == 0.5) return exact(std::fmod(f, 2.0) == 0 ? f : f + 1);
    return exact(a[0] - f < 0.5 ? f : f + 1);
  });
}

TEST(BuiltinCommon, MinMaxClampFloat) {
  std::vector<float> xs = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 2.5f, -7.25f, 1e30f, -1e30f, kDenorm, 3.0f, kInf, -kInf};
  auto p = all_pairs(xs, xs);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "min(%a, %b)", p, [](const V& a) { return exact(std::min(a[0], a[1])); });
    check_componentwise(lang, "max(%a, %b)", p, [](const V& a) { return exact(std::max(a[0], a[1])); });
    // clamp(x, lo, hi) = min(max(x, lo), hi); undefined for lo > hi
    std::vector<std::vector<float>> t(3);
    for (float x : xs)
      for (float lo : {-1.0f, 0.0f, 0.5f, -1e30f})
        for (float hi : {0.5f, 1.0f, 3.0f}) {
          if (lo > hi) continue;
          t[0].push_back(x);
          t[1].push_back(lo);
          t[2].push_back(hi);
        }
    check_componentwise(lang, "clamp(%a, %b, %c)", t, [](const V& a) { return exact(std::min(std::max(a[0], a[1]), a[2])); });
    // vector-scalar forms: min(genType, float), max(genType, float), clamp(genType, float, float)
    Kernel k;
    k.lang = lang;
    k.args = {"vec4", "vec4"};
    k.body = "r0 = min(a, b.x) + 0.0 * max(a, b.y); r0 = vec4(min(a.xy, b.x), max(a.zw, b.y));";
    k.outputs = 1;
    std::vector<Word4> av, bv;
    for (size_t i = 0; i + 3 < xs.size(); ++i) {
      av.push_back(fv(xs[i], xs[i + 1], xs[i + 2], xs[i + 3]));
      bv.push_back(fv(xs[(i * 5) % xs.size()], xs[(i * 7 + 3) % xs.size()]));
    }
    KernelResult r = run_kernel(k, {av, bv});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk("min/max(vec, float)");
    for (size_t i = 0; i < av.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        float x = float_of(av[i][c]), s = float_of(bv[i][c < 2 ? 0 : 1]);
        chk.expect(r.f(i, c), over_variants({x, s}, [&](const V& v) { return exact(c < 2 ? std::min(v[0], v[1]) : std::max(v[0], v[1])); }),
                   args_str({x, s}));
      }
    k.body = "r0 = clamp(a, b.x, b.y);";
    for (auto& w : bv)
      if (float_of(w[0]) > float_of(w[1])) std::swap(w[0], w[1]);
    r = run_kernel(k, {av, bv});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk2("clamp(vec, float, float)");
    for (size_t i = 0; i < av.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        float x = float_of(av[i][c]), lo = float_of(bv[i][0]), hi = float_of(bv[i][1]);
        chk2.expect(r.f(i, c), over_variants({x, lo, hi}, [](const V& v) { return exact(std::min(std::max(v[0], v[1]), v[2])); }),
                    args_str({x, lo, hi}));
      }
  }
}

TEST(BuiltinCommon, IntegerAbsSignMinMaxClamp) {
  // ES 3.00 integer overloads; all exact. abs(INT_MIN) has no representable result and is not
  // checked beyond running without a crash.
  std::vector<int32_t> is = {0, 1, -1, 7, -7, 100000, -100000, INT_MAX, INT_MIN + 1, 65536, -65537, 2, -3};
  std::vector<Word4> av, bv, cv;
  for (size_t i = 0; i < is.size(); ++i)
    for (size_t j = 0; j < is.size(); j += 2) {
      int32_t lo = std::min(is[j], is[(j + 3) % is.size()]), hi = std::max(is[j], is[(j + 3) % is.size()]);
      av.push_back(iv(is[i], is[j], is[i], is[j]));
      bv.push_back(iv(is[j], is[i], lo, lo));
      cv.push_back(iv(hi, hi, hi, hi));
    }
  Kernel k;
  k.args = {"ivec4", "ivec4", "ivec4"};
  k.outputs = 4;
  k.body = R"(r0 = intBitsToFloat(ivec4(abs(a.x), sign(a.y), abs(a.zw)));
r1 = intBitsToFloat(ivec4(sign(a.zw), min(a.x, b.x), max(a.y, b.y)));
r2 = intBitsToFloat(clamp(a, b, c));
r3 = intBitsToFloat(ivec4(min(a.xy, b.z), max(a.zw, b.w)) + clamp(a, b.z, c.x) * 0);)";
  KernelResult r = run_kernel(k, {av, bv, cv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("int abs/sign/min/max/clamp");
  auto sgn = [](int32_t x) { return x > 0 ? 1 : x < 0 ? -1 : 0; };
  for (size_t i = 0; i < av.size(); ++i) {
    int32_t a[4], b[4], c[4];
    for (int q = 0; q < 4; ++q) a[q] = int32_t(av[i][q]), b[q] = int32_t(bv[i][q]), c[q] = int32_t(cv[i][q]);
    std::string in = "a=" + std::to_string(a[0]) + "," + std::to_string(a[1]) + " b=" + std::to_string(b[0]) + "," + std::to_string(b[1]);
    int32_t want0[4] = {std::abs(a[0]), sgn(a[1]), std::abs(a[2]), std::abs(a[3])};
    int32_t want1[4] = {sgn(a[2]), sgn(a[3]), std::min(a[0], b[0]), std::max(a[1], b[1])};
    int32_t want3[4] = {std::min(a[0], b[2]), std::min(a[1], b[2]), std::max(a[2], b[3]), std::max(a[3], b[3])};
    for (int q = 0; q < 4; ++q) {
      chk.expect_bits(r.u(i, q, 0), uint32_t(want0[q]), in);
      chk.expect_bits(r.u(i, q, 1), uint32_t(want1[q]), in);
      chk.expect_bits(r.u(i, q, 2), uint32_t(std::min(std::max(a[q], b[q]), c[q])), in);
      chk.expect_bits(r.u(i, q, 3), uint32_t(want3[q]), in);
    }
  }
  k.args = {"ivec4"};
  k.outputs = 1;
  k.body = "r0 = intBitsToFloat(abs(a) + sign(a));";  // INT_MIN: undefined, must not crash
  EXPECT_TRUE(run_kernel(k, {{iv(INT_MIN, INT_MIN, 0, 1)}}).ok);
}

TEST(BuiltinCommon, UintMinMaxClamp) {
  std::vector<uint32_t> us = {0u, 1u, 2u, 0x7fffffffu, 0x80000000u, 0xffffffffu, 12345u, 0xfffffffeu};
  std::vector<Word4> av, bv, cv;
  for (uint32_t x : us)
    for (uint32_t y : us) {
      uint32_t lo = std::min(y, us[(y * 3u) % us.size()]), hi = std::max(y, us[(y * 3u) % us.size()]);
      av.push_back(uv(x, y, x, y));
      bv.push_back(uv(y, x, lo, lo));
      cv.push_back(uv(hi, hi, hi, hi));
    }
  Kernel k;
  k.args = {"uvec4", "uvec4", "uvec4"};
  k.outputs = 3;
  k.body = R"(r0 = uintBitsToFloat(uvec4(min(a.x, b.x), max(a.y, b.y), min(a.zw, b.z)));
r1 = uintBitsToFloat(clamp(a, b, c));
r2 = uintBitsToFloat(clamp(a, b.z, c.w) + uvec4(max(a.xy, b.w), 0u, 0u) * 0u);)";
  KernelResult r = run_kernel(k, {av, bv, cv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("uint min/max/clamp");
  for (size_t i = 0; i < av.size(); ++i) {
    const Word4 &a = av[i], &b = bv[i], &c = cv[i];
    std::string in = "a=" + std::to_string(a[0]) + "," + std::to_string(a[1]);
    uint32_t want0[4] = {std::min(a[0], b[0]), std::max(a[1], b[1]), std::min(a[2], b[2]), std::min(a[3], b[2])};
    for (int q = 0; q < 4; ++q) {
      chk.expect_bits(r.u(i, q, 0), want0[q], in);
      chk.expect_bits(r.u(i, q, 1), std::min(std::max(a[q], b[q]), c[q]), in);
      chk.expect_bits(r.u(i, q, 2), std::min(std::max(a[q], b[2]), c[3]), in);
    }
  }
}

TEST(BuiltinCommon, StepExact) {
  // step(edge, x) = x < edge ? 0 : 1, exact; also the step(float, genType) form
  std::vector<float> xs = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 0.49999997f, 0.50000006f, kDenorm, -kDenorm, 1e30f, -kInf, kInf};
  auto p = all_pairs(xs, xs);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "step(%a, %b)", p, [](const V& a) { return exact(a[1] < a[0] ? 0.0 : 1.0); });
    Kernel k;
    k.lang = lang;
    k.args = {"vec4", "vec4"};
    k.body = "r0 = step(b.x, a);";
    std::vector<Word4> av = pack_floats(p[1]), bv;
    for (size_t i = 0; i < av.size(); ++i) bv.push_back(fv(xs[i % xs.size()]));
    KernelResult r = run_kernel(k, {av, bv});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk("step(float, vec4)");
    for (size_t i = 0; i < av.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        float e = float_of(bv[i][0]), x = float_of(av[i][c]);
        chk.expect(r.f(i, c), over_variants({e, x}, [](const V& v) { return exact(v[1] < v[0] ? 0.0 : 1.0); }), args_str({e, x}));
      }
  }
}

// ---- functions with inherited error --------------------------------------------------------

TEST(BuiltinCommon, FractInheritsFromXMinusFloor) {
  // fract(x) = x - floor(x): floor is exact, the subtraction correctly rounded. For tiny
  // negative x that rounds to 1.0, which the defining equation allows.
  std::vector<float> xs = rounding_inputs();
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "fract(%a)", {xs}, [](const V& a) {
      if (std::fabs(a[0]) > 1e30) return Allowed(Interval(0.0));
      return Allowed(Interval(a[0]) - floor_iv(a[0]));
    });
  }
}

/// mod(x, y) = x - y * floor(x / y): the division has 2.5 ULP, so floor may land on either
/// integer next to x / y; each gives its own correctly rounded x - y * n.
Allowed mod_ref(double x, double y) {
  Interval q = Interval(x) / Interval(y);
  Interval f = floor_iv(q);
  if (f.hi - f.lo > 4) return Allowed::anything();  // |x / y| beyond 2^24: no useful bound
  Allowed out;
  for (double n = f.lo; n <= f.hi; ++n) out |= Interval(x) - Interval(y) * Interval(n);
  return out;
}

TEST(BuiltinCommon, ModInheritsFromDefinition) {
  std::vector<float> xs = {0.0f, 5.5f, -5.5f, 3.0f, -3.0f, 1e-3f, -1e-3f, 100.25f, -100.25f, 7.0f, 0.3f, 1e6f, -2.6f, 1.0f};
  std::vector<float> ys = {1.3f, -1.3f, 1.0f, 0.25f, 3.0f, -3.0f, 1e-3f, 0.1f, 2.6f, 7.0f, -0.5f};
  auto p = all_pairs(xs, ys);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "mod(%a, %b)", p, [](const V& a) { return mod_ref(a[0], a[1]); });
    // mod(genType, float)
    Kernel k;
    k.lang = lang;
    k.args = {"vec4", "vec4"};
    k.body = "r0 = mod(a, b.x);";
    std::vector<Word4> av = pack_floats(p[0]), bv;
    for (size_t i = 0; i < av.size(); ++i) bv.push_back(fv(ys[i % ys.size()]));
    KernelResult r = run_kernel(k, {av, bv});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk("mod(vec4, float)");
    for (size_t i = 0; i < av.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        float x = float_of(av[i][c]), y = float_of(bv[i][0]);
        chk.expect(r.f(i, c), over_variants({x, y}, [](const V& v) { return mod_ref(v[0], v[1]); }), args_str({x, y}));
      }
  }
}

TEST(BuiltinCommon, ModfExact) {
  // modf(x, out i): i = trunc(x), result x - i, both with the sign of x. The difference is
  // exact in binary32 (Sterbenz for |x| >= 1, x itself below), so no rounding is allowed.
  std::vector<float> xs = rounding_inputs();
  Kernel k;
  k.outputs = 4;
  k.body = R"(highp vec4 ip; r0 = modf(a, ip); r1 = ip;
highp float s; r2.x = modf(a.x, s); r3.x = s;
highp vec2 v2; r2.yz = modf(a.yz, v2); r3.yz = v2;
highp vec3 v3; r2.w = modf(a.xyw, v3).z; r3.w = v3.z;)";
  std::vector<Word4> av = pack_floats(xs);
  KernelResult r = run_kernel(k, {av});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("modf");
  for (size_t n = 0; n < xs.size(); ++n) {
    size_t i = n / 4;
    int c = int(n % 4);
    float x = xs[n];
    auto frac = over_variants({x}, [](const V& v) { return exact(v[0] - std::trunc(v[0])); });
    auto whole = over_variants({x}, [](const V& v) { return exact(std::trunc(v[0])); });
    chk.expect(r.f(i, c, 0), frac, "modf" + args_str({x}));
    chk.expect(r.f(i, c, 1), whole, "modf ip" + args_str({x}));
    chk.expect(r.f(i, c, 2), frac, "modf (float/vec2/vec3)" + args_str({x}));
    chk.expect(r.f(i, c, 3), whole, "modf ip (float/vec2/vec3)" + args_str({x}));
    if (x != 0 && std::isfinite(x)) {  // the result carries the sign of x (0 may be either zero)
      float f = r.f(i, c, 0);
      chk.expect_true(f == 0 || std::signbit(f) == std::signbit(x), "modf sign of " + describe(x) + " -> " + describe(f));
    }
  }
}

/// mix(x, y, a) = x * (1 - a) + y * a. Like dEQP, also accept the algebraically equal
/// x + (y - x) * a (A3); each evaluated with correctly rounded operations.
Allowed mix_ref(double x, double y, double a) {
  Allowed r = (Interval(x) * (Interval(1.0) - Interval(a))) + Interval(y) * Interval(a);
  r |= Interval(x) + (Interval(y) - Interval(x)) * Interval(a);
  return r;
}

TEST(BuiltinCommon, MixFloatInheritsFromDefinition) {
  std::vector<std::vector<float>> t(3);
  std::vector<float> xs = {0.0f, 1.0f, -1.0f, 0.3f, 1e6f, -2.5f, 7.125f};
  std::vector<float> as = {0.0f, 1.0f, 0.5f, 0.25f, 0.3f, 0.999f, -0.5f, 2.0f, 1e-3f};
  for (float x : xs)
    for (float y : xs)
      for (float a : as) {
        t[0].push_back(x);
        t[1].push_back(y);
        t[2].push_back(a);
      }
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "mix(%a, %b, %c)", t, [](const V& v) { return mix_ref(v[0], v[1], v[2]); });
    Kernel k;  // mix(genType, genType, float)
    k.lang = lang;
    k.args = {"vec4", "vec4", "vec4"};
    k.body = "r0 = mix(a, b, c.x);";
    std::vector<Word4> av = pack_floats(t[0]), bv = pack_floats(t[1]), cv;
    for (size_t i = 0; i < av.size(); ++i) cv.push_back(fv(as[i % as.size()]));
    KernelResult r = run_kernel(k, {av, bv, cv});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk("mix(vec4, vec4, float)");
    for (size_t i = 0; i < av.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        float x = float_of(av[i][c]), y = float_of(bv[i][c]), a = float_of(cv[i][0]);
        chk.expect(r.f(i, c), over_variants({x, y, a}, [](const V& v) { return mix_ref(v[0], v[1], v[2]); }), args_str({x, y, a}));
      }
  }
}

TEST(BuiltinCommon, MixBoolSelectsExactly) {
  // mix(x, y, bvec a): components of y where a is true, of x where false; no arithmetic, so
  // even infinities and NaN payloads of the unselected side do not leak.
  Kernel k;
  k.args = {"vec4", "vec4", "ivec4"};
  k.outputs = 2;
  k.body = R"(bvec4 s = notEqual(c, ivec4(0));
r0 = mix(a, b, s);
r1 = vec4(mix(a.x, b.x, s.x), mix(a.yz, b.yz, s.yz), mix(a.xyw, b.xyw, s.xyw).z);)";
  std::vector<Word4> av, bv, cv;
  float vals[] = {1.5f, -2.0f, kInf, -0.0f, 1e-40f, 3.0f};
  for (int m = 0; m < 16; ++m) {
    av.push_back(fv(vals[m % 6], vals[(m + 1) % 6], vals[(m + 2) % 6], vals[(m + 3) % 6]));
    bv.push_back(fv(-7.0f, std::nanf(""), 11.0f, 0.25f));
    cv.push_back(iv(m & 1, (m >> 1) & 1, (m >> 2) & 1, (m >> 3) & 1));
  }
  KernelResult r = run_kernel(k, {av, bv, cv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("mix(bvec)");
  for (size_t i = 0; i < av.size(); ++i)
    for (int c = 0; c < 4; ++c) {
      uint32_t want = cv[i][c] ? bv[i][c] : av[i][c];
      chk.expect_bits(r.u(i, c, 0), want, "mask " + std::to_string(i) + " component " + std::to_string(c));
      chk.expect_bits(r.u(i, c, 1), want, "mask " + std::to_string(i) + " component " + std::to_string(c) + " (float/vec2/vec3)");
    }
}

/// smoothstep as dEQP expands it (A3): t = clamp((x - e0) / (e1 - e0), 0, 1); t * t * (3 - 2 t).
Allowed smoothstep_ref(double e0, double e1, double x) {
  Interval t = clamp_iv((Interval(x) - Interval(e0)) / (Interval(e1) - Interval(e0)), 0.0, 1.0);
  return (t * t) * (Interval(3.0) - Interval(2.0) * t);
}

TEST(BuiltinCommon, SmoothstepInheritsFromDefinition) {
  // undefined for e0 >= e1, so only e0 < e1 is checked
  std::vector<std::vector<float>> t(3);
  std::vector<std::pair<float, float>> edges = {{0, 1}, {-1, 1}, {0.25f, 0.75f}, {-100, 300}, {1e-3f, 2e-3f}, {2, 2.5f}};
  for (auto [e0, e1] : edges)
    for (int k = -3; k <= 13; ++k) {
      t[0].push_back(e0);
      t[1].push_back(e1);
      t[2].push_back(e0 + (e1 - e0) * float(k) / 10.0f);
    }
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "smoothstep(%a, %b, %c)", t, [](const V& v) { return smoothstep_ref(v[0], v[1], v[2]); });
    Kernel k;  // smoothstep(float, float, genType)
    k.lang = lang;
    k.args = {"vec4", "vec4"};
    k.body = "r0 = smoothstep(b.x, b.y, a);";
    std::vector<Word4> av = pack_floats(t[2]), bv;
    for (size_t i = 0; i < av.size(); ++i) bv.push_back(fv(t[0][4 * i], t[1][4 * i]));
    KernelResult r = run_kernel(k, {av, bv});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk("smoothstep(float, float, vec4)");
    for (size_t i = 0; i < av.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        float e0 = float_of(bv[i][0]), e1 = float_of(bv[i][1]), x = float_of(av[i][c]);
        chk.expect(r.f(i, c), over_variants({e0, e1, x}, [](const V& v) { return smoothstep_ref(v[0], v[1], v[2]); }), args_str({e0, e1, x}));
      }
  }
}

// ---- ES 3.00 classification and bit casts ---------------------------------------------------

TEST(BuiltinCommon, IsNanIsInf) {
  // fragcheck implements IEEE NaNs and infinities (A2 requires infinities), so a NaN stored in
  // a uniform must be reported by isnan, and only NaNs and infinities are classified.
  std::vector<uint32_t> ws = {0x7fc00000u, 0xffc00000u, 0x7f800001u, 0x7fffffffu, 0x7f800000u, 0xff800000u,
                              0x00000000u, 0x80000000u, 0x00000001u, 0x7f7fffffu, 0xff7fffffu, 0x3f800000u};
  Kernel k;
  k.outputs = 2;
  k.body = R"(r0 = vec4(isnan(a));
r1 = vec4(isinf(a.x), isinf(a.yz), isinf(a.xyw).z);)";
  std::vector<Word4> av = pack_words(ws);
  KernelResult r = run_kernel(k, {av});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("isnan/isinf");
  for (size_t n = 0; n < ws.size(); ++n) {
    float x = float_of(ws[n]);
    chk.expect(r.f(n / 4, int(n % 4), 0), Interval(std::isnan(x) ? 1.0 : 0.0), "isnan" + args_str({x}));
    chk.expect(r.f(n / 4, int(n % 4), 1), Interval(std::isinf(x) ? 1.0 : 0.0), "isinf" + args_str({x}));
  }
}

TEST(BuiltinCommon, FloatBitCastsPreserveBits) {
  // floatBitsToInt/Uint preserve the encoding (NaN payloads included); int/uintBitsToFloat of
  // a NaN or Inf encoding gives an unspecified value, so those only round-trip through floats.
  std::vector<uint32_t> ws = {0x00000000u, 0x80000000u, 0x3f800000u, 0xbf800000u, 0x00000001u, 0x807fffffu,
                              0x7f7fffffu, 0x7f800000u, 0xff800000u, 0x7fc00000u, 0x7fa00001u, 0x12345678u,
                              0xdeadbeefu, 0x40490fdbu, 0x00800000u, 0xc0000000u};
  Kernel k;
  k.outputs = 2;
  k.body = R"(r0 = intBitsToFloat(ivec4(floatBitsToInt(a.x), floatBitsToInt(a.yz), floatBitsToInt(a).w));
r1 = uintBitsToFloat(floatBitsToUint(a));)";
  std::vector<Word4> av = pack_words(ws);
  KernelResult r = run_kernel(k, {av});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("floatBitsToInt/Uint");
  for (size_t n = 0; n < ws.size(); ++n) {
    size_t i = n / 4;
    int c = int(n % 4);
    chk.expect_bits(r.u(i, c, 0), ws[n], "floatBitsToInt case " + std::to_string(n));
    chk.expect_bits(r.u(i, c, 1), ws[n], "floatBitsToUint case " + std::to_string(n));
  }
  // Integers to floats: the int values are checked through arithmetic on the float value
  // (exact for these), and the bits through the reverse cast.
  std::vector<int32_t> is = {0x3f800000, int32_t(0xc0400000u), 0x00000001, 0x7f7fffff, 0x40490fdb, 0x3e99999a, 0, int32_t(0x80000000u)};
  Kernel k2;
  k2.args = {"ivec4"};
  k2.outputs = 3;
  k2.body = R"(highp vec4 f = intBitsToFloat(a); r0 = f * 2.0;
r1 = intBitsToFloat(floatBitsToInt(vec4(intBitsToFloat(a.x), intBitsToFloat(a.yz), intBitsToFloat(a.w))));
r2 = uintBitsToFloat(floatBitsToUint(uintBitsToFloat(uvec4(a))));)";
  std::vector<Word4> iv4;
  for (size_t n = 0; n < is.size(); n += 4) iv4.push_back(iv(is[n], is[n + 1], is[n + 2], is[n + 3]));
  r = run_kernel(k2, {iv4});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk2("intBitsToFloat/uintBitsToFloat");
  for (size_t n = 0; n < is.size(); ++n) {
    float x = float_of(uint32_t(is[n]));
    chk2.expect(r.f(n / 4, int(n % 4), 0), over_variants({x}, [](const V& v) { return Allowed(Interval(v[0]) * Interval(2.0)); }),
                "intBitsToFloat * 2" + args_str({x}));
    if (!is_subnormal(x)) {
      chk2.expect_bits(r.u(n / 4, int(n % 4), 1), uint32_t(is[n]), "int round trip " + std::to_string(is[n]));
      chk2.expect_bits(r.u(n / 4, int(n % 4), 2), uint32_t(is[n]), "uint round trip " + std::to_string(is[n]));
    }
  }
}

}  // namespace
}  // namespace fragcheck::testing
