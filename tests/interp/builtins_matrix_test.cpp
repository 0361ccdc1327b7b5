// Matrix functions (GLSL ES 1.00 §8.5, GLSL ES 3.00 §8.5) and the linear-algebra operators
// (GLSL ES 3.00 §5.10): every matrix shape, square and (ES 3.00) non-square. Bounds:
//   matrixCompMult, outerProduct, scalar * matrix, matrix +- matrix   one correctly rounded
//                    op per component: the round-to-nearest-even binary32 result of the double
//   transpose        exact (a permutation)
//   matrix / matrix  2.5 ULP per component (A2 division)
//   M * v, v * M, A * B   each component is a dot product: any order, fused or not, within
//                    gamma_n * sum |a_k b_k| of the exact value (n = inner size)
//   determinant      undefined in the spec (A2). Its defining equation is the cofactor
//                    expansion; any evaluation order of it makes at most n(n+1)/2 - 1 roundings
//                    along a path, so |err| <= gamma_k * perm(|M|) with k = n(n+1)/2 - 1. The
//                    test allows gamma_{n*n} * perm(|M|) (k = 4, 9, 16): a reasonable bound that
//                    still catches any wrong term or sign.
//   inverse          adjugate / determinant: each cofactor within gamma_{(n-1)^2} perm(|minor|),
//                    the determinant as above, then one 2.5 ULP reciprocal and a rounded
//                    multiply (cofactor / det directly is inside that). Matrices are
//                    well-conditioned so the bound is meaningful.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/precision.h"

namespace fragcheck::testing {
namespace {

using Mat = std::vector<double>;  // column-major, cols * rows
const char* kSwz[5] = {"", ".x", ".xy", ".xyz", ""};
const char* kArg[12] = {"a", "b", "c", "d", "e", "f", "g", "h", "a9", "a10", "a11", "a12"};

std::string mat_type(int cols, int rows) {
  return cols == rows ? "mat" + std::to_string(cols) : "mat" + std::to_string(cols) + "x" + std::to_string(rows);
}
/// "mat3x2(a.xy, b.xy, c.xy)" from the inputs starting at `first`.
std::string mat_ctor(int cols, int rows, int first) {
  std::string s = mat_type(cols, rows) + "(";
  for (int c = 0; c < cols; ++c) s += std::string(c ? ", " : "") + kArg[first + c] + kSwz[rows];
  return s + ")";
}
std::string vec_of(int n, int arg) { return std::string(kArg[arg]) + kSwz[n]; }

/// Random matrices as `cols` inputs (one vec4 column each), `count` cases.
std::vector<std::vector<Word4>> random_mats(int cols, size_t count, uint32_t seed, float diag = 0) {
  std::vector<std::vector<Word4>> out(static_cast<size_t>(cols));
  std::vector<float> r = random_floats(count * size_t(cols) * 4, -2.0f, 2.0f, seed);
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < cols; ++c) {
      Word4 w;
      for (int k = 0; k < 4; ++k) w[k] = bits_of(r[(i * cols + c) * 4 + k] + (k == c ? diag : 0.0f));
      out[size_t(c)].push_back(w);
    }
  return out;
}

Mat mat_of(const std::vector<std::vector<Word4>>& args, int first, int cols, int rows, size_t i) {
  Mat m;
  for (int c = 0; c < cols; ++c)
    for (int r = 0; r < rows; ++r) m.push_back(float_of(args[size_t(first + c)][i][r]));
  return m;
}

std::string mat_str(const Mat& m, int cols, int rows) {
  std::string s = "[";
  for (int c = 0; c < cols; ++c) {
    s += c ? "; " : "";
    for (int r = 0; r < rows; ++r) s += (r ? ", " : "") + describe(float(m[size_t(c * rows + r)]));
  }
  return s + "]";
}

/// Writes the columns of a matrix expression to r0..r(cols-1).
std::string store_columns(const std::string& expr, int cols, int rows) {
  std::string s = "highp " + mat_type(cols, rows) + " m_ = " + expr + ";\n";
  for (int c = 0; c < cols; ++c) s += "r" + std::to_string(c) + kSwz[rows] + " = m_[" + std::to_string(c) + "];\n";
  return s;
}

KernelResult run(Lang lang, int nargs, const std::string& body, int outputs, const std::vector<std::vector<Word4>>& args) {
  Kernel k;
  k.lang = lang;
  k.args.assign(size_t(nargs), "vec4");
  k.body = body;
  k.outputs = outputs;
  return run_kernel(k, args);
}

std::vector<std::pair<int, int>> shapes(Lang lang) {
  if (lang == Lang::kEs100) return {{2, 2}, {3, 3}, {4, 4}};
  std::vector<std::pair<int, int>> s;
  for (int c = 2; c <= 4; ++c)
    for (int r = 2; r <= 4; ++r) s.push_back({c, r});
  return s;
}

TEST(BuiltinMatrix, MatrixCompMult) {
  for (Lang lang : {Lang::kEs100, Lang::kEs300})
    for (auto [cols, rows] : shapes(lang)) {
      auto A = random_mats(cols, 40, 100 + cols * 5 + rows), B = random_mats(cols, 40, 200 + cols * 5 + rows);
      std::vector<std::vector<Word4>> args = A;
      args.insert(args.end(), B.begin(), B.end());
      KernelResult r = run(lang, 2 * cols, store_columns("matrixCompMult(" + mat_ctor(cols, rows, 0) + ", " + mat_ctor(cols, rows, cols) + ")", cols, rows), cols, args);
      ASSERT_TRUE(r.ok) << r.log;
      Checker chk(std::string(lang_name(lang)) + " matrixCompMult " + mat_type(cols, rows));
      for (size_t i = 0; i < A[0].size(); ++i) {
        Mat a = mat_of(args, 0, cols, rows, i), b = mat_of(args, cols, cols, rows, i);
        for (int c = 0; c < cols; ++c)
          for (int q = 0; q < rows; ++q)
            chk.expect(r.f(i, q, c), nearest(a[c * rows + q] * b[c * rows + q]), mat_str(a, cols, rows) + " .* " + mat_str(b, cols, rows));
      }
    }
}

TEST(BuiltinMatrix, OuterProduct) {
  for (auto [cols, rows] : shapes(Lang::kEs300)) {
    auto V = random_mats(2, 60, 300 + cols * 5 + rows);
    // outerProduct(c, r): c has `rows` components, r has `cols`; result[j][i] = c[i] * r[j]
    KernelResult r = run(Lang::kEs300, 2, store_columns("outerProduct(" + vec_of(rows, 0) + ", " + vec_of(cols, 1) + ")", cols, rows), cols, V);
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk("outerProduct -> " + mat_type(cols, rows));
    for (size_t i = 0; i < V[0].size(); ++i)
      for (int j = 0; j < cols; ++j)
        for (int q = 0; q < rows; ++q) {
          float x = float_of(V[0][i][q]), y = float_of(V[1][i][j]);
          chk.expect(r.f(i, q, j), nearest(double(x) * y), args_str({x, y}));
        }
  }
}

TEST(BuiltinMatrix, TransposeExact) {
  for (auto [cols, rows] : shapes(Lang::kEs300)) {
    auto A = random_mats(cols, 20, 400 + cols * 5 + rows);
    // transpose(M) has `rows` columns of `cols` components: T[r][c] = M[c][r]
    KernelResult r = run(Lang::kEs300, cols, store_columns("transpose(" + mat_ctor(cols, rows, 0) + ")", rows, cols), rows, A);
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk("transpose " + mat_type(cols, rows));
    for (size_t i = 0; i < A[0].size(); ++i)
      for (int c = 0; c < cols; ++c)
        for (int q = 0; q < rows; ++q) chk.expect_bits(r.u(i, c, q), A[size_t(c)][i][q], "case " + std::to_string(i));
  }
}

// ---- determinant and inverse -----------------------------------------------------------------

Mat minor_of(const Mat& m, int n, int skip_col, int skip_row) {
  Mat out;
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r)
      if (c != skip_col && r != skip_row) out.push_back(m[size_t(c * n + r)]);
  return out;
}
/// Determinant (or, with `abs`, the permanent of |m|) by cofactor expansion in double.
double det_d(const Mat& m, int n, bool abs = false) {
  if (n == 1) return abs ? std::fabs(m[0]) : m[0];
  double s = 0;
  for (int c = 0; c < n; ++c) {
    double t = (abs ? std::fabs(m[size_t(c * n)]) : m[size_t(c * n)]) * det_d(minor_of(m, n, c, 0), n - 1, abs);
    s += abs ? t : (c % 2 ? -t : t);
  }
  return s;
}
/// The determinant computed in binary32 by an expansion with `k` roundings on a path.
Interval det_iv(const Mat& m, int n, int k) {
  double d = det_d(m, n), p = det_d(m, n, true);
  double e = gamma32(k) * p + p * std::ldexp(1.0, -45);  // + the error of the double evaluation
  return round_out({d - e, d + e});
}

TEST(BuiltinMatrix, Determinant) {
  for (int n = 2; n <= 4; ++n) {
    auto A = random_mats(n, 120, 500 + n);
    auto B = random_mats(n, 16, 600 + n, 3.0f);  // plus well-conditioned ones
    for (int c = 0; c < n; ++c) A[size_t(c)].insert(A[size_t(c)].end(), B[size_t(c)].begin(), B[size_t(c)].end());
    KernelResult r = run(Lang::kEs300, n, "r0.x = determinant(" + mat_ctor(n, n, 0) + ");", 1, A);
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk("determinant mat" + std::to_string(n));
    for (size_t i = 0; i < A[0].size(); ++i) {
      Mat m = mat_of(A, 0, n, n, i);
      chk.expect(r.f(i, 0), det_iv(m, n, n * n), "det " + mat_str(m, n, n));
    }
  }
}

TEST(BuiltinMatrix, DeterminantBoundCatchesAWrongTerm) {
  // A swapped sign in one 2x2 product changes the result by far more than the bound.
  Mat m = {1.5, -0.25, 0.75, 2.0};
  Interval ok = det_iv(m, 2, 4);
  EXPECT_TRUE(ok.contains(1.5 * 2.0 - 0.75 * -0.25));
  EXPECT_FALSE(ok.contains(1.5 * 2.0 + 0.75 * -0.25));
}

TEST(BuiltinMatrix, Inverse) {
  for (int n = 2; n <= 4; ++n) {
    auto A = random_mats(n, 100, 700 + n, 3.0f);
    KernelResult r = run(Lang::kEs300, n, store_columns("inverse(" + mat_ctor(n, n, 0) + ")", n, n), n, A);
    ASSERT_TRUE(r.ok) << r.log;
    Checker chk("inverse mat" + std::to_string(n));
    for (size_t i = 0; i < A[0].size(); ++i) {
      Mat m = mat_of(A, 0, n, n, i);
      Interval inv_det = Interval(1.0) / det_iv(m, n, n * n);
      for (int c = 0; c < n; ++c)
        for (int q = 0; q < n; ++q) {
          // inverse[c][q] = (-1)^(c+q) det(minor without column q and row c) / det
          Mat mi = minor_of(m, n, q, c);
          double cof = det_d(mi, n - 1) * ((c + q) % 2 ? -1 : 1), p = det_d(mi, n - 1, true);
          double e = gamma32((n - 1) * (n - 1)) * p + p * std::ldexp(1.0, -45);
          Interval cof_iv = n == 2 ? Interval(cof) : round_out({cof - e, cof + e});
          chk.expect(r.f(i, q, c), cof_iv * inv_det, "inverse " + mat_str(m, n, n) + " [" + std::to_string(c) + "][" + std::to_string(q) + "]");
        }
    }
  }
}

TEST(BuiltinMatrix, SingularInverseDoesNotCrash) {
  KernelResult r = run(Lang::kEs300, 4, store_columns("inverse(" + mat_ctor(4, 4, 0) + ")", 4, 4), 4,
                       {{fv(0, 0, 0, 0)}, {fv(0, 0, 0, 0)}, {fv(1, 2, 3, 4)}, {fv(2, 4, 6, 8)}});
  EXPECT_TRUE(r.ok) << r.log;
}

// ---- linear-algebra operators -----------------------------------------------------------------

std::vector<Interval> col(const Mat& m, int rows, int c) {
  std::vector<Interval> v;
  for (int r = 0; r < rows; ++r) v.push_back(Interval(m[size_t(c * rows + r)]));
  return v;
}
std::vector<Interval> row(const Mat& m, int cols, int rows, int r) {
  std::vector<Interval> v;
  for (int c = 0; c < cols; ++c) v.push_back(Interval(m[size_t(c * rows + r)]));
  return v;
}

TEST(OperatorMatrix, MatrixTimesVectorAndVectorTimesMatrix) {
  for (Lang lang : {Lang::kEs100, Lang::kEs300})
    for (auto [cols, rows] : shapes(lang)) {
      auto args = random_mats(cols + 1, 60, 800 + cols * 5 + rows);
      // M (cols x rows) * v (cols) -> rows;  w (rows) * M -> cols
      std::string m = mat_ctor(cols, rows, 0);
      std::string body = "r0" + std::string(kSwz[rows]) + " = " + m + " * " + vec_of(cols, cols) + ";\n" +
                         "r1" + kSwz[cols] + " = " + vec_of(rows, cols) + " * " + m + ";";
      KernelResult r = run(lang, cols + 1, body, 2, args);
      ASSERT_TRUE(r.ok) << r.log;
      Checker chk(std::string(lang_name(lang)) + " " + mat_type(cols, rows) + " * vec, vec * " + mat_type(cols, rows));
      for (size_t i = 0; i < args[0].size(); ++i) {
        Mat a = mat_of(args, 0, cols, rows, i);
        std::vector<Interval> v;
        for (int k = 0; k < 4; ++k) v.push_back(Interval(double(float_of(args[size_t(cols)][i][k]))));
        for (int q = 0; q < rows; ++q)
          chk.expect(r.f(i, q, 0), dot_iv(row(a, cols, rows, q), std::vector<Interval>(v.begin(), v.begin() + cols)), "M*v " + mat_str(a, cols, rows));
        for (int c = 0; c < cols; ++c)
          chk.expect(r.f(i, c, 1), dot_iv(std::vector<Interval>(v.begin(), v.begin() + rows), col(a, rows, c)), "v*M " + mat_str(a, cols, rows));
      }
    }
}

TEST(OperatorMatrix, MatrixTimesMatrix) {
  // A (inner x rows) * B (cols x inner) -> cols x rows, for every combination of sizes
  for (Lang lang : {Lang::kEs100, Lang::kEs300})
    for (int inner = 2; inner <= 4; ++inner)
      for (int rows = 2; rows <= 4; ++rows)
        for (int cols = 2; cols <= 4; ++cols) {
          if (lang == Lang::kEs100 && !(inner == rows && rows == cols)) continue;
          auto args = random_mats(inner + cols, 30, 900 + inner * 25 + rows * 5 + cols);
          KernelResult r = run(lang, inner + cols, store_columns(mat_ctor(inner, rows, 0) + " * " + mat_ctor(cols, inner, inner), cols, rows), cols, args);
          ASSERT_TRUE(r.ok) << r.log;
          Checker chk(std::string(lang_name(lang)) + " " + mat_type(inner, rows) + " * " + mat_type(cols, inner));
          for (size_t i = 0; i < args[0].size(); ++i) {
            Mat a = mat_of(args, 0, inner, rows, i), b = mat_of(args, inner, cols, inner, i);
            for (int c = 0; c < cols; ++c)
              for (int q = 0; q < rows; ++q)
                chk.expect(r.f(i, q, c), dot_iv(row(a, inner, rows, q), col(b, inner, c)), mat_str(a, inner, rows) + " * " + mat_str(b, cols, inner));
          }
        }
}

TEST(OperatorMatrix, ComponentWiseOperators) {
  // +, -, / between matrices and with scalars act per component (GLSL ES 3.00 §5.9); unary
  // minus is exact. Outputs: r0 = A + B, r1 = A - s, r2 = s * A (as m * s too), r3 = A / B.
  for (Lang lang : {Lang::kEs100, Lang::kEs300})
    for (auto [cols, rows] : shapes(lang)) {
      auto args = random_mats(2 * cols + 1, 30, 1000 + cols * 5 + rows);
      std::string A = mat_ctor(cols, rows, 0), B = mat_ctor(cols, rows, cols), s = std::string(kArg[2 * cols]) + ".x";
      std::string mt = mat_type(cols, rows);
      std::string body = "highp " + mt + " A = " + A + ", B = " + B + ";\n" +
                         "highp " + mt + " S = A + B, D = A - " + s + ", P = " + s + " * A, Q = A / B, N = -A, P2 = A * " + s +
                         ", E = " + s + " - A;\n";
      // one column of each result per output, column chosen by the case index
      body += "int c_ = int(mod(gl_FragCoord.x, " + std::to_string(cols) + ".0));\n";
      body += "r0" + std::string(kSwz[rows]) + " = S[c_]; r1" + kSwz[rows] + " = D[c_] + 0.0 * N[c_]; r2" + kSwz[rows] +
              " = P[c_]; r3" + kSwz[rows] + " = Q[c_];\n";
      body += "if (P2 != P || N != -1.0 * A || E != -(A - " + s + ")) r1 = vec4(12345.0);";
      KernelResult r = run(lang, 2 * cols + 1, body, 4, args);
      ASSERT_TRUE(r.ok) << r.log;
      Checker chk(std::string(lang_name(lang)) + " component-wise " + mt);
      for (size_t i = 0; i < args[0].size(); ++i) {
        Mat a = mat_of(args, 0, cols, rows, i), b = mat_of(args, cols, cols, rows, i);
        double sv = float_of(args[size_t(2 * cols)][i][0]);
        int c = int(i % 16) % cols;
        for (int q = 0; q < rows; ++q) {
          double x = a[size_t(c * rows + q)], y = b[size_t(c * rows + q)];
          std::string in = args_str({float(x), float(y), float(sv)});
          chk.expect(r.f(i, q, 0), nearest(x + y), "A + B " + in);
          chk.expect(r.f(i, q, 1), nearest(x - sv), "A - s " + in);
          chk.expect(r.f(i, q, 2), nearest(sv * x), "s * A " + in);
          chk.expect(r.f(i, q, 3), Interval(x) / Interval(y), "A / B " + in);
        }
      }
    }
}

TEST(OperatorMatrix, CompoundAssignment) {
  // m *= m (matrix product), v *= m, m *= s, m += m, m -= s, m /= m, ++m, m-- on mat3 / mat2x3
  auto args = random_mats(7, 40, 1100, 2.0f);
  std::string body = R"(highp mat3 M = mat3(a.xyz, b.xyz, c.xyz), N = mat3(d.xyz, e.xyz, f.xyz);
highp mat3 P = M; P *= N;
highp vec3 v = g.xyz; v *= M;
highp mat3 S = M; S *= g.w; S += N; S -= g.x; S /= N;
highp mat3 I = M; highp mat3 pre = ++I; highp mat3 post = I--;
r0.xyz = P[1]; r1.xyz = v; r2.xyz = S[2];
r3.x = (pre == M + 1.0 && post == M + 1.0 && I == M + 1.0 - 1.0) ? 1.0 : 0.0;
highp mat2x3 R = mat2x3(a.xyz, b.xyz); R *= mat2(d.xy, e.xy); r3.yzw = R[1];)";
  KernelResult r = run(Lang::kEs300, 7, body, 4, args);
  ASSERT_TRUE(r.ok) << r.log;
  Checker chk("matrix compound assignment");
  for (size_t i = 0; i < args[0].size(); ++i) {
    Mat M = mat_of(args, 0, 3, 3, i), N = mat_of(args, 3, 3, 3, i), G = mat_of(args, 6, 1, 4, i);
    for (int q = 0; q < 3; ++q) {
      chk.expect(r.f(i, q, 0), dot_iv(row(M, 3, 3, q), col(N, 3, 1)), "P *= N");
      chk.expect(r.f(i, q, 1), dot_iv({G[0], G[1], G[2]}, col(M, 3, q)), "v *= M");
      Interval s = ((Interval(M[size_t(6 + q)]) * Interval(G[3]) + Interval(N[size_t(6 + q)])) - Interval(G[0])) / Interval(N[size_t(6 + q)]);
      chk.expect(r.f(i, q, 2), s, "S");
      // R (mat2x3) * mat2(d.xy, e.xy): column 1 = R * (e.x, e.y)
      chk.expect(r.f(i, 1 + q, 3), dot_iv({M[size_t(q)], M[size_t(3 + q)]}, {N[3], N[4]}), "R *= mat2");
    }
    // ++M gives and stores M + 1, M-- gives that and stores (M + 1) - 1: the shader compares
    // with the same operations spelled out, which round identically.
    chk.expect(r.f(i, 0, 3), Interval(1.0), "++M / M-- results and side effects");
  }
}

}  // namespace
}  // namespace fragcheck::testing
