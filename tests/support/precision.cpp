#include "tests/support/precision.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <sstream>

#include "interp/framebuffer.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"

namespace fragcheck::testing {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinNormal32 = 1.1754943508222875e-38;  // 2^-126

// Directed rounding of one double operation by error-free transformations: the exact result
// is the rounded one plus an error term whose sign says on which side it lies.
double down(double r, double err) { return std::isfinite(r) && err < 0 ? std::nextafter(r, -kInf) : r; }
double up(double r, double err) { return std::isfinite(r) && err > 0 ? std::nextafter(r, kInf) : r; }

double two_sum_err(double a, double b, double s) {
  if (!std::isfinite(s)) return 0;
  double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}
double add_down(double a, double b) { double s = a + b; return down(s, two_sum_err(a, b, s)); }
double add_up(double a, double b) { double s = a + b; return up(s, two_sum_err(a, b, s)); }
double mul_err(double a, double b, double p) { return std::isfinite(p) ? std::fma(a, b, -p) : 0; }
double mul_down(double a, double b) {
  if (a == 0 || b == 0) return 0;  // also 0 * inf: an endpoint product, not a NaN
  double p = a * b;
  return down(p, mul_err(a, b, p));
}
double mul_up(double a, double b) {
  if (a == 0 || b == 0) return 0;
  double p = a * b;
  return up(p, mul_err(a, b, p));
}
// sign of (a/b - q), from the exact remainder a - q b
double div_err(double a, double b, double q) {
  if (!std::isfinite(q) || !std::isfinite(a) || !std::isfinite(b)) return 0;
  double r = std::fma(-q, b, a);
  return b > 0 ? r : -r;
}
double div_down(double a, double b) { double q = a / b; return down(q, div_err(a, b, q)); }
double div_up(double a, double b) { double q = a / b; return up(q, div_err(a, b, q)); }

// libm's double results are used as exact. They are within an ULP of double or so, which moves
// a bound by 2^-29 binary32 ULPs: it could only matter for a result lying that close to a bound
// that is not itself exact, while padding every bound by a double ULP would push exact bounds
// (log2(2) - 2^-21, say) out by a whole binary32 step.
double libm_down(double v) { return v; }
double libm_up(double v) { return v; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// binary32

uint32_t bits_of(float f) { return std::bit_cast<uint32_t>(f); }
float float_of(uint32_t b) { return std::bit_cast<float>(b); }

double ulp32(double x) {
  x = std::fabs(x);
  if (!std::isfinite(x)) return kInf;
  if (x < kMinNormal32) return std::ldexp(1.0, -149);
  int e = std::ilogb(x);
  return std::ldexp(1.0, std::min(e, 127) - 23);
}

int64_t ulp_distance(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::numeric_limits<int64_t>::max();
  auto ordered = [](float f) {
    int32_t i = int32_t(bits_of(f));
    return i < 0 ? -int64_t(i & 0x7fffffff) : int64_t(i);
  };
  int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

bool is_subnormal(float f) { return std::fpclassify(f) == FP_SUBNORMAL; }
float flush(float f) { return is_subnormal(f) ? std::copysign(0.0f, f) : f; }

float round_down32(double x) {
  if (std::isnan(x)) return float(x);
  float f = float(x);
  if (double(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float round_up32(double x) {
  if (std::isnan(x)) return float(x);
  float f = float(x);
  if (double(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

double gamma32(int n) { return n * kU32 / (1.0 - n * kU32); }

std::string describe(float f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g (0x%08x)", double(f), bits_of(f));
  return buf;
}

// ---------------------------------------------------------------------------------------------
// Intervals

double Interval::mag() const { return std::max(std::fabs(lo), std::fabs(hi)); }

std::string Interval::str() const {
  char buf[96];
  if (lo == hi) std::snprintf(buf, sizeof buf, "{%.9g}", lo);
  else std::snprintf(buf, sizeof buf, "[%.9g, %.9g]", lo, hi);
  return buf;
}

Interval hull(const Interval& a, const Interval& b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

Interval round_out(const Interval& x) {
  Interval r{round_down32(x.lo), round_up32(x.hi)};
  if (x.lo < kMinNormal32 && x.hi > -kMinNormal32) {  // touches the subnormal range: flush allowed
    r.lo = std::min(r.lo, 0.0);
    r.hi = std::max(r.hi, 0.0);
  }
  return r;
}

Interval widen_ulps(const Interval& x, double n) {
  // an infinite end stays where it is (it is exact: overflow, or an infinite operand)
  double lo = std::isfinite(x.lo) ? x.lo - n * ulp32(x.lo) : x.lo;
  double hi = std::isfinite(x.hi) ? x.hi + n * ulp32(x.hi) : x.hi;
  return round_out({lo, hi});
}

Interval widen_abs(const Interval& x, double a) { return round_out({x.lo - a, x.hi + a}); }

Interval constant(double v) { return round_out(Interval(v)); }

Interval operator+(const Interval& a, const Interval& b) {
  return round_out({add_down(a.lo, b.lo), add_up(a.hi, b.hi)});
}
Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
Interval operator-(const Interval& a, const Interval& b) { return a + (-b); }

Interval operator*(const Interval& a, const Interval& b) {
  double lo = kInf, hi = -kInf;
  for (double x : {a.lo, a.hi})
    for (double y : {b.lo, b.hi}) {
      lo = std::min(lo, mul_down(x, y));
      hi = std::max(hi, mul_up(x, y));
    }
  return round_out({lo, hi});
}

Interval operator/(const Interval& a, const Interval& b) {
  // A2: 2.5 ULP for |b| in [2^-126, 2^126]; outside that (and across 0) nothing is promised.
  double bmin = b.lo > 0 ? b.lo : b.hi < 0 ? -b.hi : 0;
  if (bmin < kMinNormal32 || b.mag() > std::ldexp(1.0, 126)) return {-kInf, kInf};
  double lo = kInf, hi = -kInf;
  for (double x : {a.lo, a.hi})
    for (double y : {b.lo, b.hi}) {
      lo = std::min(lo, div_down(x, y));
      hi = std::max(hi, div_up(x, y));
    }
  return widen_ulps({lo, hi}, 2.5);
}

namespace {

// A monotone primitive: f applied to both ends, each widened by its own error bound.
template <class F, class E>
Interval monotone(const Interval& x, bool increasing, F f, E err) {
  double a = x.lo, b = x.hi;
  double fa = f(a), fb = f(b);
  if (!increasing) {
    std::swap(fa, fb);
    std::swap(a, b);
  }
  return round_out({libm_down(fa) - err(a, fa), libm_up(fb) + err(b, fb)});
}

double exp_err(double x, double r) { return (3 + 2 * std::fabs(x)) * ulp32(r); }
double log_err(double x, double r) { return (x >= 0.5 && x <= 2.0) ? std::ldexp(1.0, -21) : 3 * ulp32(r); }
double trig_err(double x) { return std::fabs(x) <= std::numbers::pi ? std::ldexp(1.0, -11) : std::ldexp(std::fabs(x), -12); }

Interval trig(const Interval& x, double (*f)(double), double phase) {
  // sin(x) = f, cos(x) = f with extremes at x = phase + k pi
  double lo = std::min(f(x.lo), f(x.hi)), hi = std::max(f(x.lo), f(x.hi));
  if (x.hi - x.lo >= 2 * std::numbers::pi) {
    lo = -1;
    hi = 1;
  } else {
    for (double k = std::ceil((x.lo - phase) / std::numbers::pi); phase + k * std::numbers::pi <= x.hi; ++k) {
      double e = f(phase + k * std::numbers::pi);
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
  }
  double err = std::max(trig_err(x.lo), trig_err(x.hi));
  return round_out({std::max(-1.0, libm_down(lo) - err), std::min(1.0, libm_up(hi) + err)});
}

}  // namespace

Interval exp2_iv(const Interval& x) {
  Interval r = monotone(x, true, [](double v) { return std::exp2(v); }, exp_err);
  r.lo = std::max(r.lo, 0.0);
  return r;
}
Interval exp_iv(const Interval& x) {
  Interval r = monotone(x, true, [](double v) { return std::exp(v); }, exp_err);
  r.lo = std::max(r.lo, 0.0);
  return r;
}
Interval log2_iv(const Interval& x) {
  if (x.lo <= 0) return {-kInf, x.hi > 0 ? log2_iv(Interval(x.hi)).hi : kInf};
  return monotone(x, true, [](double v) { return std::log2(v); }, log_err);
}
Interval log_iv(const Interval& x) {
  if (x.lo <= 0) return {-kInf, x.hi > 0 ? log_iv(Interval(x.hi)).hi : kInf};
  return monotone(x, true, [](double v) { return std::log(v); }, log_err);
}
Interval inversesqrt_iv(const Interval& x) {
  if (x.hi <= 0) return {-kInf, kInf};
  if (x.lo <= 0) return {monotone(Interval(x.hi), false, [](double v) { return 1 / std::sqrt(v); }, [](double, double r) { return 2 * ulp32(r); }).lo, kInf};
  Interval r = monotone(x, false, [](double v) { return 1 / std::sqrt(v); }, [](double, double r) { return 2 * ulp32(r); });
  r.lo = std::max(r.lo, 0.0);
  return r;
}
Interval sqrt_iv(const Interval& x) {
  if (x.lo == 0 && x.hi == 0) return 0.0;
  Interval r = Interval(1.0) / inversesqrt_iv(x);
  if (x.lo <= 0) r.lo = 0;  // inversesqrt(0) = inf and 1 / inf = 0
  r.lo = std::max(r.lo, 0.0);
  return r;
}
Interval sin_iv(const Interval& x) { return trig(x, [](double v) { return std::sin(v); }, std::numbers::pi / 2); }
Interval cos_iv(const Interval& x) { return trig(x, [](double v) { return std::cos(v); }, 0.0); }
Interval floor_iv(const Interval& x) { return {std::floor(x.lo), std::floor(x.hi)}; }
Interval abs_iv(const Interval& x) {
  if (x.lo >= 0) return x;
  if (x.hi <= 0) return -x;
  return {0, x.mag()};
}
Interval min_iv(const Interval& a, const Interval& b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
Interval max_iv(const Interval& a, const Interval& b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }
Interval clamp_iv(const Interval& x, const Interval& lo, const Interval& hi) { return min_iv(max_iv(x, lo), hi); }

Interval dot_iv(const std::vector<Interval>& a, const std::vector<Interval>& b) {
  double lo = 0, hi = 0, sum_abs = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    double plo = kInf, phi = -kInf;
    for (double x : {a[k].lo, a[k].hi})
      for (double y : {b[k].lo, b[k].hi}) {
        plo = std::min(plo, mul_down(x, y));
        phi = std::max(phi, mul_up(x, y));
      }
    lo = add_down(lo, plo);
    hi = add_up(hi, phi);
    sum_abs += std::max(std::fabs(plo), std::fabs(phi));
  }
  int n = int(a.size());
  // gamma_n covers any summation order with or without fused multiply-add; the double sums
  // above are off by far less than the 2^-40 relative slack; products flushed from the
  // subnormal range cost at most 2^-126 each.
  double slack = gamma32(n) * sum_abs * (1 + std::ldexp(1.0, -40)) + n * kMinNormal32;
  return round_out({lo - slack, hi + slack});
}

// ---------------------------------------------------------------------------------------------
// Allowed sets

Allowed& Allowed::operator|=(const Allowed& o) {
  any_value = any_value || o.any_value;
  parts.insert(parts.end(), o.parts.begin(), o.parts.end());
  return *this;
}

bool Allowed::contains(float f) const {
  if (any_value) return true;
  if (std::isnan(f)) return false;
  for (const Interval& p : parts)
    if (p.contains(double(f))) return true;
  return false;
}

std::string Allowed::str() const {
  if (any_value) return "anything";
  std::string s;
  for (size_t k = 0; k < parts.size(); ++k) s += (k ? " u " : "") + parts[k].str();
  return s.empty() ? "{}" : s;
}

std::vector<float> random_floats(size_t n, float lo, float hi, uint32_t seed) {
  std::vector<float> out;
  uint64_t state = 0x9e3779b97f4a7c15ull ^ seed;
  for (size_t k = 0; k < n; ++k) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    double u = double(state >> 11) / double(1ull << 53);
    out.push_back(float(lo + (double(hi) - lo) * u));
  }
  return out;
}

Allowed nearest(double exact) {
  float f = float(exact);
  Allowed a = Interval(double(f));
  if (is_subnormal(f) || (f == 0 && exact != 0)) a |= Interval(0.0);
  return a;
}

Allowed over_variants(const std::vector<float>& args,
                      const std::function<Allowed(const std::vector<double>&)>& f) {
  std::vector<std::vector<float>> choices;
  for (float x : args) {
    std::vector<float> c{x};
    if (is_subnormal(x)) c.push_back(flush(x));
    if (c.back() == 0.0f) c.push_back(-c.back());
    choices.push_back(c);
  }
  Allowed out;
  std::vector<size_t> pick(args.size(), 0);
  while (true) {
    std::vector<double> v;
    for (size_t k = 0; k < args.size(); ++k) v.push_back(double(choices[k][pick[k]]));
    out |= f(v);
    size_t k = 0;
    while (k < pick.size() && ++pick[k] == choices[k].size()) pick[k++] = 0;
    if (k == pick.size()) break;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Kernels

const char* lang_name(Lang l) { return l == Lang::kEs100 ? "GLSL ES 1.00" : "GLSL ES 3.00"; }

Word4 fv(float x, float y, float z, float w) { return {bits_of(x), bits_of(y), bits_of(z), bits_of(w)}; }
Word4 iv(int32_t x, int32_t y, int32_t z, int32_t w) { return {uint32_t(x), uint32_t(y), uint32_t(z), uint32_t(w)}; }
Word4 uv(uint32_t x, uint32_t y, uint32_t z, uint32_t w) { return {x, y, z, w}; }

namespace {

constexpr int kWidth = 16;
constexpr int kMaxCasesPerDraw = 256;
const char* const kArgNames[12] = {"a", "b", "c", "d", "e", "f", "g", "h", "a9", "a10", "a11", "a12"};

const char* const kVs100 = R"(#version 100
attribute vec4 position;
void main() { gl_Position = position; }
)";
const char* const kVs300 = R"(#version 300 es
in vec4 position;
void main() { gl_Position = position; }
)";

}  // namespace

std::string kernel_source(const Kernel& k, int n, int es1_output) {
  std::ostringstream s;
  bool es3 = k.lang == Lang::kEs300;
  if (es3) s << "#version 300 es\n";
  s << "precision highp float;\nprecision highp int;\n";
  for (size_t j = 0; j < k.args.size(); ++j) s << "uniform highp " << k.args[j] << " u_" << kArgNames[j] << "[" << n << "];\n";
  if (es3)
    for (int o = 0; o < k.outputs; ++o) s << "layout(location = " << o << ") out highp vec4 o_" << o << ";\n";
  s << k.decls << "\nvoid main() {\n";
  s << "  int idx_ = int(gl_FragCoord.y) * " << kWidth << " + int(gl_FragCoord.x);\n";
  for (size_t j = 0; j < k.args.size(); ++j)
    s << "  highp " << k.args[j] << " " << kArgNames[j] << " = u_" << kArgNames[j] << "[idx_];\n";
  for (int o = 0; o < k.outputs; ++o) s << "  highp vec4 r" << o << " = vec4(0.0);\n";
  s << "  {\n" << k.body << "\n  }\n";
  if (es3) {
    for (int o = 0; o < k.outputs; ++o) s << "  o_" << o << " = r" << o << ";\n";
  } else {
    s << "  gl_FragColor = r" << es1_output << ";\n";
  }
  s << "}\n";
  return s.str();
}

KernelResult run_kernel(const Kernel& k, const std::vector<std::vector<Word4>>& args) {
  KernelResult res;
  size_t total = args.empty() ? 1 : args[0].size();
  for (const auto& a : args)
    if (a.size() != total) {
      res.log = "kernel arguments differ in length";
      return res;
    }
  if (k.args.size() > 12) {
    res.log = "a kernel takes at most 12 inputs";
    return res;
  }
  if (args.size() != k.args.size()) {
    res.log = "kernel declares " + std::to_string(k.args.size()) + " inputs but got " + std::to_string(args.size());
    return res;
  }
  int n = int(std::min<size_t>(kMaxCasesPerDraw, (total + kWidth - 1) / kWidth * kWidth));
  res.out.assign(size_t(k.outputs), {});
  // ES 1.00 has one colour output: a kernel with several is compiled once per output.
  bool es3 = k.lang == Lang::kEs300;
  for (int pass = 0; pass < (es3 ? 1 : k.outputs); ++pass) {
    std::string fs = kernel_source(k, n, pass);
    frontend::BuildResult b = frontend::build_program({es3 ? kVs300 : kVs100, "kernel.vert"}, {fs, "kernel.frag"},
                                                      frontend::CompileOptions{});
    if (!b.ok()) {
      res.log = format_diagnostics(b.diagnostics) + "\n--- shader ---\n" + fs;
      return res;
    }
    interp::Program prog(std::move(b.vertex), std::move(b.fragment));
    for (size_t first = 0; first < total; first += size_t(n)) {
      size_t count = std::min(total - first, size_t(n));
      interp::UniformStore store(prog);
      for (size_t j = 0; j < args.size(); ++j) {
        std::vector<uint32_t> words(size_t(n) * 4, 0u);
        for (size_t i = 0; i < count; ++i)
          for (int c = 0; c < 4; ++c) words[i * 4 + c] = args[j][first + i][c];
        std::string name = std::string("u_") + kArgNames[j];
        if (store.set_bits(name, words) != interp::UniformStore::SetStatus::kOk) {
          res.log = "cannot set uniform " + name + "\n--- shader ---\n" + fs;
          return res;
        }
      }
      interp::DrawCall call;
      call.uniforms = &store;
      std::vector<float> pos = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1};
      call.attribs = {{"position", 4, pos}};
      call.count = 6;
      int height = (int(count) + kWidth - 1) / kWidth;
      interp::Framebuffer fb(kWidth, height, prog.draw_buffer_count());
      fb.clear_color({0, 0, 0, 0});
      interp::RenderState state;
      interp::DrawResult r = interp::draw(prog, call, state, fb);
      if (!r.ok) {
        res.log = format_diagnostics(r.diagnostics) + "\n--- shader ---\n" + fs;
        return res;
      }
      for (int o = es3 ? 0 : pass; o < (es3 ? k.outputs : pass + 1); ++o)
        for (size_t i = 0; i < count; ++i) {
          const float* p = fb.pixel(int(i % kWidth), int(i / kWidth), es3 ? o : 0);
          res.out[size_t(o)].push_back({bits_of(p[0]), bits_of(p[1]), bits_of(p[2]), bits_of(p[3])});
        }
    }
  }
  res.ok = true;
  return res;
}

std::vector<Word4> pack_floats(const std::vector<float>& xs) {
  std::vector<uint32_t> w;
  for (float x : xs) w.push_back(bits_of(x));
  return pack_words(w);
}

std::vector<Word4> pack_words(const std::vector<uint32_t>& xs) {
  std::vector<Word4> out((xs.size() + 3) / 4, Word4{0, 0, 0, 0});
  for (size_t k = 0; k < xs.size(); ++k) out[k / 4][k % 4] = xs[k];
  return out;
}

std::vector<std::string> gentype_bodies(const std::string& pattern) {
  auto subst = [&](const std::string& swz) {
    std::string s = pattern, out;
    for (size_t k = 0; k < s.size(); ++k) {
      if (s[k] == '%' && k + 1 < s.size() && s[k + 1] >= 'a' && s[k + 1] <= 'd') {
        out += s[k + 1];
        out += swz;
        ++k;
      } else {
        out += s[k];
      }
    }
    return out;
  };
  return {
      "r0 = " + subst("") + ";",                                             // vec4
      "r0 = vec4(" + subst(".xyz") + ", " + subst(".w") + ");",              // vec3, float
      "r0 = vec4(" + subst(".x") + ", " + subst(".yz") + ", " + subst(".w") + ");",  // float, vec2
      "r0.zw = " + subst(".zw") + "; r0.xy = " + subst(".xy") + ";",         // vec2 via swizzled stores
  };
}

void check_componentwise(Lang lang, const std::string& pattern,
                         const std::vector<std::vector<float>>& inputs, const RefFn& ref) {
  Kernel k;
  k.lang = lang;
  k.args.assign(inputs.size(), "vec4");
  std::vector<std::vector<Word4>> args;
  for (const auto& in : inputs) args.push_back(pack_floats(in));
  size_t n = inputs.empty() ? 0 : inputs[0].size();
  for (const std::string& body : gentype_bodies(pattern)) {
    k.body = body;
    KernelResult r = run_kernel(k, args);
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk(std::string(lang_name(lang)) + " `" + body + "`");
    for (size_t i = 0; i < n; ++i) {
      std::vector<float> x;
      std::string desc = "(";
      for (size_t j = 0; j < inputs.size(); ++j) {
        x.push_back(inputs[j][i]);
        desc += (j ? ", " : "") + describe(inputs[j][i]);
      }
      chk.expect(r.f(i / 4, int(i % 4)), over_variants(x, ref), desc + ")");
    }
  }
}

std::vector<std::vector<float>> all_pairs(const std::vector<float>& xs, const std::vector<float>& ys) {
  std::vector<std::vector<float>> out(2);
  for (float x : xs)
    for (float y : ys) {
      out[0].push_back(x);
      out[1].push_back(y);
    }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Reporting

Checker::~Checker() {
  if (std::getenv("FRAGCHECK_PRECISION_VERBOSE"))
    std::printf("  [checked %d values, %d failures] %s\n", checked_, failures_, what_.c_str());
  if (failures_ > max_) ADD_FAILURE() << what_ << ": " << failures_ - max_ << " more failures not shown";
  EXPECT_EQ(failures_, 0) << what_ << ": " << failures_ << " of " << checked_ << " values out of bounds";
}

void Checker::fail(const std::string& message) {
  if (++failures_ <= max_) ADD_FAILURE() << what_ << ": " << message;
}

void Checker::expect(float got, const Allowed& allowed, const std::string& inputs) {
  ++checked_;
  if (allowed.contains(got)) return;
  std::string m = inputs + " -> " + describe(got) + ", allowed " + allowed.str();
  if (!allowed.parts.empty() && !allowed.any_value) {
    const Interval& p = allowed.parts[0];
    float mid = float(p.mid());
    if (std::isfinite(mid)) m += " (" + std::to_string(ulp_distance(got, mid)) + " ULP from its middle)";
  }
  fail(m);
}

void Checker::expect_bits(uint32_t got, uint32_t want, const std::string& inputs) {
  ++checked_;
  if (got == want) return;
  // Two NaNs match whatever their sign and payload: GLSL specifies neither, and x86 picks the
  // payload of one operand or the other depending on the operand order the compiler chose.
  auto is_nan = [](uint32_t b) { return (b & 0x7f800000u) == 0x7f800000u && (b & 0x007fffffu) != 0; };
  if (is_nan(got) && is_nan(want)) return;
  char buf[96];
  std::snprintf(buf, sizeof buf, " -> 0x%08x, want 0x%08x", got, want);
  fail(inputs + buf);
}

void Checker::expect_true(bool ok, const std::string& message) {
  ++checked_;
  if (!ok) fail(message);
}

std::string args_str(std::initializer_list<float> xs) {
  std::string s = "(";
  bool first = true;
  for (float x : xs) {
    s += (first ? "" : ", ") + describe(x);
    first = false;
  }
  return s + ")";
}

}  // namespace fragcheck::testing
