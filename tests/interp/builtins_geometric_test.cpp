// Geometric functions: GLSL ES 1.00 §8.4 and GLSL ES 3.00 §8.4, for every genType (float,
// vec2, vec3, vec4). None has its own precision: each inherits from its defining equation
// (SPEC-NOTES A2), evaluated here on binary32 intervals with dEQP's expansions (A3):
//   dot(x, y)        the sum of products in ANY order, fused or not: the exact value widened
//                    by gamma_n * sum |x_k y_k| (Higham), n = the vector size
//   length(x)        sqrt(dot(x, x)), sqrt itself inherited from 1 / inversesqrt
//   distance(p, q)   length(p - q), the differences correctly rounded
//   cross(x, y)      x1 y2 - y1 x2 per component, each product and the difference rounded
//   normalize(x)     x / length(x) (2.5 ULP division)
//   faceforward      dot(Nref, I) < 0 ? N : -N; exact, except that a dot product within its
//                    error of 0 may pick either
//   reflect(I, N)    I - (N * dot(N, I)) * 2, or I - N * (dot(N, I) * 2)
//   refract(I, N, e) k = 1 - e^2 (1 - dot^2) (or dEQP's other ordering); 0 if k < 0, else
//                    I * e - N * (e * dot + sqrt(k)); a k within its error of 0 may go either way
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/precision.h"

namespace fragcheck::testing {
namespace {

using Ivs = std::vector<Interval>;

const char* kSwz[5] = {"", ".x", ".xy", ".xyz", ""};

/// Random vectors plus special ones: zeros mixed in, axis-aligned, and huge/tiny components.
std::vector<Word4> vectors(uint32_t seed, size_t n) {
  std::vector<float> r = random_floats(n * 4, -4.0f, 4.0f, seed);
  std::vector<Word4> out;
  for (size_t i = 0; i < n; ++i) out.push_back(fv(r[4 * i], r[4 * i + 1], r[4 * i + 2], r[4 * i + 3]));
  out.push_back(fv(1, 0, 0, 0));
  out.push_back(fv(0, -1, 0, 0));
  out.push_back(fv(3, 4, 0, 0));
  out.push_back(fv(1e-3f, -2e-3f, 5e-4f, 1e-3f));
  out.push_back(fv(1e15f, 1e15f, -1e15f, 1e15f));
  out.push_back(fv(0.5f, 0.5f, 0.5f, 0.5f));
  out.push_back(fv(-0.0f, 2.0f, -0.0f, 1e-40f));
  out.push_back(fv(1.0f, 1.0f, 1.0f, -1.0f));
  return out;
}

Ivs ivs(const Word4& w, int n) {
  Ivs v;
  for (int k = 0; k < n; ++k) v.push_back(Interval(double(float_of(w[k]))));
  return v;
}

std::string vec_str(const Word4& w, int n) {
  std::string s = "(";
  for (int k = 0; k < n; ++k) s += (k ? ", " : "") + describe(float_of(w[k]));
  return s + ")";
}

Interval length_iv(const Ivs& x) { return sqrt_iv(dot_iv(x, x)); }

/// Runs `body_for(n)` (a statement writing r0 for vector size n) for n = 1..4.
template <class Check>
void for_each_size(Lang lang, int nargs, const std::vector<std::vector<Word4>>& args,
                   const std::function<std::string(int)>& body_for, Check check) {
  for (int n = 1; n <= 4; ++n) {
    Kernel k;
    k.lang = lang;
    k.args.assign(size_t(nargs), "vec4");
    k.body = body_for(n);
    KernelResult r = run_kernel(k, args);
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk(std::string(lang_name(lang)) + " `" + k.body + "`");
    check(n, r, chk);
  }
}

TEST(BuiltinGeometric, Dot) {
  std::vector<Word4> x = vectors(1, 120), y = vectors(2, 120);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    for_each_size(lang, 2, {x, y}, [](int n) { return std::string("r0.x = dot(a") + kSwz[n] + ", b" + kSwz[n] + ");"; },
                  [&](int n, const KernelResult& r, Checker& chk) {
                    for (size_t i = 0; i < x.size(); ++i)
                      chk.expect(r.f(i, 0), dot_iv(ivs(x[i], n), ivs(y[i], n)), "dot" + vec_str(x[i], n) + vec_str(y[i], n));
                  });
  }
}

TEST(BuiltinGeometric, DotBoundIsOrderFree) {
  // The dot bound must accept every summation order: check it contains both orders of a sum
  // whose rounding depends on the order.
  Ivs a = {1.0, 1e8, -1e8}, b = {1.0, 1.0, 1.0};
  Interval d = dot_iv(a, b);
  float left = (1.0f + 1e8f) - 1e8f, right = 1.0f + (1e8f - 1e8f);
  EXPECT_NE(left, right);
  EXPECT_TRUE(d.contains(double(left)) && d.contains(double(right))) << d.str();
}

TEST(BuiltinGeometric, LengthDistance) {
  std::vector<Word4> x = vectors(3, 120), y = vectors(4, 120);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    for_each_size(lang, 1, {x}, [](int n) { return std::string("r0.x = length(a") + kSwz[n] + ");"; },
                  [&](int n, const KernelResult& r, Checker& chk) {
                    for (size_t i = 0; i < x.size(); ++i) chk.expect(r.f(i, 0), length_iv(ivs(x[i], n)), "length" + vec_str(x[i], n));
                  });
    for_each_size(lang, 2, {x, y}, [](int n) { return std::string("r0.x = distance(a") + kSwz[n] + ", b" + kSwz[n] + ");"; },
                  [&](int n, const KernelResult& r, Checker& chk) {
                    for (size_t i = 0; i < x.size(); ++i) {
                      Ivs d;
                      for (int k = 0; k < n; ++k) d.push_back(ivs(x[i], n)[k] - ivs(y[i], n)[k]);
                      chk.expect(r.f(i, 0), length_iv(d), "distance" + vec_str(x[i], n) + vec_str(y[i], n));
                    }
                  });
  }
}

TEST(BuiltinGeometric, Cross) {
  std::vector<Word4> x = vectors(5, 150), y = vectors(6, 150);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    Kernel k;
    k.lang = lang;
    k.args = {"vec4", "vec4"};
    k.body = "r0.xyz = cross(a.xyz, b.xyz);";
    KernelResult r = run_kernel(k, {x, y});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk(std::string(lang_name(lang)) + " cross");
    for (size_t i = 0; i < x.size(); ++i) {
      Ivs a = ivs(x[i], 3), b = ivs(y[i], 3);
      for (int c = 0; c < 3; ++c) {
        int p = (c + 1) % 3, q = (c + 2) % 3;
        chk.expect(r.f(i, c), a[p] * b[q] - b[p] * a[q], "cross" + vec_str(x[i], 3) + vec_str(y[i], 3) + " component " + std::to_string(c));
      }
    }
  }
}

TEST(BuiltinGeometric, Normalize) {
  std::vector<Word4> x = vectors(7, 150);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    for_each_size(lang, 1, {x},
                  [](int n) {
                    return std::string("r0") + (n == 4 ? "" : kSwz[n]) + " = normalize(a" + kSwz[n] + ");";
                  },
                  [&](int n, const KernelResult& r, Checker& chk) {
                    for (size_t i = 0; i < x.size(); ++i) {
                      Ivs a = ivs(x[i], n);
                      Interval len = length_iv(a);
                      if (len.lo == 0) continue;  // undefined for a zero vector
                      for (int c = 0; c < n; ++c)
                        chk.expect(r.f(i, c), a[c] / len, "normalize" + vec_str(x[i], n) + " component " + std::to_string(c));
                    }
                  });
  }
}

TEST(BuiltinGeometric, Faceforward) {
  std::vector<Word4> nv = vectors(8, 100), iv4 = vectors(9, 100), rv = vectors(10, 100);
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    for_each_size(lang, 3, {nv, iv4, rv},
                  [](int n) {
                    std::string s = kSwz[n];
                    return std::string("r0") + (n == 4 ? "" : s) + " = faceforward(a" + s + ", b" + s + ", c" + s + ");";
                  },
                  [&](int n, const KernelResult& r, Checker& chk) {
                    for (size_t i = 0; i < nv.size(); ++i) {
                      Interval d = dot_iv(ivs(rv[i], n), ivs(iv4[i], n));
                      for (int c = 0; c < n; ++c) {
                        double N = float_of(nv[i][c]);
                        Allowed a;
                        if (d.lo < 0) a |= Interval(N);    // dot may be negative
                        if (d.hi >= 0) a |= Interval(-N);  // dot may be >= 0
                        chk.expect(r.f(i, c), a, "faceforward" + vec_str(nv[i], n) + vec_str(iv4[i], n) + vec_str(rv[i], n));
                      }
                    }
                  });
  }
}

/// Unit-length (rounded) versions of random vectors, as reflect and refract expect N to be.
std::vector<Word4> unit_vectors(uint32_t seed, size_t count, int n) {
  std::vector<Word4> out;
  for (const Word4& w : vectors(seed, count)) {
    double len = 0;
    for (int k = 0; k < n; ++k) len += double(float_of(w[k])) * float_of(w[k]);
    len = std::sqrt(len);
    if (len < 1e-20 || len > 1e20) continue;
    Word4 u = fv(0, 0, 0, 0);
    for (int k = 0; k < n; ++k) u[k] = bits_of(float(float_of(w[k]) / len));
    out.push_back(u);
  }
  return out;
}

TEST(BuiltinGeometric, Reflect) {
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    for (int n = 1; n <= 4; ++n) {
      std::vector<Word4> I = vectors(11, 150), N = unit_vectors(12, 150, n);
      I.resize(N.size());
      Kernel k;
      k.lang = lang;
      k.args = {"vec4", "vec4"};
      k.body = std::string("r0") + (n == 4 ? "" : kSwz[n]) + " = reflect(a" + kSwz[n] + ", b" + kSwz[n] + ");";
      KernelResult r = run_kernel(k, {I, N});
      ASSERT_TRUE(r.ok) << r.log;
      Checker chk(std::string(lang_name(lang)) + " `" + k.body + "`");
      for (size_t i = 0; i < I.size(); ++i) {
        Ivs iv_ = ivs(I[i], n), nv = ivs(N[i], n);
        Interval d = dot_iv(nv, iv_);
        for (int c = 0; c < n; ++c) {
          Allowed a = iv_[c] - (nv[c] * d) * Interval(2.0);
          a |= iv_[c] - nv[c] * (d * Interval(2.0));
          chk.expect(r.f(i, c), a, "reflect" + vec_str(I[i], n) + vec_str(N[i], n) + " component " + std::to_string(c));
        }
      }
    }
  }
}

TEST(BuiltinGeometric, Refract) {
  const float etas[] = {0.5f, 0.66f, 1.0f, 1.33f, 1.5f, 2.0f, 0.9f};
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    for (int n = 1; n <= 4; ++n) {
      std::vector<Word4> I = unit_vectors(13, 200, n), N = unit_vectors(14, 200, n), E;
      size_t m = std::min(I.size(), N.size());
      I.resize(m);
      N.resize(m);
      for (size_t i = 0; i < m; ++i) E.push_back(fv(etas[i % 7]));
      Kernel k;
      k.lang = lang;
      k.args = {"vec4", "vec4", "vec4"};
      k.body = std::string("r0") + (n == 4 ? "" : kSwz[n]) + " = refract(a" + kSwz[n] + ", b" + kSwz[n] + ", c.x);";
      KernelResult r = run_kernel(k, {I, N, E});
      ASSERT_TRUE(r.ok) << r.log;
      Checker chk(std::string(lang_name(lang)) + " `" + k.body + "`");
      int total_reflections = 0;
      for (size_t i = 0; i < m; ++i) {
        Ivs iv_ = ivs(I[i], n), nv = ivs(N[i], n);
        Interval eta = double(float_of(E[i][0]));
        Interval d = dot_iv(nv, iv_);
        Interval k1 = Interval(1.0) - (eta * eta) * (Interval(1.0) - d * d);
        Interval k2 = ((d * (-d)) + Interval(1.0)) * eta * (-eta) + Interval(1.0);
        Interval kk = hull(k1, k2);
        if (kk.hi < 0) ++total_reflections;
        for (int c = 0; c < n; ++c) {
          Allowed a;
          if (kk.lo < 0) a |= Interval(0.0);
          if (kk.hi >= 0) {
            Interval sq = sqrt_iv(Interval(std::max(kk.lo, 0.0), kk.hi));
            a |= iv_[c] * eta - nv[c] * (eta * d + sq);
          }
          chk.expect(r.f(i, c), a, "refract" + vec_str(I[i], n) + vec_str(N[i], n) + " eta " + describe(float_of(E[i][0])) +
                                       " component " + std::to_string(c));
        }
      }
      if (n > 1) {
        EXPECT_GT(total_reflections, 0) << "no case of total internal reflection for size " << n;
      }
    }
  }
}

}  // namespace
}  // namespace fragcheck::testing
