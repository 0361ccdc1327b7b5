// dFdx / dFdy / fwidth: fine differences inside each 2x2 quad (dEQP's reference and llvmpipe's
// dFdx do the same, SPEC-NOTES C): dFdx = right - left of the fragment's own row, dFdy = upper
// - lower of its own column, with y up. Sizes are powers of two so the interpolated values,
// and therefore the expected differences, are exact in binary32.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <string>

#include "tests/support/render.h"

namespace fragcheck {
namespace {

using Rgba = std::array<float, 4>;

testing::RenderOutput draw(const std::string& fs, int w, int h, bool es3 = true, std::vector<float> positions = {},
                           std::vector<float> texcoords = {}) {
  testing::DrawSpec spec;
  spec.width = w;
  spec.height = h;
  spec.clear = {-100, -100, -100, -100};
  spec.positions = std::move(positions);
  spec.texcoords = std::move(texcoords);
  return testing::render(fs, spec, es3 ? testing::kPassthroughVS300 : testing::kPassthroughVS);
}

// Compares every pixel with `expected` (kClear where the pixel must stay cleared).
void expect_image(const testing::RenderOutput& out, int w, int h, const std::function<Rgba(int, int)>& expected,
                  double tol = 0.0) {
  ASSERT_TRUE(out.ok) << out.log;
  int failures = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Rgba want = expected(x, y), got = testing::pixel(out, x, y);
      for (int c = 0; c < 4; ++c) {
        bool ok = tol == 0.0 ? got[c] == want[c] : std::fabs(double(got[c]) - want[c]) <= tol;
        if (!ok && failures++ < 8)
          ADD_FAILURE() << "pixel (" << x << "," << y << ") channel " << c << ": got " << got[c] << ", want " << want[c];
      }
    }
  EXPECT_EQ(failures, 0);
}

constexpr float kClear = -100.0f;

// The full-screen quad's v_uv is (x + 0.5) / W, (y + 0.5) / H at pixel centers.
TEST(Derivatives, LinearVaryingGivesOneOverSizePerPixel) {
  auto out = draw(R"(#version 300 es
precision highp float;
in vec2 v_uv;
out vec4 o;
void main() { o = vec4(dFdx(v_uv.x), dFdy(v_uv.y), dFdx(v_uv.y), dFdy(v_uv.x)); }
)",
                  16, 8);
  expect_image(out, 16, 8, [](int, int) -> Rgba { return {1.0f / 16, 1.0f / 8, 0.0f, 0.0f}; });
}

TEST(Derivatives, FwidthIsSumOfAbsoluteDerivativesAndSignsFollowYUp) {
  auto out = draw(R"(#version 300 es
precision highp float;
in vec2 v_uv;
out vec4 o;
void main() {
  float f = 2.0 * v_uv.x - 3.0 * v_uv.y;  // falls with y
  o = vec4(dFdx(f), dFdy(f), fwidth(f), dFdy(1.0 - v_uv.y));
}
)",
                  16, 8);
  // dFdx = 2/16, dFdy = -3/8, fwidth = 1/8 + 3/8, and 1 - v falls by 1/8 per row upwards
  expect_image(out, 16, 8, [](int, int) -> Rgba { return {0.125f, -0.375f, 0.5f, -0.125f}; });
}

// x*x with x = gl_FragCoord.x: in the quad whose left column is x = 2m, both pixels of a row get
// (2m + 1.5)^2 - (2m + 0.5)^2 = 4m + 2. x*y: a row's dFdx is that row's own y (fine, not the
// quad's top or bottom row), a column's dFdy is that column's own x.
TEST(Derivatives, QuadraticFunctionsUseFineDifferencesPerRowAndColumn) {
  auto out = draw(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  float x = gl_FragCoord.x, y = gl_FragCoord.y;
  o = vec4(dFdx(x * x), dFdy(y * y), dFdx(x * y), dFdy(x * y));
}
)",
                  16, 16);
  expect_image(out, 16, 16, [](int x, int y) -> Rgba {
    return {float(4 * (x / 2) + 2), float(4 * (y / 2) + 2), y + 0.5f, x + 0.5f};
  });
}

TEST(Derivatives, QuadraticVaryingMatchesTheQuadDifference) {
  auto out = draw(R"(#version 300 es
precision highp float;
in vec2 v_uv;
out vec4 o;
void main() { o = vec4(dFdx(v_uv.x * v_uv.x), dFdy(v_uv.y * v_uv.y), fwidth(v_uv.x * v_uv.y), 0.0); }
)",
                  16, 16);
  expect_image(out, 16, 16, [](int x, int y) -> Rgba {
    double l = 2 * (x / 2) + 0.5, b = 2 * (y / 2) + 0.5;  // the quad's left column / bottom row centers
    double u = (x + 0.5) / 16, v = (y + 0.5) / 16;
    // fwidth(u v) = |v du| + |u dv| with du = dv = 1/16 at the fragment's own row/column
    return {float(((l + 1) * (l + 1) - l * l) / 256), float(((b + 1) * (b + 1) - b * b) / 256), float((v + u) / 16), 0.0f};
  });
}

TEST(Derivatives, FragCoordDerivatives) {
  auto out = draw(R"(#version 300 es
precision highp float;
out vec4 o;
void main() {
  o = vec4(dFdx(gl_FragCoord.x), dFdy(gl_FragCoord.y), dFdx(gl_FragCoord.y), dFdy(gl_FragCoord.x));
}
)",
                  16, 16);
  expect_image(out, 16, 16, [](int, int) -> Rgba { return {1, 1, 0, 0}; });
}

// A plane z_ndc = 0.5 * x_ndc: window z = 0.5 + 0.25 x_ndc grows by 0.25 * 2/16 per pixel.
TEST(Derivatives, FragCoordZDerivativeOfASlopedPlane) {
  std::vector<float> pos = {-1, -1, -0.5f, 1, 1, -1, 0.5f, 1, -1, 1, -0.5f, 1,
                            -1, 1, -0.5f, 1, 1, -1, 0.5f, 1, 1, 1, 0.5f, 1};
  auto out = draw(R"(#version 300 es
precision highp float;
out vec4 o;
void main() { o = vec4(dFdx(gl_FragCoord.z), dFdy(gl_FragCoord.z), 0.0, 0.0); }
)",
                  16, 16, true, pos, std::vector<float>(12, 0.0f));
  expect_image(out, 16, 16, [](int, int) -> Rgba { return {1.0f / 32, 0.0f, 0.0f, 0.0f}; });
}

// One triangle, window (0,0) (16,0) (0,16), with v_uv = window position / 16. The pixels on the
// hypotenuse's staircase (x + y = 14) are the only covered lane of their quad: the three
// others are helpers, whose extrapolated v_uv must give the same differences as inside.
TEST(Derivatives, HelperLanesOnATriangleEdgeUseExtrapolatedVaryings) {
  const std::vector<float> pos = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1};
  const std::vector<float> uv = {0, 0, 1, 0, 0, 1};
  auto out = draw(R"(#version 300 es
precision highp float;
in vec2 v_uv;
out vec4 o;
void main() {
  // A variable assigned under a branch that splits the tile (each quad stays uniform): the
  // helpers must take part in those masked writes, so the derivative after the branch works.
  float acc = 0.0;
  if ((int(gl_FragCoord.y) / 2) % 2 == 0) {
    for (int i = 0; i < 3; ++i) acc += v_uv.x + v_uv.y;
  } else {
    acc = -2.0 * (v_uv.x + v_uv.y);
  }
  o = vec4(dFdx(v_uv.x), dFdy(v_uv.y), dFdx(v_uv.x * v_uv.x), dFdy(acc));
}
)",
                  16, 16, true, pos, uv);
  int lonely = 0;  // covered pixels whose quad has uncovered lanes
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      int qx = x & ~1, qy = y & ~1;
      bool partial = (qx + 1) + (qy + 1) > 14;
      lonely += x + y <= 14 && partial;
    }
  EXPECT_GE(lonely, 8) << "the geometry must make quads with helper lanes";
  expect_image(out, 16, 16, [](int x, int y) -> Rgba {
    if (x + y > 14) return {kClear, kClear, kClear, kClear};  // x + y = 15 lies on a right edge
    double l = 2 * (x / 2) + 0.5;
    return {1.0f / 16, 1.0f / 16, float(((l + 1) * (l + 1) - l * l) / 256), (y / 2) % 2 == 0 ? 3.0f / 16 : -2.0f / 16};
  });
}

// A framebuffer of odd size: the last column's and row's quads reach past the framebuffer, and
// those lanes are helpers too. Values are not exact here (1/7, 1/5), hence the tolerance.
TEST(Derivatives, QuadsCutByTheFramebufferBorderStillDifferentiate) {
  auto out = draw(R"(#version 300 es
precision highp float;
in vec2 v_uv;
out vec4 o;
void main() { o = vec4(dFdx(v_uv.x), dFdy(v_uv.y), dFdx(gl_FragCoord.x), dFdy(gl_FragCoord.y)); }
)",
                  7, 5);
  expect_image(out, 7, 5, [](int, int) -> Rgba { return {1.0f / 7, 1.0f / 5, 1.0f, 1.0f}; }, 1e-6);
}

// Perspective: v_attr is not linear in screen space, but the helpers' values must still be the
// perspective-correct extrapolation, so the difference at an edge pixel equals the analytic
// value of the varying at the neighbour's center minus its own (for its row).
TEST(Derivatives, HelperLanesGetPerspectiveCorrectValues) {
  // window (0,0) w=1, (16,0) w=4, (0,16) w=2; u = 0, 1, 0 at the vertices
  const double w[3] = {1, 4, 2};
  std::vector<float> pos = {-1, -1, 0, 1, 1 * 4.0f, -1 * 4.0f, 0, 4, -1 * 2.0f, 1 * 2.0f, 0, 2};
  std::vector<float> uv = {0, 0, 1, 0, 0, 1};
  auto out = draw(R"(#version 300 es
precision highp float;
in vec2 v_uv;
out vec4 o;
void main() { o = vec4(dFdx(v_uv.x), dFdy(v_uv.y), v_uv); }
)",
                  16, 16, true, pos, uv);
  auto value = [&](double px, double py, int comp) {
    double l1 = px / 16, l2 = py / 16, l0 = 1 - l1 - l2;  // screen barycentrics
    double inv = l0 / w[0] + l1 / w[1] + l2 / w[2];
    return (comp == 0 ? l1 / w[1] : l2 / w[2]) / inv;
  };
  expect_image(
      out, 16, 16,
      [&](int x, int y) -> Rgba {
        if (x + y > 14) return {kClear, kClear, kClear, kClear};
        double cx = x + 0.5, cy = y + 0.5, lx = 2 * (x / 2) + 0.5, by = 2 * (y / 2) + 0.5;
        return {float(value(lx + 1, cy, 0) - value(lx, cy, 0)), float(value(cx, by + 1, 1) - value(cx, by, 1)),
                float(value(cx, cy, 0)), float(value(cx, cy, 1))};
      },
      2e-6);
}

// ES 1.00 needs the extension; the results are the same as in ES 3.00.
TEST(Derivatives, Es100WithStandardDerivativesExtension) {
  auto out = draw(R"(#extension GL_OES_standard_derivatives : enable
precision highp float;
varying vec2 v_uv;
void main() { gl_FragColor = vec4(dFdx(v_uv.x), dFdy(v_uv.y), fwidth(v_uv.x - v_uv.y), dFdx(gl_FragCoord.x)); }
)",
                  16, 8, false);
  expect_image(out, 16, 8, [](int, int) -> Rgba { return {1.0f / 16, 1.0f / 8, 1.0f / 16 + 1.0f / 8, 1.0f}; });
}

TEST(Derivatives, Es100WithoutTheExtensionIsACompileError) {
  auto out = draw(R"(precision highp float;
varying vec2 v_uv;
void main() { gl_FragColor = vec4(dFdx(v_uv.x)); }
)",
                  8, 8, false);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.log.find("dFdx"), std::string::npos) << out.log;
}

}  // namespace
}  // namespace fragcheck
