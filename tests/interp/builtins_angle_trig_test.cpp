// Angle and trigonometry functions: GLSL ES 1.00 §8.1 and GLSL ES 3.00 §8.1. The spec gives
// trig functions no precision (SPEC-NOTES A2), so the bounds are dEQP's (A3):
//   sin, cos       absolute 2^-11 for |x| <= pi, |x| * 2^-12 beyond
//   tan            inherited from sin(x) * (1 / cos(x))
//   asin           absolute 2^-11;  acos, atan, atan(y, x): 4096 ULP
//   sinh, cosh     inherited from (exp(x) -/+ exp(-x)) / 2;  tanh from sinh(x) / cosh(x)
//   asinh, acosh   inherited from log(x + sqrt(x * x + 1)), log(x + sqrt(x * x - 1)) (with the
//                  alternative (x + 1) * (x - 1) accepted too)
//   atanh          inherited from 0.5 * log((1 + x) / (1 - x))
//   radians        inherited from (pi / 180) * x: the constant rounded to binary32 (either
//                  neighbour), times x correctly rounded (1.5 ULP all told); degrees likewise.
// exp, log, sqrt and division in those expansions carry their A2 bounds (precision.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "tests/support/precision.h"

namespace fragcheck::testing {
namespace {

using V = std::vector<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kInfD = std::numeric_limits<double>::infinity();

std::vector<float> angle_inputs() {
  std::vector<float> v = {0.0f, -0.0f, 1e-7f, -1e-7f, 1e-40f, float(kPi), -float(kPi), float(kPi / 2), -float(kPi / 2),
                          float(kPi / 4), 1.0f, -1.0f, 3.0f, 3.1415925f, -3.1415925f, 1.5707963f, 0.001f};
  for (int k = -64; k <= 64; ++k) v.push_back(float(kPi * k / 64.0));  // grid over [-pi, pi]
  for (int k = 0; k < 32; ++k) v.push_back(float(kPi * (2 * k - 31) / 31.0) * 0.997f);
  return v;
}

std::vector<float> large_angles() {
  return {4.0f, -4.0f, 10.0f, -10.0f, 100.0f, -100.0f, 1000.0f, 12345.678f, -31.4159f, 7.0f, 6.2831855f, 20.5f};
}

TEST(BuiltinAngleTrig, RadiansDegrees) {
  std::vector<float> xs = {0.0f, -0.0f, 1.0f, -1.0f, 45.0f, 90.0f, 180.0f, -180.0f, 360.0f, 1e-3f, 1e30f, -1e30f, 57.29578f,
                           0.5f, 12345.0f, 1e-40f, 3.14159265f, 270.0f, 0.017453292f};
  for (int k = -20; k <= 20; ++k) xs.push_back(float(k) * 17.3f);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "radians(%a)", {xs}, [](const V& a) { return Allowed(constant(kPi / 180.0) * Interval(a[0])); });
    check_componentwise(lang, "degrees(%a)", {xs}, [](const V& a) { return Allowed(constant(180.0 / kPi) * Interval(a[0])); });
  }
}

TEST(BuiltinAngleTrig, SinCos) {
  std::vector<float> xs = angle_inputs();
  for (float x : large_angles()) xs.push_back(x);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "sin(%a)", {xs}, [](const V& a) { return Allowed(sin_iv(a[0])); });
    check_componentwise(lang, "cos(%a)", {xs}, [](const V& a) { return Allowed(cos_iv(a[0])); });
  }
}

TEST(BuiltinAngleTrig, SinCosBoundIsDeqps) {
  // The reference intervals are as wide as dEQP's, and no wider: 2^-11 inside [-pi, pi].
  Interval s = sin_iv(0.5);
  EXPECT_NEAR(s.hi - s.lo, 2 * std::ldexp(1.0, -11), 1e-6);
  EXPECT_FALSE(Allowed(s).contains(float(std::sin(0.5) + std::ldexp(1.0, -10))));
  Interval c = cos_iv(0.0);  // codomain clipped at 1
  EXPECT_EQ(c.hi, 1.0);
}

TEST(BuiltinAngleTrig, Tan) {
  std::vector<float> xs = angle_inputs();
  for (float x : large_angles()) xs.push_back(x);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    // near odd multiples of pi/2 cos may be 0 within its error: 1/cos is then unbounded
    check_componentwise(lang, "tan(%a)", {xs}, [](const V& a) {
      return Allowed(sin_iv(a[0]) * (Interval(1.0) / cos_iv(a[0])));
    });
  }
}

std::vector<float> unit_inputs() {
  std::vector<float> v = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 1e-7f, -1e-7f, 1e-40f, 0.99999994f, -0.99999994f,
                          0.70710677f, 0.8660254f, 0.9999f, -0.9999f, 0.001f};
  for (int k = -50; k <= 50; ++k) v.push_back(float(k) / 50.0f);
  return v;
}

TEST(BuiltinAngleTrig, Asin) {
  std::vector<float> xs = unit_inputs();
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "asin(%a)", {xs}, [](const V& a) { return Allowed(widen_abs(std::asin(a[0]), std::ldexp(1.0, -11))); });
  }
}

Allowed ulps4096(double exact) { return widen_ulps(exact, 4096); }

TEST(BuiltinAngleTrig, Acos) {
  std::vector<float> xs = unit_inputs();
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "acos(%a)", {xs}, [](const V& a) { return ulps4096(std::acos(a[0])); });
  }
}

TEST(BuiltinAngleTrig, Atan) {
  std::vector<float> xs = unit_inputs();
  for (float x : {2.0f, -2.0f, 10.0f, -10.0f, 1e10f, -1e10f, 1e30f, 3.7f, -123.0f}) xs.push_back(x);
  xs.push_back(std::numeric_limits<float>::infinity());
  xs.push_back(-std::numeric_limits<float>::infinity());
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "atan(%a)", {xs}, [](const V& a) { return ulps4096(std::atan(a[0])); });
  }
}

TEST(BuiltinAngleTrig, Atan2AllQuadrants) {
  // atan(y, x): the angle of (x, y) in [-pi, pi]; undefined when both are 0. A zero's sign may
  // be either (A2), so y = 0 with x < 0 may give pi or -pi (over_variants covers both).
  std::vector<float> vs = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -2.0f, 3.0f, -1e-3f, 1e3f, -1e5f, 1e-40f, 0.7f};
  auto p = all_pairs(vs, vs);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "atan(%a, %b)", p, [](const V& a) {
      if (a[0] == 0 && a[1] == 0) return Allowed::anything();
      return ulps4096(std::atan2(a[0], a[1]));
    });
  }
}

std::vector<float> hyperbolic_inputs(float range) {
  std::vector<float> v = {0.0f, -0.0f, 1e-7f, -1e-7f, 1e-40f, 1e-3f, -1e-3f, 0.5f, -0.5f, 1.0f, -1.0f};
  for (int k = -40; k <= 40; ++k) v.push_back(range * float(k) / 40.0f);
  return v;
}

Allowed sinh_ref(double x) { return (exp_iv(x) - exp_iv(-x)) / Interval(2.0); }
Allowed cosh_ref(double x) { return (exp_iv(x) + exp_iv(-x)) / Interval(2.0); }

TEST(BuiltinAngleTrig, SinhCoshTanh) {
  std::vector<float> xs = hyperbolic_inputs(88.0f);
  check_componentwise(Lang::kEs300, "sinh(%a)", {xs}, [](const V& a) { return sinh_ref(a[0]); });
  check_componentwise(Lang::kEs300, "cosh(%a)", {xs}, [](const V& a) { return cosh_ref(a[0]); });
  // Past |x| = 88.7, exp(x) overflows and sinh / cosh = inf / inf: the inherited bound says
  // nothing there, so tanh is checked where its expansion is meaningful.
  std::vector<float> ts = hyperbolic_inputs(40.0f);
  check_componentwise(Lang::kEs300, "tanh(%a)", {ts}, [](const V& a) {
    Interval s = (exp_iv(a[0]) - exp_iv(-a[0])) / Interval(2.0);
    Interval c = (exp_iv(a[0]) + exp_iv(-a[0])) / Interval(2.0);
    return Allowed(s / c);
  });
}

TEST(BuiltinAngleTrig, AsinhAcoshAtanh) {
  std::vector<float> xs = hyperbolic_inputs(100.0f);
  for (float x : {1e4f, -1e4f, 1e15f, 3.0f}) xs.push_back(x);
  check_componentwise(Lang::kEs300, "asinh(%a)", {xs}, [](const V& a) {
    Interval x = a[0];
    return Allowed(log_iv(x + sqrt_iv(x * x + Interval(1.0))));
  });
  // acosh: undefined for x < 1
  std::vector<float> cs = {1.0f, 1.0000001f, 1.001f, 1.5f, 2.0f, 10.0f, 100.0f, 1e4f, 1e15f};
  for (int k = 0; k <= 40; ++k) cs.push_back(1.0f + float(k * k) * 0.05f);
  check_componentwise(Lang::kEs300, "acosh(%a)", {cs}, [](const V& a) {
    Interval x = a[0];
    Allowed r = log_iv(x + sqrt_iv((x + Interval(1.0)) * (x - Interval(1.0))));
    r |= log_iv(x + sqrt_iv(x * x - Interval(1.0)));
    return r;
  });
  // atanh: undefined for |x| >= 1
  std::vector<float> ts = unit_inputs();
  std::erase_if(ts, [](float x) { return std::fabs(x) >= 1.0f; });
  check_componentwise(Lang::kEs300, "atanh(%a)", {ts}, [](const V& a) {
    Interval x = a[0];
    return Allowed(Interval(0.5) * log_iv((Interval(1.0) + x) / (Interval(1.0) - x)));
  });
}

TEST(BuiltinAngleTrig, UndefinedDomainsDoNotCrash) {
  Kernel k;
  k.body = "r0 = asin(a) + acos(a) + acosh(a.wzyx) + atanh(a) + atan(a, a.wzyx) + tan(a);";
  KernelResult r = run_kernel(k, {{fv(2.0f, -2.0f, 0.0f, 1.0f), fv(std::nanf(""), 1.0f, -1.0f, float(kInfD))}});
  EXPECT_TRUE(r.ok) << r.log;
}

}  // namespace
}  // namespace fragcheck::testing
