// Constant folding against the interpreter. fragcheck folds IR temporaries computed from
// constants (ir/passes/const_fold.cpp, through ir/eval.cpp); the interpreter computes the same
// ops at run time (interp/exec.cpp). Both claim the scalar semantics of ir/semantics.h, so a
// folded result must be bit-identical to the one the interpreter computes from uniforms.
//
// glslang folds calls on literal arguments itself (in double), which would bypass fragcheck's
// folder. It does not fold intBitsToFloat, so arguments are written as
// intBitsToFloat(ivec4(<bits>)): glslang leaves the whole expression alone, fragcheck's
// folder evaluates it (the test checks the optimized IR has no arithmetic left), and the
// literal bits are exact. One shader holds one folded expression per case, picked by pixel.
// (Locals are variables, which the folder leaves alone, so the bodies keep computations
// inside expressions and store only results.)
//
// A few forms glslang does fold (literal arguments) are then checked against the same
// precision bounds as the run-time results.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <regex>
#include <set>

#include "ir/print.h"
#include "tests/support/precision.h"

namespace fragcheck::testing {
namespace {

using V = std::vector<double>;

std::string int_literal(uint32_t bits) {
  int32_t v = int32_t(bits);
  if (v == INT_MIN) return "(-2147483647 - 1)";
  return std::to_string(v);
}

/// A constant glslang cannot fold, of the given type, with exactly these bits.
std::string opaque(const std::string& type, const Word4& w) {
  std::string iv = "ivec4(" + int_literal(w[0]) + ", " + int_literal(w[1]) + ", " + int_literal(w[2]) + ", " + int_literal(w[3]) + ")";
  if (type == "vec4") return "intBitsToFloat(" + iv + ")";
  if (type == "ivec4") return "floatBitsToInt(intBitsToFloat(" + iv + "))";
  return "floatBitsToUint(intBitsToFloat(" + iv + "))";
}

std::string substitute(const std::string& pattern, const std::vector<std::string>& args) {
  std::string out;
  for (size_t k = 0; k < pattern.size(); ++k) {
    if (pattern[k] == '%' && k + 1 < pattern.size() && pattern[k + 1] >= 'a' && pattern[k + 1] < char('a' + args.size())) {
      out += "(" + args[size_t(pattern[k + 1] - 'a')] + ")";
      ++k;
    } else {
      out += pattern[k];
    }
  }
  return out;
}

/// Op mnemonics in a module dump, except data movement.
std::multiset<std::string> ops_of(const ir::Module& m) {
  std::string t = ir::print_module(m);
  std::regex op(R"(= ([a-z0-9]+) )");
  std::multiset<std::string> out;
  for (auto it = std::sregex_iterator(t.begin(), t.end(), op); it != std::sregex_iterator(); ++it)
    if ((*it)[1] != "mov") out.insert((*it)[1]);
  return out;
}

const char* const kVs = "#version 300 es\nin vec4 position;\nvoid main() { gl_Position = position; }\n";

struct FoldCase {
  std::string body;                // statements over %a, %b, %c writing r0 (and r1)
  std::vector<std::string> types;  // types of %a, %b, %c
  int outputs = 1;
};

/// Runs `fc` on uniforms and as folded constants; expects identical bits.
void check_fold(const FoldCase& fc, const std::vector<std::vector<Word4>>& args) {
  SCOPED_TRACE(fc.body);
  size_t n = args[0].size();
  // run time: the interpreter on uniforms
  Kernel k;
  k.args = fc.types;
  k.outputs = fc.outputs;
  std::vector<std::string> names;
  for (size_t j = 0; j < fc.types.size(); ++j) names.push_back(std::string(1, char('a' + j)));
  k.body = substitute(fc.body, names);
  KernelResult run = run_kernel(k, args);
  ASSERT_TRUE(run.ok) << run.log;
  // compile time: one folded expression per case
  Kernel f;
  f.args = {"vec4"};  // unused, sets the number of cases
  f.outputs = fc.outputs;
  for (size_t i = 0; i < n; ++i) {
    std::vector<std::string> lits;
    for (size_t j = 0; j < fc.types.size(); ++j) lits.push_back(opaque(fc.types[j], args[j][i]));
    f.body += (i ? "else if" : "if") + std::string(" (idx_ == ") + std::to_string(i) + ") {\n" + substitute(fc.body, lits) + "\n}\n";
  }
  std::vector<std::vector<Word4>> dummy{std::vector<Word4>(n, fv(0))};
  KernelResult folded = run_kernel(f, dummy);
  ASSERT_TRUE(folded.ok) << folded.log;
  // The folder must have done the work: the folded shader may only keep the ops of the same
  // case selection with trivial bodies (int(gl_FragCoord), the index, its comparisons).
  Kernel scaffold = f;
  scaffold.body.clear();
  for (size_t i = 0; i < n; ++i)
    scaffold.body += (i ? "else if" : "if") + std::string(" (idx_ == ") + std::to_string(i) + ") r0.x = 1.0;\n";
  frontend::BuildResult con = frontend::build_program({kVs, "v"}, {kernel_source(f, 16), "f"}, frontend::CompileOptions{});
  frontend::BuildResult sca = frontend::build_program({kVs, "v"}, {kernel_source(scaffold, 16), "f"}, frontend::CompileOptions{});
  frontend::CompileOptions raw;
  raw.optimize = false;
  frontend::BuildResult unf = frontend::build_program({kVs, "v"}, {kernel_source(f, 16), "f"}, raw);
  ASSERT_TRUE(con.ok() && sca.ok() && unf.ok());
  std::multiset<std::string> left = ops_of(con.fragment), base = ops_of(sca.fragment);
  EXPECT_GT(ops_of(unf.fragment).size(), base.size()) << "glslang folded everything: the test would not reach fragcheck's folder";
  for (const std::string& op : std::set<std::string>(left.begin(), left.end()))
    EXPECT_EQ(left.count(op), base.count(op)) << "op " << op << " was not folded";
  Checker chk("folded vs interpreted `" + fc.body + "`");
  for (int o = 0; o < fc.outputs; ++o)
    for (size_t i = 0; i < n; ++i)
      for (int c = 0; c < 4; ++c)
        chk.expect_bits(folded.u(i, c, o), run.u(i, c, o), "case " + std::to_string(i) + " output " + std::to_string(o) + " component " + std::to_string(c));
}

std::vector<Word4> float_cases(uint32_t seed, float lo, float hi) {
  std::vector<float> v = random_floats(40, lo, hi, seed);
  for (float x : {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 1e-40f, -1e-40f, 2.5f, -2.5f, 1e30f, INFINITY, -INFINITY, NAN, 3.0f, 0.75f, -0.3f}) v.push_back(x);
  return pack_floats(v);
}

TEST(BuiltinConstantFold, FloatFunctionsMatchTheInterpreter) {
  std::vector<Word4> a = float_cases(1, -4, 4), b = float_cases(2, -4, 4), c = float_cases(3, -1, 1);
  for (const char* body : {"r0 = sin(%a) + cos(%b) * 0.0; r0 = vec4(sin(%a).xy, cos(%a).zw);", "r0 = tan(%a);", "r0 = asin(%c);",
                           "r0 = acos(%c);", "r0 = atan(%a);", "r0 = atan(%a, %b);", "r0 = sinh(%a);", "r0 = cosh(%a);", "r0 = tanh(%a);",
                           "r0 = asinh(%a);", "r0 = acosh(%a);", "r0 = atanh(%c);", "r0 = radians(%a); r1 = degrees(%b);", "r0 = pow(%a, %b);",
                           "r0 = exp(%a); r1 = exp2(%b);", "r0 = log(%a); r1 = log2(%b);", "r0 = sqrt(%a); r1 = inversesqrt(%b);",
                           "r0 = abs(%a); r1 = sign(%b);", "r0 = floor(%a); r1 = ceil(%b);", "r0 = trunc(%a); r1 = round(%b);",
                           "r0 = roundEven(%a); r1 = fract(%b);", "r0 = mod(%a, %b); r1 = mod(%a, %b.x);",
                           "highp vec4 ip; r0 = modf(%a, ip); r1 = ip;", "r0 = min(%a, %b); r1 = max(%a, %b.y);",
                           "r0 = clamp(%a, %b, %b + 1.0); r1 = clamp(%a, -0.5, 0.5);", "r0 = mix(%a, %b, %c); r1 = mix(%a, %b, lessThan(%c, vec4(0.0)));",
                           "r0 = step(%a, %b); r1 = smoothstep(-1.0, 2.0, %a);", "r0 = vec4(isnan(%a)); r1 = vec4(isinf(%a));",
                           "r0 = %a + %b; r1 = %a - %b;", "r0 = %a * %b; r1 = %a / %b;", "r0 = -%a; r1 = %a * 3.0 - 1.0;"}) {
    FoldCase fc{body, {"vec4", "vec4", "vec4"}, 2};
    check_fold(fc, {a, b, c});
  }
}

TEST(BuiltinConstantFold, GeometricMatrixPackingMatchTheInterpreter) {
  std::vector<Word4> a = float_cases(4, -3, 3), b = float_cases(5, -3, 3), c = float_cases(6, 0.2f, 2);
  for (const char* body : {"r0 = vec4(length(%a), distance(%a, %b), dot(%a, %b), length(%a.xy));", "r0.xyz = cross(%a.xyz, %b.xyz);",
                           "r0 = normalize(%a); r1.xyz = normalize(%b.xyz);", "r0 = faceforward(%a, %b, %c); r1 = reflect(%a, normalize(%b));",
                           "r0 = refract(normalize(%a), normalize(%b), %c.x); r1.xy = refract(normalize(%a.xy), normalize(%b.xy), 1.0 / %c.y);",
                           "mat2 m = matrixCompMult(mat2(%a), mat2(%b)); r0 = vec4(m[0], m[1]);",
                           "mat3x2 m = outerProduct(%a.xy, %b.xyz); r0 = vec4(m[0], m[1]); r1.xy = m[2];",
                           "r0 = vec4(determinant(mat4(%a, %b, %c, %a.wzyx)), determinant(mat3(%a.xyz, %b.xyz, %c.xyz)), determinant(mat2(%c)), 0.0);",
                           "mat3 m = inverse(mat3(%a.xyz, %b.xyz, %c.xyz)); r0 = vec4(m[0], m[1].x); r1 = vec4(m[1].yz, m[2].xy);",
                           "mat4 m = inverse(mat4(%a, %b, %c, %a.wzyx + 2.0)); r0 = m[1]; r1 = m[3];",
                           "mat2 m = inverse(mat2(%a)); r0 = vec4(m[0], m[1]); r1 = transpose(mat4(%a, %b, %c, %a))[2];",
                           "r0 = mat4(%a, %b, %c, %a) * %b; r1 = %c * mat4(%a, %b, %c, %a);",
                           "mat3x2 m = mat3x2(%a.xy, %b.xy, %c.xy) * mat3(%a.xyz, %b.xyz, %c.xyz); r0 = vec4(m[0], m[2]);",
                           "r0.x = uintBitsToFloat(packSnorm2x16(%a.xy)); r0.y = uintBitsToFloat(packUnorm2x16(%c.xy)); r0.z = uintBitsToFloat(packHalf2x16(%b.xy));",
                           "r0.xy = unpackSnorm2x16(floatBitsToUint(%a.x)); r0.zw = unpackUnorm2x16(floatBitsToUint(%b.y)); r1.xy = unpackHalf2x16(floatBitsToUint(%c.z));",
                           "r0 = vec4(lessThan(%a, %b)) + 2.0 * vec4(greaterThanEqual(%a, %b)); r1 = vec4(equal(%a, %b)) + 2.0 * vec4(notEqual(%a, %c));",
                           "r0 = vec4(any(lessThan(%a, %b)), all(lessThan(%a, %c)), not(equal(%a, %b)).xy);"}) {
    FoldCase fc{body, {"vec4", "vec4", "vec4"}, 2};
    check_fold(fc, {a, b, c});
  }
}

TEST(BuiltinConstantFold, IntegerOpsAndConversionsMatchTheInterpreter) {
  std::vector<uint32_t> ws;
  for (int32_t v : {0, 1, -1, 2, 7, -7, 31, 32, 33, -33, 100000, INT_MAX, INT_MIN, 123456789, -987654321, 5}) ws.push_back(uint32_t(v));
  std::vector<uint32_t> rev(ws.rbegin(), ws.rend()), rot(ws.begin() + 5, ws.end());
  rot.insert(rot.end(), ws.begin(), ws.begin() + 5);
  std::vector<Word4> a = pack_words(ws), b = pack_words(rev), c = pack_words(rot);
  // x / 0, INT_MIN / -1 and oversized shifts are undefined in GLSL, but fragcheck gives them a
  // value (ir/semantics.h) that folding must reproduce too
  for (const char* body : {"r0 = intBitsToFloat(%a + %b); r1 = intBitsToFloat(%a - %b * %c);",
                           "r0 = intBitsToFloat(%a / %b); r1 = intBitsToFloat(%a % %b);",
                           "r0 = intBitsToFloat(%a & %b | %c); r1 = intBitsToFloat(~%a ^ %b);",
                           "r0 = intBitsToFloat(%a << %b); r1 = intBitsToFloat(%a >> %c);",
                           "r0 = intBitsToFloat(-%a); r1 = intBitsToFloat(abs(%a) + sign(%b) + min(%a, %b) - max(%b, %c) + clamp(%a, -5, 5));",
                           "r0 = vec4(%a); r1 = vec4(lessThan(%a, %b)) + 2.0 * vec4(bvec4(%c));"}) {
    FoldCase fc{body, {"ivec4", "ivec4", "ivec4"}, 2};
    check_fold(fc, {a, b, c});
  }
  for (const char* body : {"r0 = uintBitsToFloat(%a + %b); r1 = uintBitsToFloat(%a - %b * %c);",
                           "r0 = uintBitsToFloat(%a / %b); r1 = uintBitsToFloat(%a % %b);",
                           "r0 = uintBitsToFloat(%a << %b); r1 = uintBitsToFloat(%a >> %c);",
                           "r0 = uintBitsToFloat(min(%a, %b) + max(%b, %c) + clamp(%a, 3u, 9u)); r1 = vec4(%a) + vec4(greaterThan(%a, %b));",
                           "r0 = intBitsToFloat(ivec4(%a)); r1 = uintBitsToFloat(uvec4(ivec4(%b)));"}) {
    FoldCase fc{body, {"uvec4", "uvec4", "uvec4"}, 2};
    check_fold(fc, {a, b, c});
  }
  std::vector<Word4> f = float_cases(7, -3e9f, 3e9f);
  FoldCase conv{"r0 = intBitsToFloat(ivec4(%a)); r1 = uintBitsToFloat(uvec4(abs(%a)));", {"vec4"}, 2};
  check_fold(conv, {f});
}

TEST(BuiltinConstantFold, GlslangFoldedLiteralsStayWithinBounds) {
  // glslang folds these in double; the result must still be one the spec allows.
  struct Lit {
    const char* expr;
    Allowed allowed;
  };
  std::vector<Lit> lits = {
      {"sin(0.5)", sin_iv(double(0.5f))},
      {"cos(2.0)", cos_iv(2.0)},
      {"pow(2.0, 0.5)", exp2_iv(Interval(0.5) * log2_iv(2.0))},
      {"exp(1.25)", exp_iv(1.25)},
      {"log2(10.0)", log2_iv(10.0)},
      {"sqrt(2.0)", sqrt_iv(2.0)},
      {"inversesqrt(3.0)", inversesqrt_iv(3.0)},
      {"normalize(vec3(1.0, 2.0, 3.0)).y", Interval(2.0) / sqrt_iv(dot_iv({1.0, 2.0, 3.0}, {1.0, 2.0, 3.0}))},
      {"length(vec2(3.0, 4.0))", sqrt_iv(dot_iv({3.0, 4.0}, {3.0, 4.0}))},
      {"mod(5.5, 1.25)", Interval(0.5)},
      {"float(7 / 2) + float(-7 / 2) * 10.0", Interval(3.0 - 30.0)},
      {"radians(90.0)", constant(3.14159265358979323846 / 180.0) * Interval(90.0)},
      {"atan(1.0, -1.0)", widen_ulps(3 * 3.14159265358979323846 / 4, 4096)},
  };
  std::string body;
  for (size_t i = 0; i < lits.size(); ++i) body += "if (idx_ == " + std::to_string(i) + ") r0.x = " + lits[i].expr + ";\n";
  Kernel k;
  k.body = body;
  KernelResult r = run_kernel(k, {std::vector<Word4>(lits.size(), fv(0))});
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("glslang-folded literals");
  for (size_t i = 0; i < lits.size(); ++i) chk.expect(r.f(i, 0), lits[i].allowed, lits[i].expr);
}

}  // namespace
}  // namespace fragcheck::testing
