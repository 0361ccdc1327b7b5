// Test support for checking built-ins and operators against the precision GLSL ES 3.00 §4.5.1
// gives for highp (SPEC-NOTES A2), with derived bounds built the way dEQP builds them (A3):
//
//  * binary32 helpers (bits, ULPs, flushing subnormals);
//  * `Interval`: a closed range of reals with arithmetic that rounds *outward* to binary32, so
//    evaluating a built-in's defining equation on intervals gives every result an implementation
//    whose primitives meet A2 may return. Directed rounding of the double computations uses
//    error-free transformations (fma), not the FPU rounding mode;
//  * `Allowed`: a union of intervals (a step function such as floor may take two values; a
//    subnormal input may or may not be flushed);
//  * `run_kernel`: evaluates a GLSL snippet for many inputs in one draw. Inputs come from uniform
//    arrays indexed by gl_FragCoord (never literals, which glslang would fold in double), one
//    case per pixel of a 16-wide target, results read back as raw 32-bit words;
//  * `Checker`: collects per-value failures and reports the first few with full detail.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "frontend/frontend.h"

namespace fragcheck::testing {

// ---------------------------------------------------------------------------------------------
// binary32

uint32_t bits_of(float f);
float float_of(uint32_t b);
/// Spacing of binary32 values at |x|: 2^(e-23) for |x| in [2^e, 2^(e+1)), 2^-149 below 2^-126.
double ulp32(double x);
/// Distance on the ordered line of binary32 values (+0 and -0 are the same point). NaN: huge.
int64_t ulp_distance(float a, float b);
bool is_subnormal(float f);
/// A subnormal becomes a zero of the same sign; other values are unchanged.
float flush(float f);
/// Largest binary32 value <= x and smallest >= x (±inf beyond the range).
float round_down32(double x);
float round_up32(double x);
/// 2^-24: the unit roundoff of binary32.
constexpr double kU32 = 1.0 / 16777216.0;
/// Higham's gamma_n = n u / (1 - n u): the relative bound for n chained correctly rounded ops.
double gamma32(int n);
/// "1.5 (0x3fc00000)".
std::string describe(float f);

// ---------------------------------------------------------------------------------------------
// Interval arithmetic with binary32 rounding (SPEC-NOTES A2, A3)

struct Interval {
  double lo = 0, hi = 0;
  Interval() = default;
  Interval(double v) : lo(v), hi(v) {}  // NOLINT: a point converts implicitly
  Interval(double l, double h) : lo(l), hi(h) {}
  bool contains(double v) const { return lo <= v && v <= hi; }
  bool contains(const Interval& o) const { return lo <= o.lo && o.hi <= hi; }
  double mid() const { return 0.5 * (lo + hi); }
  double mag() const;  // max |v| over the interval
  std::string str() const;
};

Interval hull(const Interval& a, const Interval& b);
/// Every binary32 value a correctly rounded op may return for an exact result in `x`
/// (either neighbour: the rounding mode is undefined), ±0 when x touches the subnormal range
/// (results may be flushed), ±inf past the largest finite value.
Interval round_out(const Interval& x);
/// `x` widened by n ULPs (of binary32 at each end), then rounded out.
Interval widen_ulps(const Interval& x, double n);
/// `x` widened by an absolute amount, then rounded out.
Interval widen_abs(const Interval& x, double a);

/// The float constant a literal (or the compiler) produces for a real constant: either neighbour.
Interval constant(double v);

// Correctly rounded operations (A2: +, -, *, comparisons are exact; conversions correctly rounded)
Interval operator+(const Interval& a, const Interval& b);
Interval operator-(const Interval& a, const Interval& b);
Interval operator*(const Interval& a, const Interval& b);
Interval operator-(const Interval& a);  // exact
/// a / b: 2.5 ULP (A2) when b excludes 0. b containing 0 gives (-inf, inf).
Interval operator/(const Interval& a, const Interval& b);
// Primitive built-ins and their A2/A3 error models
Interval exp2_iv(const Interval& x);        // (3 + 2|x|) ULP
Interval exp_iv(const Interval& x);         // (3 + 2|x|) ULP
Interval log2_iv(const Interval& x);        // 3 ULP outside [0.5, 2], 2^-21 absolute inside
Interval log_iv(const Interval& x);         // same
Interval inversesqrt_iv(const Interval& x); // 2 ULP
Interval sqrt_iv(const Interval& x);        // 1 / inversesqrt(x), exactly 0 at 0 (A2 "inherited")
Interval sin_iv(const Interval& x);         // dEQP: 2^-11 absolute in [-pi, pi], |x| 2^-12 outside
Interval cos_iv(const Interval& x);
Interval floor_iv(const Interval& x);       // exact (monotone step); may cover several integers
Interval abs_iv(const Interval& x);
Interval min_iv(const Interval& a, const Interval& b);
Interval max_iv(const Interval& a, const Interval& b);
Interval clamp_iv(const Interval& x, const Interval& lo, const Interval& hi);
/// Sum_k a_k b_k in any order, fused or not: the exact range widened by gamma_n sum |a_k b_k|.
Interval dot_iv(const std::vector<Interval>& a, const std::vector<Interval>& b);

/// Deterministic pseudo-random binary32 values uniform in [lo, hi] (full 24-bit significands, so
/// products and sums round).
std::vector<float> random_floats(size_t n, float lo, float hi, uint32_t seed);

/// A union of intervals: the set of results the spec allows.
struct Allowed {
  std::vector<Interval> parts;
  bool any_value = false;  // undefined result: only "no crash" is checked
  Allowed() = default;
  Allowed(const Interval& i) : parts{i} {}  // NOLINT
  static Allowed anything() {
    Allowed a;
    a.any_value = true;
    return a;
  }
  Allowed& operator|=(const Allowed& o);
  bool contains(float f) const;
  std::string str() const;
};

/// The binary32 value round-to-nearest-even gives for `exact`, and 0 for a subnormal result
/// (flushing is allowed). For the single operations the tests use this on (+, -, * and / of
/// binary32 values computed in double), rounding the double result again is innocuous
/// (53 >= 2 * 24 + 2), so this is the correctly rounded binary32 result.
Allowed nearest(double exact);

/// Calls `f` on every variant of `args` the spec lets the implementation see (a subnormal
/// argument as itself or flushed to zero; a zero as +0 or -0) and returns the union.
Allowed over_variants(const std::vector<float>& args,
                      const std::function<Allowed(const std::vector<double>&)>& f);

// ---------------------------------------------------------------------------------------------
// Evaluating GLSL for many inputs in one draw

enum class Lang { kEs100, kEs300 };
const char* lang_name(Lang l);

using Word4 = std::array<uint32_t, 4>;
Word4 fv(float x, float y = 0, float z = 0, float w = 0);
Word4 iv(int32_t x, int32_t y = 0, int32_t z = 0, int32_t w = 0);
Word4 uv(uint32_t x, uint32_t y = 0, uint32_t z = 0, uint32_t w = 0);

struct Kernel {
  Lang lang = Lang::kEs300;
  /// GLSL types of the inputs a, b, ... h, a9, ... a12 (at most 12: "vec4", "ivec4", "uvec4";
  /// ES 1.00 has no uvec4).
  std::vector<std::string> args{"vec4"};
  /// Declarations placed before main (helper functions, globals).
  std::string decls;
  /// Statements that read a .. h and assign `highp vec4 r0` (and r1, r2, r3 with `outputs`).
  /// Integer results are returned with intBitsToFloat / uintBitsToFloat.
  std::string body;
  int outputs = 1;
};

struct KernelResult {
  bool ok = false;
  std::string log;  // compile or runtime diagnostics, and the shader, when !ok
  /// out[output][case]: the four 32-bit words written for that case.
  std::vector<std::vector<Word4>> out;
  float f(size_t i, int c, int output = 0) const { return float_of(out[output][i][c]); }
  int32_t i(size_t i, int c, int output = 0) const { return int32_t(out[output][i][c]); }
  uint32_t u(size_t i, int c, int output = 0) const { return out[output][i][c]; }
};

/// The fragment shader `run_kernel` compiles for `k` (for messages). ES 1.00 has one colour
/// output, so a kernel with several is compiled once per output (`es1_output` picks it).
std::string kernel_source(const Kernel& k, int cases_per_draw, int es1_output = 0);
/// Runs `k` once per case: args[j][i] is the value of input j (a, b, ...) for case i. More
/// cases than one 16x16 draw holds are split over several draws of the same program.
KernelResult run_kernel(const Kernel& k, const std::vector<std::vector<Word4>>& args);

/// Splits a list of scalars into vec4 cases (padding the last with zeros).
std::vector<Word4> pack_floats(const std::vector<float>& xs);
std::vector<Word4> pack_words(const std::vector<uint32_t>& xs);

/// The bodies that exercise each genType form of a component-wise function: given
/// "sin(%a)" (or "pow(%a, %b)", "%a + %b" ...) yields bodies for float, vec2, vec3 and vec4
/// arguments whose component k always is the function of component k of the inputs.
std::vector<std::string> gentype_bodies(const std::string& expr_pattern);

/// A reference: the results the spec allows for one component, from its double arguments.
using RefFn = std::function<Allowed(const std::vector<double>&)>;

/// Runs every genType form of `pattern` ("fn(%a, %b)") with float inputs (inputs[j] lists the
/// values of argument j; all lists have the same length) and checks each component of the
/// result against `ref`, evaluated over every variant of its arguments (over_variants).
void check_componentwise(Lang lang, const std::string& pattern,
                         const std::vector<std::vector<float>>& inputs, const RefFn& ref);

/// All pairs (x, y) of xs and ys as two parallel lists.
std::vector<std::vector<float>> all_pairs(const std::vector<float>& xs, const std::vector<float>& ys);

// ---------------------------------------------------------------------------------------------
// Reporting

class Checker {
 public:
  explicit Checker(std::string what, int max_reports = 12) : what_(std::move(what)), max_(max_reports) {}
  ~Checker();
  Checker(const Checker&) = delete;
  Checker& operator=(const Checker&) = delete;

  /// Expects `got` in `allowed`; `inputs` describes the case for the message.
  void expect(float got, const Allowed& allowed, const std::string& inputs);
  /// Expects bit-identical words.
  void expect_bits(uint32_t got, uint32_t want, const std::string& inputs);
  /// Expects a boolean.
  void expect_true(bool ok, const std::string& message);
  int checked() const { return checked_; }
  int failures() const { return failures_; }

 private:
  void fail(const std::string& message);
  std::string what_;
  int max_;
  int checked_ = 0, failures_ = 0;
};

std::string args_str(std::initializer_list<float> xs);

}  // namespace fragcheck::testing
