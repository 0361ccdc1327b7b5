// Operators of GLSL ES 1.00 §5 and GLSL ES 3.00 §5 on scalars and vectors (the matrix ones are
// in builtins_matrix_test.cpp), evaluated by the interpreter on uniform inputs:
//   float + - *      correctly rounded (A2): the round-to-nearest-even binary32 result
//   float /          2.5 ULP for |b| in [2^-126, 2^126]; a non-zero value over 0 is +-inf
//   unary -, comparisons, int/uint + - * / % & | ^ ~ << >>, logical operators   exact; integer
//                    arithmetic wraps (ES 3.00 §4.1.3), / truncates toward zero, % is checked
//                    for non-negative operands only (undefined otherwise), shifts for amounts
//                    in [0, 31]; x / 0, INT_MIN / -1 and larger shifts are undefined and must
//                    only not crash
//   conversions      int(float) truncates toward zero; float(int) correctly rounded (either
//                    neighbour: the rounding mode is undefined); uint(int) and int(uint) keep
//                    the bits; bool(x) is x != 0
// plus the evaluation rules: ++/-- results and side effects, compound assignment of every kind,
// short-circuit && and ||, ?: evaluating only the chosen arm, and the comma operator.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <limits>

#include "tests/support/precision.h"

namespace fragcheck::testing {
namespace {

using V = std::vector<double>;
constexpr float kInf = std::numeric_limits<float>::infinity();

std::vector<float> arith_inputs() {
  std::vector<float> v = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 3.0f, -7.25f, 1e-40f, -3e-39f, 1e-20f, 1e20f, -1e20f,
                          3.4e38f, -3.4e38f, 1.1754944e-38f, 0.1f, 16777216.0f, 1.0000001f, kInf, -kInf, 2.0f};
  for (float x : random_floats(10, -100.0f, 100.0f, 5)) v.push_back(x);
  return v;
}

/// Undefined (NaN) results, such as inf - inf or 0 * inf, allow anything.
Allowed correctly_rounded(double r) { return std::isnan(r) ? Allowed::anything() : nearest(r); }

TEST(OperatorFloat, AddSubMulCorrectlyRounded) {
  auto p = all_pairs(arith_inputs(), arith_inputs());
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "%a + %b", p, [](const V& v) { return correctly_rounded(v[0] + v[1]); });
    check_componentwise(lang, "%a - %b", p, [](const V& v) { return correctly_rounded(v[0] - v[1]); });
    check_componentwise(lang, "%a * %b", p, [](const V& v) { return correctly_rounded(v[0] * v[1]); });
    check_componentwise(lang, "-%a", p, [](const V& v) { return correctly_rounded(-v[0]); });
  }
}

Allowed div_ref(double x, double y) {
  if (y == 0) return x == 0 || std::isnan(x) ? Allowed::anything() : Allowed(Interval(std::copysign(INFINITY, x) * (std::signbit(y) ? -1 : 1)));
  if (std::isinf(x) && std::isinf(y)) return Allowed::anything();
  if (std::isinf(y)) return Allowed(Interval(0.0));  // finite / inf: 0 (IEEE); |y| > 2^126 is unbounded below anyway
  return Allowed(Interval(x) / Interval(y));
}

TEST(OperatorFloat, DivisionWithinTwoAndAHalfUlp) {
  auto p = all_pairs(arith_inputs(), arith_inputs());
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    SCOPED_TRACE(lang_name(lang));
    check_componentwise(lang, "%a / %b", p, [](const V& v) { return div_ref(v[0], v[1]); });
  }
}

TEST(OperatorFloat, VectorScalarForms) {
  // vec op float and float op vec apply the scalar to every component (§5.9)
  std::vector<float> xs = random_floats(64, -10.0f, 10.0f, 21), ss = random_floats(16, -3.0f, 3.0f, 22);
  std::vector<Word4> av = pack_floats(xs), bv;
  for (size_t i = 0; i < av.size(); ++i) bv.push_back(fv(ss[i], ss[(i + 5) % ss.size()]));
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    Kernel k;
    k.lang = lang;
    k.args = {"vec4", "vec4"};
    k.outputs = 4;
    k.body = "r0 = a + b.x; r1 = b.x - a; r2 = a * b.y; r3 = vec4(a.xyz / b.x, b.y / a.w);";
    KernelResult r = run_kernel(k, {av, bv});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk(std::string(lang_name(lang)) + " vector-scalar arithmetic");
    for (size_t i = 0; i < av.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        double x = float_of(av[i][c]), s = float_of(bv[i][0]), t = float_of(bv[i][1]);
        std::string in = args_str({float(x), float(s), float(t)});
        chk.expect(r.f(i, c, 0), nearest(x + s), "a + s " + in);
        chk.expect(r.f(i, c, 1), nearest(s - x), "s - a " + in);
        chk.expect(r.f(i, c, 2), nearest(x * t), "a * t " + in);
        chk.expect(r.f(i, c, 3), c < 3 ? div_ref(x, s) : div_ref(t, x), "division " + in);
      }
  }
}

// ---- integers ---------------------------------------------------------------------------------

std::vector<int32_t> int_inputs() {
  return {0, 1, -1, 2, -2, 7, -7, 100, -100, 65535, -65536, 123456789, -987654321, INT_MAX, INT_MIN, INT_MAX - 1, 46341, 3};
}

std::string istr(int32_t a, int32_t b) { return "(" + std::to_string(a) + ", " + std::to_string(b) + ")"; }

TEST(OperatorInt, ArithmeticWrapsAndDivisionTruncates) {
  std::vector<int32_t> is = int_inputs();
  std::vector<Word4> av, bv;
  for (int32_t x : is)
    for (int32_t y : is) {
      av.push_back(iv(x, x, y, x));
      bv.push_back(iv(y, y, x, y));
    }
  Kernel k;
  k.args = {"ivec4", "ivec4"};
  k.outputs = 4;
  // r0: + - * and unary -;  r1: / and % (guarded: only defined operands are checked)
  k.body = R"(r0 = intBitsToFloat(ivec4(a.x + b.x, a.y - b.y, a.z * b.z, -a.w));
r1 = intBitsToFloat(ivec4(b.x != 0 ? a.x / b.x : 0, (a.y >= 0 && b.y > 0) ? a.y % b.y : 0, 0, 0));
r2 = intBitsToFloat(a + b - a * b);
r3 = intBitsToFloat(ivec4(a.xy / ivec2(b.x == 0 ? 1 : b.x), (a.zw * 2) % ivec2(7)));)";
  KernelResult r = run_kernel(k, {av, bv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("int arithmetic");
  auto wrap = [](int64_t v) { return uint32_t(v); };
  for (size_t i = 0; i < av.size(); ++i) {
    int32_t x = int32_t(av[i][0]), y = int32_t(bv[i][0]);
    std::string in = istr(x, y);
    chk.expect_bits(r.u(i, 0, 0), wrap(int64_t(x) + y), "+ " + in);
    chk.expect_bits(r.u(i, 1, 0), wrap(int64_t(x) - y), "- " + in);
    chk.expect_bits(r.u(i, 2, 0), wrap(int64_t(y) * x), "* " + istr(y, x));
    chk.expect_bits(r.u(i, 3, 0), wrap(-int64_t(x)), "unary - " + in);
    if (y != 0 && !(x == INT_MIN && y == -1)) chk.expect_bits(r.u(i, 0, 1), uint32_t(x / y), "/ " + in);
    if (x >= 0 && y > 0) chk.expect_bits(r.u(i, 1, 1), uint32_t(x % y), "% " + in);
    for (int c = 0; c < 4; ++c) {
      int64_t p = int32_t(av[i][c]), q = int32_t(bv[i][c]);
      chk.expect_bits(r.u(i, c, 2), wrap(int64_t(int32_t(wrap(p + q))) - int32_t(wrap(p * q))), "a + b - a * b component " + std::to_string(c));
    }
    int32_t d = y == 0 ? 1 : y;
    if (!(x == INT_MIN && d == -1)) chk.expect_bits(r.u(i, 0, 3), uint32_t(x / d), "ivec2 / " + in);
    int32_t z = int32_t(wrap(int64_t(int32_t(av[i][2])) * 2)), w = int32_t(wrap(int64_t(x) * 2));
    if (z >= 0) chk.expect_bits(r.u(i, 2, 3), uint32_t(z % 7), "% 7 of " + std::to_string(z));
    if (w >= 0) chk.expect_bits(r.u(i, 3, 3), uint32_t(w % 7), "% 7 of " + std::to_string(w));
  }
}

TEST(OperatorInt, UndefinedDivisionsAndShiftsDoNotCrash) {
  Kernel k;
  k.args = {"ivec4", "ivec4"};
  k.body = R"(ivec4 q = a / b; ivec4 m = a % b; ivec4 s = a << b; ivec4 t = a >> b;
uvec4 ua = uvec4(a), ub = uvec4(b);
uvec4 uq = ua / ub + ua % ub + (ua << ub) + (ua >> ub) + (ua << 40u) + (ua >> uint(b.x));
r0 = intBitsToFloat(q + m + s + t + ivec4(uq) + (a << 33) + (a >> -1));)";
  KernelResult r = run_kernel(k, {{iv(INT_MIN, 5, -5, 0), iv(7, 0, 0, 0)}, {iv(-1, 0, 32, -1), iv(0, 100, -3, 31)}});
  EXPECT_TRUE(r.ok) << r.log;
}

TEST(OperatorUint, ArithmeticWraps) {
  std::vector<uint32_t> us = {0u, 1u, 2u, 3u, 7u, 0x7fffffffu, 0x80000000u, 0xffffffffu, 0xfffffffeu, 65536u, 123456789u, 4000000000u};
  std::vector<Word4> av, bv;
  for (uint32_t x : us)
    for (uint32_t y : us) {
      av.push_back(uv(x, x, x, x));
      bv.push_back(uv(y, y, y, y));
    }
  Kernel k;
  k.args = {"uvec4", "uvec4"};
  k.outputs = 2;
  k.body = R"(r0 = uintBitsToFloat(uvec4(a.x + b.x, a.y - b.y, a.z * b.z, -a.w));
r1 = uintBitsToFloat(uvec4(b.x != 0u ? a.x / b.x : 0u, b.y != 0u ? a.y % b.y : 0u, (a.zw + 1u) / uvec2(3u)));)";
  KernelResult r = run_kernel(k, {av, bv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("uint arithmetic");
  for (size_t i = 0; i < av.size(); ++i) {
    uint32_t x = av[i][0], y = bv[i][0];
    std::string in = "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
    chk.expect_bits(r.u(i, 0, 0), x + y, "+ " + in);
    chk.expect_bits(r.u(i, 1, 0), x - y, "- " + in);
    chk.expect_bits(r.u(i, 2, 0), x * y, "* " + in);
    chk.expect_bits(r.u(i, 3, 0), 0u - x, "unary - " + in);
    if (y) chk.expect_bits(r.u(i, 0, 1), x / y, "/ " + in);
    if (y) chk.expect_bits(r.u(i, 1, 1), x % y, "% " + in);
    chk.expect_bits(r.u(i, 2, 1), (x + 1u) / 3u, "(x + 1) / 3 " + in);
  }
}

TEST(OperatorInt, Es100SmallIntegers) {
  // GLSL ES 1.00 only promises ints in (-2^16, 2^16), and no %: operands keep every result there.
  std::vector<int32_t> is = {0, 1, -1, 2, 7, -7, 100, -100, 255, -255, 13, 180};
  std::vector<Word4> av, bv;
  for (int32_t x : is)
    for (int32_t y : is) {
      av.push_back(iv(x));
      bv.push_back(iv(y));
    }
  Kernel k;
  k.lang = Lang::kEs100;
  k.args = {"ivec4", "ivec4"};
  k.body = R"(int q = 0; if (a.x >= 0 && b.x > 0) q = a.x / b.x;
ivec2 v = ivec2(a.x, -a.x) + b.x; v *= 2; v -= ivec2(1);
r0 = vec4(a.x + b.x, a.x * b.x - b.x, float(q), float(v.x + v.y) + float(-a.x));)";
  KernelResult r = run_kernel(k, {av, bv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("ES 1.00 int arithmetic");
  for (size_t i = 0; i < av.size(); ++i) {
    int32_t x = int32_t(av[i][0]), y = int32_t(bv[i][0]);
    std::string in = istr(x, y);
    chk.expect(r.f(i, 0), Interval(double(x + y)), "+ " + in);
    chk.expect(r.f(i, 1), Interval(double(x * y - y)), "* - " + in);
    chk.expect(r.f(i, 2), Interval(double(x >= 0 && y > 0 ? x / y : 0)), "/ " + in);
    chk.expect(r.f(i, 3), Interval(double(((x + y) * 2 - 1) + ((-x + y) * 2 - 1) - x)), "vector ops " + in);
  }
}

TEST(OperatorBitwise, AndOrXorNotShifts) {
  std::vector<uint32_t> ws = {0u, 1u, 0xffffffffu, 0x80000000u, 0x7fffffffu, 0x12345678u, 0xdeadbeefu, 0x0f0f0f0fu, 0xaaaaaaaau};
  std::vector<Word4> av, bv;
  for (uint32_t x : ws)
    for (uint32_t sh = 0; sh < 32; sh += 3) {
      av.push_back(uv(x, ~x ^ 0x5555u, x * 3u, x));
      bv.push_back(uv(sh, ws[sh % ws.size()], 31u - sh, sh));
    }
  Kernel k;
  k.args = {"uvec4", "uvec4"};
  k.outputs = 4;
  k.body = R"(ivec4 ia = ivec4(a), ib = ivec4(b);
r0 = uintBitsToFloat(uvec4(a.x & b.y, a.y | b.y, a.z ^ b.y, ~a.w));
r1 = intBitsToFloat(ivec4(ia.x & ib.y, ia.y | ib.y, ia.z ^ ib.y, ~ia.w));
r2 = uintBitsToFloat(uvec4(a.x << b.x, a.y >> b.x, a.z << b.z, a.w >> b.z));
r3 = intBitsToFloat(ivec4(ia.x << ib.x, ia.y >> ib.x, ia.z >> b.z, (ia << ib.x).w) + ivec4(0, 0, 0, (ia.xyz >> 3).x * 0));)";
  KernelResult r = run_kernel(k, {av, bv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("bitwise operators");
  auto sar = [](uint32_t x, uint32_t n) { return uint32_t(int32_t(x) >> n); };  // arithmetic (C++20)
  for (size_t i = 0; i < av.size(); ++i) {
    const Word4 &a = av[i], &b = bv[i];
    char in[64];
    std::snprintf(in, sizeof in, "a=%08x,%08x,%08x b=%u,%08x,%u", a[0], a[1], a[2], b[0], b[1], b[2]);
    for (int o : {0, 1}) {
      chk.expect_bits(r.u(i, 0, o), a[0] & b[1], std::string("& ") + in);
      chk.expect_bits(r.u(i, 1, o), a[1] | b[1], std::string("| ") + in);
      chk.expect_bits(r.u(i, 2, o), a[2] ^ b[1], std::string("^ ") + in);
      chk.expect_bits(r.u(i, 3, o), ~a[3], std::string("~ ") + in);
    }
    chk.expect_bits(r.u(i, 0, 2), a[0] << b[0], std::string("uint << ") + in);
    chk.expect_bits(r.u(i, 1, 2), a[1] >> b[0], std::string("uint >> ") + in);
    chk.expect_bits(r.u(i, 2, 2), a[2] << b[2], std::string("uint << ") + in);
    chk.expect_bits(r.u(i, 3, 2), a[3] >> b[2], std::string("uint >> ") + in);
    chk.expect_bits(r.u(i, 0, 3), a[0] << b[0], std::string("int << ") + in);
    chk.expect_bits(r.u(i, 1, 3), sar(a[1], b[0]), std::string("int >> (sign-extending) ") + in);
    chk.expect_bits(r.u(i, 2, 3), sar(a[2], b[2]), std::string("int >> uint ") + in);
    chk.expect_bits(r.u(i, 3, 3), a[3] << b[0], std::string("ivec << int ") + in);
  }
}

// ---- comparisons and logic ----------------------------------------------------------------------

TEST(OperatorCompare, ScalarRelationalAndEquality) {
  std::vector<float> fs = {0.0f, -0.0f, 1.0f, -1.0f, 1e-40f, 1e30f, kInf, -kInf, 1.0000001f};
  std::vector<int32_t> is = {0, 1, -1, INT_MAX, INT_MIN, 7};
  std::vector<Word4> av, bv, cv, dv;
  for (size_t x = 0; x < fs.size(); ++x)
    for (size_t y = 0; y < fs.size(); ++y) {
      av.push_back(fv(fs[x]));
      bv.push_back(fv(fs[y]));
      cv.push_back(iv(is[x % is.size()], int32_t(uint32_t(is[x % is.size()]) ^ 0x80000000u)));
      dv.push_back(iv(is[y % is.size()], int32_t(uint32_t(is[y % is.size()]) ^ 0x80000000u)));
    }
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    Kernel k;
    k.lang = lang;
    k.args = {"vec4", "vec4", "ivec4", "ivec4"};
    k.outputs = 3;
    k.body = R"(float x = a.x, y = b.x; int i = c.x, j = d.x;
r0 = vec4(x < y, x <= y, x > y, x >= y) + 2.0 * vec4(x == y, x != y, 0.0, 0.0);
r1 = vec4(i < j, i <= j, i > j, i >= j) + 2.0 * vec4(i == j, i != j, 0.0, 0.0);)";
    if (lang == Lang::kEs300)
      k.body += "\nuint u = uint(c.y), v = uint(d.y); r2 = vec4(u < v, u <= v, u > v, u >= v) + 2.0 * vec4(u == v, u != v, 0.0, 0.0);";
    KernelResult r = run_kernel(k, {av, bv, cv, dv});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk(std::string(lang_name(lang)) + " scalar comparisons");
    for (size_t i = 0; i < av.size(); ++i) {
      float x = float_of(av[i][0]), y = float_of(bv[i][0]);
      auto want = [](auto p, auto q, int c) {
        return double(c == 0 ? p < q : c == 1 ? p <= q : c == 2 ? p > q : p >= q) + 2.0 * (c == 0 ? p == q : c == 1 ? p != q : 0);
      };
      for (int c = 0; c < 4; ++c) {
        chk.expect(r.f(i, c, 0), over_variants({x, y}, [&](const V& v) { return Allowed(Interval(want(v[0], v[1], c))); }), "float" + args_str({x, y}));
        int32_t p = int32_t(cv[i][0]), q = int32_t(dv[i][0]);
        chk.expect(r.f(i, c, 1), Interval(want(p, q, c)), "int " + istr(p, q));
        if (lang == Lang::kEs300) chk.expect(r.f(i, c, 2), Interval(want(cv[i][1], dv[i][1], c)), "uint " + istr(p, q));
      }
    }
  }
}

TEST(OperatorCompare, AggregateEquality) {
  // == and != on vectors, matrices, structs and (ES 3.00) arrays compare every component
  Kernel k;
  k.args = {"vec4", "vec4"};
  k.decls = "struct S { vec2 p; int n; bool b; };";
  k.body = R"(S s = S(a.xy, int(a.z), a.w > 0.0), t = S(b.xy, int(b.z), b.w > 0.0);
float arr1[2] = float[2](a.x, a.y), arr2[2] = float[2](b.x, b.y);
r0 = vec4(a == b, a.xyz != b.xyz, mat2(a) == mat2(b), s == t) + 2.0 * vec4(arr1 == arr2, s != t, mat2(a) != mat2(b), ivec2(a.xy) == ivec2(b.xy));)";
  std::vector<Word4> av, bv;
  for (int m = 0; m < 32; ++m) {
    av.push_back(fv(1, 2, 3, 4));
    bv.push_back(fv(m & 1 ? 1.0f : 1.5f, m & 2 ? 2.0f : -2.0f, m & 4 ? 3.0f : 3.25f, m & 8 ? 4.0f : -4.0f));
  }
  KernelResult r = run_kernel(k, {av, bv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("aggregate ==");
  for (size_t i = 0; i < av.size(); ++i) {
    bool ex = i & 1, ey = i & 2, ez = i & 4, ew = i & 8;
    bool all4 = ex && ey && ez && ew, all3 = ex && ey && ez;
    // int(3.25) == 3, so the struct's n compares equal either way
    bool s_eq = ex && ey && ew;
    chk.expect(r.f(i, 0), Interval(double(all4) + 2.0 * (ex && ey)), "vec4 ==, arrays ==");
    chk.expect(r.f(i, 1), Interval(double(!all3) + 2.0 * !s_eq), "vec3 !=, struct !=");
    chk.expect(r.f(i, 2), Interval(double(all4) + 2.0 * !all4), "mat2 ==, !=");
    chk.expect(r.f(i, 3), Interval(double(s_eq) + 2.0 * ey), "struct ==, ivec2 == (int(1.5) == 1)");
  }
}

TEST(OperatorLogic, ShortCircuitAndXorNot) {
  // && and || evaluate their right operand only when needed (§5.9); ^^ and ! are plain
  std::vector<Word4> av;
  for (int m = 0; m < 16; ++m) av.push_back(fv(m & 1 ? 1.0f : -1.0f, m & 2 ? 1.0f : -1.0f, m & 4 ? 1.0f : -1.0f, m & 8 ? 1.0f : -1.0f));
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    Kernel k;
    k.lang = lang;
    k.body = R"(int n = 0, m = 0;
bool p = a.x > 0.0, q = a.y > 0.0;
bool and_ = p && (++n > 0 && q);
bool or_ = p || (++m > 0 && q);
bool xor_ = p ^^ q;
bool not_ = !p;
bool nested = (a.z > 0.0 || (n += 10) > 0) && (a.w > 0.0 && (m += 100) > 0);
r0 = vec4(float(and_) + 2.0 * float(or_), float(xor_) + 2.0 * float(not_), float(n), float(m)) + vec4(0.0, 0.0, 0.0, 4.0 * float(nested));)";
    KernelResult r = run_kernel(k, {av});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk(std::string(lang_name(lang)) + " logical operators");
    for (size_t i = 0; i < av.size(); ++i) {
      bool p = i & 1, q = i & 2, z = i & 4, w = i & 8;
      int n = p ? 1 : 0, m = p ? 0 : 1;
      bool nested = z || true;  // (n += 10) > 0 is always true
      if (!z) n += 10;
      nested = nested && w;
      if (w) m += 100;
      std::string in = "p=" + std::to_string(p) + " q=" + std::to_string(q) + " z=" + std::to_string(z) + " w=" + std::to_string(w);
      chk.expect(r.f(i, 0), Interval(double(p && q) + 2.0 * (p || q)), "&& || " + in);
      chk.expect(r.f(i, 1), Interval(double(p != q) + 2.0 * !p), "^^ ! " + in);
      chk.expect(r.f(i, 2), Interval(double(n)), "side effects of && / || right operands (n) " + in);
      chk.expect(r.f(i, 3), Interval(double(m) + 4.0 * nested), "side effects (m), nested result " + in);
    }
  }
}

TEST(OperatorSelection, TernaryEvaluatesOnlyTheChosenArmAndCommaAll) {
  std::vector<Word4> av;
  for (int k = -4; k < 12; ++k) av.push_back(fv(float(k), float(k * 3), float(-k), 0.5f));
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    Kernel k;
    k.lang = lang;
    k.body = R"(int n = 0, m = 0;
float t = a.x > 2.0 ? (n += 1, a.y) : (m += 1, a.z);
vec2 v = a.x < 0.0 ? vec2(a.y, float(n++)) : vec2(float(m++), a.w);
float c = (n += 5, m += 7, a.x + a.w);
r0 = vec4(t, v.x + 1000.0 * v.y, c, float(n) + 100.0 * float(m));)";
    KernelResult r = run_kernel(k, {av});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk(std::string(lang_name(lang)) + " ?: and comma");
    for (size_t i = 0; i < av.size(); ++i) {
      double x = float_of(av[i][0]), y = float_of(av[i][1]), z = float_of(av[i][2]), w = float_of(av[i][3]);
      int n = 0, m = 0;
      double t = x > 2 ? (n += 1, y) : (m += 1, z);
      double vx, vy;
      if (x < 0) {
        vx = y;
        vy = n++;
      } else {
        vx = m++;
        vy = w;
      }
      n += 5;
      m += 7;
      chk.expect(r.f(i, 0), Interval(t), "?: value, x = " + std::to_string(x));
      chk.expect(r.f(i, 1), nearest(vx + 1000.0 * vy), "?: vec2 arm with post-increments, x = " + std::to_string(x));
      chk.expect(r.f(i, 2), nearest(x + w), "comma value");
      chk.expect(r.f(i, 3), Interval(double(n) + 100.0 * m), "side effects of arms and comma, x = " + std::to_string(x));
    }
  }
}

TEST(OperatorSelection, AssignmentsAreExpressionsAndAggregatesSelect) {
  // An assignment (plain or compound) is an expression with the assigned value; chained
  // assignment; ?: on matrices, structs and arrays; integer literals in every base.
  Kernel k;
  k.args = {"vec4"};
  k.outputs = 3;
  k.decls = "struct P { highp vec2 v; highp int n; };";
  k.body = R"(highp vec4 v = a; highp float x, y, z;
highp float t = (v.x = 3.0) + 1.0;
highp float q = (v.y += 2.0) * 2.0;
x = y = z = a.w;
bool c = a.x > 0.0;
highp mat2 m = c ? mat2(a) : mat2(2.0);
P p = c ? P(a.xy, 1) : P(a.zw, 2);
highp float arr[2] = c ? float[2](a.x, a.y) : float[2](a.z, a.w);
r0 = vec4(t, q, v.x, x + y + z);
r1 = vec4(m[0].x + m[1].y, p.v.x + float(p.n) * 100.0, arr[0], arr[1]);
r2 = intBitsToFloat(ivec4(0x7fffffff, 017, 0xFF, int(0xffffffffu)));)";
  std::vector<Word4> av = {fv(1.5f, -2.0f, 4.0f, 0.25f), fv(-1.5f, 6.0f, 7.0f, 8.0f)};
  KernelResult r = run_kernel(k, {av});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("assignment values, aggregate ?:, literals");
  for (size_t i = 0; i < av.size(); ++i) {
    double a[4];
    for (int c = 0; c < 4; ++c) a[c] = float_of(av[i][c]);
    bool c = a[0] > 0;
    chk.expect(r.f(i, 0, 0), Interval(4.0), "(v.x = 3) + 1");
    chk.expect(r.f(i, 1, 0), nearest((a[1] + 2.0) * 2.0), "(v.y += 2) * 2");
    chk.expect(r.f(i, 2, 0), Interval(3.0), "v.x after assignment");
    chk.expect(r.f(i, 3, 0), nearest(3 * a[3]), "x = y = z = a.w");
    chk.expect(r.f(i, 0, 1), c ? nearest(a[0] + a[3]) : Allowed(Interval(4.0)), "?: on mat2");
    chk.expect(r.f(i, 1, 1), c ? nearest(a[0] + 100.0) : nearest(a[2] + 200.0), "?: on a struct");
    chk.expect(r.f(i, 2, 1), Interval(c ? a[0] : a[2]), "?: on an array [0]");
    chk.expect(r.f(i, 3, 1), Interval(c ? a[1] : a[3]), "?: on an array [1]");
    chk.expect_bits(r.u(i, 0, 2), 0x7fffffffu, "0x7fffffff");
    chk.expect_bits(r.u(i, 1, 2), 15u, "017 (octal)");
    chk.expect_bits(r.u(i, 2, 2), 255u, "0xFF");
    chk.expect_bits(r.u(i, 3, 2), 0xffffffffu, "int(0xffffffffu)");
  }
}

// ---- ++ / -- and compound assignment ------------------------------------------------------------

TEST(OperatorIncDec, PreAndPostResultsAndSideEffects) {
  std::vector<Word4> av, bv;
  for (int k = -5; k < 11; ++k) {
    av.push_back(fv(float(k) * 1.5f, 16777216.0f, -0.5f, 1e-3f * float(k)));
    bv.push_back(iv(k, INT_MAX, k * 7, -k));
  }
  for (Lang lang : {Lang::kEs100, Lang::kEs300}) {
    Kernel k;
    k.lang = lang;
    k.args = {"vec4", "ivec4"};
    k.outputs = 3;
    k.body = R"(highp float f = a.x; highp float f1 = f++; highp float f2 = ++f; highp float f3 = f--; highp float f4 = --f;
highp vec4 v = a; highp vec4 v1 = v++; highp vec4 v2 = --v; v.y++; --v.z;
highp int i = b.x; int i1 = i++; int i2 = ++i; int i3 = i--; int i4 = --i; i--;
highp ivec2 iv2 = b.xz; ivec2 w1 = iv2--; ivec2 w2 = ++iv2; iv2.y++;
float arr[3]; arr[0] = 1.0; arr[1] = 2.0; arr[2] = 3.0; int ix = int(mod(float(b.z) + 300.0, 3.0));
float old = arr[ix]++; ++arr[ix];
r0 = vec4(f1, f2, f3, f4) + vec4(0.0, 0.0, 0.0, f - a.x);
r1 = vec4(v1.x, v2.x, v.y, v.z);
r2 = vec4(float(i1) + 100.0 * float(i2) + 10000.0 * float(i3), float(i4) - float(i) * 1000.0, float(w1.x + w2.y * 100 + iv2.y * 10000), old + arr[ix] * 100.0);)";
    if (lang == Lang::kEs100)  // ES 1.00 ints: keep magnitudes inside +-2^16
      for (Word4& w : bv) w[1] = 1000u;
    KernelResult r = run_kernel(k, {av, bv});
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk(std::string(lang_name(lang)) + " ++/--");
    for (size_t i = 0; i < av.size(); ++i) {
      float x = float_of(av[i][0]);
      float f = x, f1 = f++, f2 = ++f, f3 = f--, f4 = --f;
      chk.expect(r.f(i, 0, 0), nearest(f1), "f++ of " + describe(x));
      chk.expect(r.f(i, 1, 0), nearest(f2), "++f");
      chk.expect(r.f(i, 2, 0), nearest(f3), "f--");
      chk.expect(r.f(i, 3, 0), nearest(double(f4) + double(f - x)), "--f and final f");
      float vy = float_of(av[i][1]), vz = float_of(av[i][2]);
      chk.expect(r.f(i, 0, 1), nearest(x), "v++ result");
      chk.expect(r.f(i, 1, 1), nearest(float(x + 1.0f) - 1.0f), "--v");
      chk.expect(r.f(i, 2, 1), nearest(float(float(vy + 1.0f) - 1.0f) + 1.0f), "v.y++");
      chk.expect(r.f(i, 3, 1), nearest(float(float(vz + 1.0f) - 1.0f) - 1.0f), "--v.z");
      int32_t b = int32_t(bv[i][0]);
      int32_t n = b, n1 = n++, n2 = ++n, n3 = n--, n4 = --n;
      n--;
      chk.expect(r.f(i, 0, 2), nearest(n1 + 100.0 * n2 + 10000.0 * n3), "int ++/-- of " + std::to_string(b));
      chk.expect(r.f(i, 1, 2), nearest(n4 - 1000.0 * n), "--i and final i");
      int32_t wx = b, wy = int32_t(bv[i][2]);
      int32_t w1x = wx--;
      wy--;
      ++wx;
      ++wy;
      int32_t w2y = wy;
      wy++;
      chk.expect(r.f(i, 2, 2), nearest(double(w1x) + w2y * 100.0 + wy * 10000.0), "ivec2 ++/--");
      int ix = (int32_t(bv[i][2]) + 300) % 3;
      chk.expect(r.f(i, 3, 2), nearest(double(ix + 1) + (ix + 3) * 100.0), "arr[i]++ then ++arr[i], i = " + std::to_string(ix));
    }
  }
}

TEST(OperatorIncDec, UintStructMatrixTargetsAndWrapping) {
  // ES 3.00: integer ++/-- wrap like + and -; ++ and -- also apply to struct fields, matrix
  // columns and swizzles
  std::vector<Word4> av;
  for (uint32_t x : {0u, 1u, 0xffffffffu, 0x7fffffffu, 0x80000000u, 12345u}) av.push_back(uv(x, x ^ 0x80000000u, x * 7u, x + 3u));
  Kernel k;
  k.args = {"uvec4"};
  k.outputs = 3;
  k.decls = "struct S { highp int n; highp vec2 v; };";
  k.body = R"(highp uint u = a.x; highp uint u1 = u--; highp uint u2 = --u; highp uint u3 = u++;
highp int i = int(a.y); highp int i1 = ++i; highp int i2 = i++;
highp uvec2 w = a.zw; w++; --w.y;
S s = S(int(a.x), vec2(float(a.x & 255u), 0.5)); s.n++; --s.v.x; s.v++;
highp mat2 m = mat2(float(a.x & 15u)); m[1]++; --m[0].x;
r0 = uintBitsToFloat(uvec4(u1, u2, u3, u));
r1 = intBitsToFloat(ivec4(i1, i2, i, s.n));
r2 = vec4(s.v, m[0].x + 10.0 * m[0].y, m[1].x + 10.0 * m[1].y) + vec4(0.0, 0.0, 0.0, 100.0 * float(w.x - a.z - 1u) + 1000.0 * float(w.y - a.w));)";
  KernelResult r = run_kernel(k, {av});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("uint/int wrapping ++/--, struct and matrix targets");
  for (size_t i = 0; i < av.size(); ++i) {
    uint32_t x = av[i][0], u = x;
    uint32_t u1 = u--, u2 = --u, u3 = u++;
    std::string in = "a.x = " + std::to_string(x);
    chk.expect_bits(r.u(i, 0, 0), u1, "u-- " + in);
    chk.expect_bits(r.u(i, 1, 0), u2, "--u " + in);
    chk.expect_bits(r.u(i, 2, 0), u3, "u++ " + in);
    chk.expect_bits(r.u(i, 3, 0), u, "final u " + in);
    uint32_t n = av[i][1];
    chk.expect_bits(r.u(i, 0, 1), n + 1u, "++i (wraps at INT_MAX) " + in);
    chk.expect_bits(r.u(i, 1, 1), n + 1u, "i++ " + in);
    chk.expect_bits(r.u(i, 2, 1), n + 2u, "final i " + in);
    chk.expect_bits(r.u(i, 3, 1), x + 1u, "s.n++ " + in);
    double f = double(x & 255u), d = double(x & 15u);
    chk.expect(r.f(i, 0, 2), Interval(f - 1 + 1), "--s.v.x then s.v++ " + in);
    chk.expect(r.f(i, 1, 2), Interval(1.5), "s.v++ " + in);
    chk.expect(r.f(i, 2, 2), Interval((d - 1) + 10.0 * 0.0), "--m[0].x " + in);
    chk.expect(r.f(i, 3, 2), Interval(1.0 + 10.0 * (d + 1) + 0.0), "m[1]++, uvec ++ and --w.y " + in);
  }
}

TEST(OperatorAssign, CompoundAssignmentOfEveryKind) {
  std::vector<Word4> av, bv, cv;
  for (int k = 0; k < 48; ++k) {
    float x = random_floats(1, -50.0f, 50.0f, uint32_t(k))[0], y = random_floats(1, 0.5f, 9.0f, uint32_t(k + 100))[0];
    av.push_back(fv(x, y, x * 0.5f, -y));
    bv.push_back(iv(k * 37 - 800, k % 9 + 1, k % 31, int32_t(0x9e3779b9u * uint32_t(k))));
    cv.push_back(uv(uint32_t(k) * 0x01000193u, uint32_t(k % 7 + 1), uint32_t(k % 32), 0xffffffffu - uint32_t(k)));
  }
  Kernel k;
  k.args = {"vec4", "ivec4", "uvec4"};
  k.outputs = 4;
  k.body = R"(highp float f = a.x; f += a.y; f -= a.z; f *= a.w; f /= a.y;
highp vec3 v = a.xyz; v += a.w; v *= vec3(a.y); v -= a.xyz; v /= 2.0;
highp int i = b.x; i += b.y; i -= b.z; i *= b.y; i /= b.y; highp int j = b.w; j %= 1000; j = abs(j); j %= b.y;
highp int s = b.w; s <<= b.z; highp int t = b.w; t >>= b.z; highp int x = b.w; x &= b.x; x |= b.y; x ^= b.z;
highp uint u = c.x; u += c.y; u -= c.w; u *= c.y; u /= c.y; u %= 1000u; u <<= c.z; u >>= 3u; u &= c.w; u |= c.y; u ^= c.x;
highp ivec2 iv = b.xy; iv += 3; iv *= ivec2(2, -3); iv >>= 1; iv <<= ivec2(1, 2);
r0 = vec4(f, v);
r1 = intBitsToFloat(ivec4(i, j, s, t));
r2 = intBitsToFloat(ivec4(x, iv, 0)); r2.w = uintBitsToFloat(u);)";
  KernelResult r = run_kernel(k, {av, bv, cv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("compound assignment");
  for (size_t i = 0; i < av.size(); ++i) {
    double a[4], c0 = cv[i][0];
    for (int q = 0; q < 4; ++q) a[q] = float_of(av[i][q]);
    // float chain: each step one rounded op (the division within 2.5 ULP)
    Interval f = ((Interval(a[0]) + Interval(a[1])) - Interval(a[2])) * Interval(a[3]);
    chk.expect(r.f(i, 0, 0), f / Interval(a[1]), "float += -= *= /=");
    for (int q = 0; q < 3; ++q) {
      Interval v = ((Interval(a[q]) + Interval(a[3])) * Interval(a[1]) - Interval(a[q])) / Interval(2.0);
      chk.expect(r.f(i, q + 1, 0), v, "vec3 compound, component " + std::to_string(q));
    }
    int32_t b[4];
    for (int q = 0; q < 4; ++q) b[q] = int32_t(bv[i][q]);
    int32_t iv_ = int32_t((uint32_t(b[0] + b[1] - b[2]) * uint32_t(b[1]))) / b[1];
    int32_t j = std::abs(b[3] % 1000) % b[1];
    int32_t s = int32_t(uint32_t(b[3]) << b[2]), t = b[3] >> b[2];
    int32_t x = ((b[3] & b[0]) | b[1]) ^ b[2];
    chk.expect_bits(r.u(i, 0, 1), uint32_t(iv_), "int += -= *= /=");
    chk.expect_bits(r.u(i, 1, 1), uint32_t(j), "int %=");
    chk.expect_bits(r.u(i, 2, 1), uint32_t(s), "int <<=");
    chk.expect_bits(r.u(i, 3, 1), uint32_t(t), "int >>=");
    chk.expect_bits(r.u(i, 0, 2), uint32_t(x), "int &= |= ^=");
    int32_t v0 = ((b[0] + 3) * 2) >> 1, v1 = ((b[1] + 3) * -3) >> 1;
    chk.expect_bits(r.u(i, 1, 2), uint32_t(v0) << 1, "ivec2 compound x");
    chk.expect_bits(r.u(i, 2, 2), uint32_t(v1) << 2, "ivec2 compound y");
    uint32_t u = uint32_t(c0);
    u += cv[i][1];
    u -= cv[i][3];
    u *= cv[i][1];
    u /= cv[i][1];
    u %= 1000u;
    u <<= cv[i][2];
    u >>= 3u;
    u &= cv[i][3];
    u |= cv[i][1];
    u ^= cv[i][0];
    chk.expect_bits(r.u(i, 3, 2), u, "uint compound of every kind");
  }
}

TEST(OperatorAssign, SwizzleDynamicAndVectorScalarForms) {
  // Compound assignment through overlapping swizzles (the right side is read first), matrix
  // columns, dynamically indexed arrays, v *= m on a swizzle; integer vector-scalar bit ops and
  // %, and unary +.
  std::vector<Word4> av, bv;
  for (int k = 0; k < 32; ++k) {
    av.push_back(fv(float(k) - 7.5f, 2.25f, -float(k) * 0.5f, 3.0f));
    bv.push_back(iv(k * 1237 - 9000, k % 3, k % 5 + 1, int32_t(0x0f0f0f0fu ^ uint32_t(k))));
  }
  Kernel k;
  k.args = {"vec4", "ivec4"};
  k.outputs = 4;
  k.body = R"(highp vec4 v = a; v.xy += v.yx; v.yzw *= v.xyz;
highp mat2 m = mat2(a); m[1] *= 2.0; m[0] += m[1];
highp float arr[3]; arr[0] = a.x; arr[1] = a.y; arr[2] = a.z; int i = b.y, j = (b.y + 1) % 3; arr[i] += arr[j]; arr[j] *= arr[i];
highp vec4 w = a; w.zx *= mat2(1.0, 2.0, 3.0, 4.0);
highp ivec4 p = b & b.w; highp ivec4 q = (b | 3) ^ b.x; highp ivec3 t = abs(b.xyz) % b.z; highp ivec2 sh = b.xy << 2; sh >>= ivec2(1);
r0 = v; r1 = vec4(m[0], m[1]) + vec4(0.0 * +a.x);
r2 = vec4(arr[0], arr[1], arr[2], w.x + 1000.0 * w.z);
r3 = intBitsToFloat(ivec4(p.x + p.w, q.y, t.x + t.y * 3, sh.x));)";
  KernelResult r = run_kernel(k, {av, bv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("assignment targets and vector-scalar forms");
  for (size_t n = 0; n < av.size(); ++n) {
    double a[4];
    int32_t b[4];
    for (int c = 0; c < 4; ++c) a[c] = float_of(av[n][c]), b[c] = int32_t(bv[n][c]);
    // v.xy += v.yx reads (a.y, a.x) first; then v.yzw *= v.xyz with the updated v
    float vx = float(a[0] + a[1]), vy = float(a[1] + a[0]);
    chk.expect(r.f(n, 0, 0), nearest(vx), "v.xy += v.yx (x)");
    chk.expect(r.f(n, 1, 0), nearest(double(vy) * vx), "v.yzw *= v.xyz (y)");
    chk.expect(r.f(n, 2, 0), nearest(double(float(a[2])) * vy), "v.yzw *= v.xyz (z)");
    chk.expect(r.f(n, 3, 0), nearest(double(float(a[3])) * float(a[2])), "v.yzw *= v.xyz (w)");
    chk.expect(r.f(n, 0, 1), nearest(a[0] + 2 * a[2]), "m[0] += m[1] (x)");
    chk.expect(r.f(n, 1, 1), nearest(a[1] + 2 * a[3]), "m[0] += m[1] (y)");
    chk.expect(r.f(n, 2, 1), nearest(2 * a[2]), "m[1] *= 2.0");
    double arr[3] = {a[0], a[1], a[2]};
    int i = b[1], j = (b[1] + 1) % 3;
    arr[i] = float(arr[i] + arr[j]);
    arr[j] = float(arr[j] * arr[i]);
    for (int c = 0; c < 3; ++c) chk.expect(r.f(n, c, 2), nearest(arr[c]), "arr[i] += arr[j]; arr[j] *= arr[i], i = " + std::to_string(i));
    // w.zx *= M: (z, x) * M = (z * 1 + x * 2, z * 3 + x * 4) goes to (z, x)
    Interval wz = dot_iv({a[2], a[0]}, {1.0, 2.0}), wx = dot_iv({a[2], a[0]}, {3.0, 4.0});
    chk.expect(r.f(n, 3, 2), wx + Interval(1000.0) * wz, "w.zx *= mat2");
    chk.expect_bits(r.u(n, 0, 3), uint32_t((b[0] & b[3]) + (b[3] & b[3])), "ivec & int");
    chk.expect_bits(r.u(n, 1, 3), uint32_t((b[1] | 3) ^ b[0]), "(ivec | int) ^ int");
    chk.expect_bits(r.u(n, 2, 3), uint32_t(std::abs(b[0]) % b[2] + (std::abs(b[1]) % b[2]) * 3), "ivec % int");
    chk.expect_bits(r.u(n, 3, 3), uint32_t(int32_t(uint32_t(b[0]) << 2) >> 1), "ivec << int, >>= ivec");
  }
}

// ---- conversions --------------------------------------------------------------------------------

TEST(OperatorConvert, IntFloatUintBool) {
  std::vector<float> fs = {0.0f, -0.0f, 0.5f, -0.5f, 1.5f, -1.5f, 2.9999998f, -2.9999998f, 123456.78f, -123456.78f,
                           1e9f, -1e9f, 2147483520.0f, -2147483648.0f, 1e-40f, 0.99999994f, 4294967040.0f};
  std::vector<int32_t> is = {0, 1, -1, 16777217, -16777217, 2147483647, INT_MIN, 123456789, 33554435, 7};
  std::vector<Word4> av, bv;
  for (size_t k = 0; k < std::max(fs.size(), is.size()); ++k) {
    av.push_back(fv(fs[k % fs.size()]));
    bv.push_back(iv(is[k % is.size()]));
  }
  Kernel k;
  k.args = {"vec4", "ivec4"};
  k.outputs = 4;
  k.body = R"(float x = a.x; int n = b.x;
r0 = intBitsToFloat(ivec4(int(x), abs(x) < 2147483520.0 ? int(x) : 0, int(bool(x)), int(bool(n))));
r1 = vec4(float(n), float(uint(n)), float(bool(n)), float(x < 0.0 ? 0u : uint(x)));
r2 = uintBitsToFloat(uvec4(uint(n), uint(int(uint(n))), uint(bool(uint(n))), uint(true) + uint(false)));
r3 = vec4(ivec2(a.xy), bvec2(b.xy)) + vec4(0.0, 0.0, vec2(ivec2(bvec2(vec2(x, 0.0)))) * 10.0);)";
  KernelResult r = run_kernel(k, {av, bv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("conversions");
  for (size_t i = 0; i < av.size(); ++i) {
    float x = float_of(av[i][0]);
    int32_t n = int32_t(bv[i][0]);
    std::string in = describe(x) + ", " + std::to_string(n);
    // int(float) truncates toward zero; undefined outside the int range (not checked there)
    bool in_range = std::fabs(x) < 2147483648.0f;
    if (in_range) chk.expect_bits(r.u(i, 0, 0), uint32_t(int32_t(std::trunc(x))), "int(float) " + in);
    chk.expect_bits(r.u(i, 1, 0), std::fabs(x) < 2147483520.0f ? uint32_t(int32_t(std::trunc(x))) : 0u, "int(float) " + in);
    chk.expect_true(r.i(i, 2, 0) == (x != 0) || (is_subnormal(x) && r.i(i, 2, 0) == 0), "int(bool(float)) " + in);
    chk.expect_bits(r.u(i, 3, 0), n != 0 ? 1u : 0u, "int(bool(int)) " + in);
    chk.expect(r.f(i, 0, 1), round_out(double(n)), "float(int) " + in);
    chk.expect(r.f(i, 1, 1), round_out(double(uint32_t(n))), "float(uint(int)) " + in);
    chk.expect(r.f(i, 2, 1), Interval(n != 0 ? 1.0 : 0.0), "float(bool(int)) " + in);
    if (x >= 0 && x < 4294967296.0f) chk.expect(r.f(i, 3, 1), round_out(std::trunc(double(x))), "float(uint(float)) " + in);
    chk.expect_bits(r.u(i, 0, 2), uint32_t(n), "uint(int) keeps the bits " + in);
    chk.expect_bits(r.u(i, 1, 2), uint32_t(n), "uint(int(uint(int))) " + in);
    chk.expect_bits(r.u(i, 2, 2), n != 0 ? 1u : 0u, "uint(bool(uint)) " + in);
    chk.expect_bits(r.u(i, 3, 2), 1u, "uint(true) + uint(false)");
    if (in_range) chk.expect(r.f(i, 0, 3), round_out(std::trunc(double(x))), "ivec2(vec2) " + in);
    chk.expect(r.f(i, 2, 3), over_variants({x}, [&](const V& v) { return Allowed(Interval(double(n != 0) + 10.0 * (v[0] != 0))); }),
               "bvec2(ivec2) and ivec2(bvec2(vec2)) " + in);
  }
  Kernel bad;  // out-of-range and NaN conversions are undefined: no crash
  bad.body = "r0 = intBitsToFloat(ivec4(int(a.x), int(a.y), int(uint(a.z)), int(uint(a.w))));";
  EXPECT_TRUE(run_kernel(bad, {{fv(1e20f, -1e20f, -5.0f, std::nanf(""))}}).ok);
}

TEST(OperatorConvert, Es100Conversions) {
  // GLSL ES 1.00 constructors convert: int(float) drops the fraction, float(int) is exact for
  // these magnitudes, bool(x) is x != 0, and booleans become 0 or 1.
  std::vector<float> fs = {0.0f, -0.0f, 0.5f, -0.5f, 1.5f, -1.5f, 2.9999998f, -2.9999998f, 1234.75f, -1234.75f, 1e-40f, 65535.5f};
  std::vector<Word4> av, bv;
  for (size_t k = 0; k < fs.size(); ++k) {
    av.push_back(fv(fs[k], fs[(k + 3) % fs.size()]));
    bv.push_back(iv(int32_t(k) * 997 - 5000, int32_t(k % 2)));
  }
  Kernel k;
  k.lang = Lang::kEs100;
  k.args = {"vec4", "ivec4"};
  k.outputs = 2;
  k.body = R"(r0 = vec4(float(int(a.x)), float(bool(a.x)), float(b.x), float(int(bool(b.x))));
ivec2 t = ivec2(a.xy); bvec2 z = bvec2(a.xy);
r1 = vec4(vec2(t), vec2(z)) + vec4(0.0, 0.0, 10.0 * vec2(bvec2(b.xy)));)";
  KernelResult r = run_kernel(k, {av, bv});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("ES 1.00 conversions");
  for (size_t i = 0; i < av.size(); ++i) {
    float x = float_of(av[i][0]), y = float_of(av[i][1]);
    int32_t n = int32_t(bv[i][0]), m = int32_t(bv[i][1]);
    std::string in = args_str({x, y}) + " " + istr(n, m);
    auto b = [](float v) { return over_variants({v}, [](const V& w) { return Allowed(Interval(w[0] != 0 ? 1.0 : 0.0)); }); };
    chk.expect(r.f(i, 0, 0), Interval(std::trunc(double(x))), "float(int(float)) " + in);
    chk.expect(r.f(i, 1, 0), b(x), "float(bool(float)) " + in);
    chk.expect(r.f(i, 2, 0), Interval(double(n)), "float(int) " + in);
    chk.expect(r.f(i, 3, 0), Interval(n != 0 ? 1.0 : 0.0), "int(bool(int)) " + in);
    chk.expect(r.f(i, 0, 1), Interval(std::trunc(double(x))), "ivec2(vec2).x " + in);
    chk.expect(r.f(i, 1, 1), Interval(std::trunc(double(y))), "ivec2(vec2).y " + in);
    Allowed zx = b(x), zy = b(y);
    Allowed ex, ey;
    for (const Interval& p : zx.parts) ex |= Interval(p.lo + 10.0 * (n != 0));
    for (const Interval& p : zy.parts) ey |= Interval(p.lo + 10.0 * (m != 0));
    chk.expect(r.f(i, 2, 1), ex, "bvec2(vec2).x, bvec2(ivec2) " + in);
    chk.expect(r.f(i, 3, 1), ey, "bvec2(vec2).y, bvec2(ivec2) " + in);
  }
}

}  // namespace
}  // namespace fragcheck::testing
