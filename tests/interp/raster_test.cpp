// The GL rasterizer: pixel ownership on shared edges, the fill rule, 8 sub-pixel bits,
// perspective-correct varyings, gl_FragCoord / gl_FrontFacing, near-plane clipping, depth test,
// viewport, strips and fans with their provoking vertex, degenerate and huge input.
// Expected values come from the GL rules computed here in double, never from the engine.
//
// Fill rule. GL only requires that a pixel center on an edge shared by two triangles is drawn
// by exactly one of them. fragcheck follows llvmpipe, its main oracle, which was measured with
// OSMesa (Mesa 22.3, window and FBO alike): in GL window coordinates (origin lower left) a pixel
// center on a left edge or on a horizontal edge with the other vertex above it ("bottom" edge
// when y points up) is drawn; on a right edge or a horizontal edge with the other vertex below
// it, not. That is D3D's top-left rule applied to GL window coordinates read with row 0 first,
// which is what Mesa's gallium `bottom_edge_rule` arranges for both buffer orientations.
// (softpipe differs, and differs between window and FBO.)
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "frontend/frontend.h"
#include "interp/framebuffer.h"
#include "interp/program.h"
#include "interp/renderer.h"
#include "interp/uniforms.h"

namespace fragcheck {
namespace {

constexpr const char* kVS = R"(#version 300 es
in vec4 position;
in vec4 attr;
out vec4 v_attr;
flat out vec4 v_flat;
flat out int v_vid;
void main() {
  v_attr = attr;
  v_flat = attr;
  v_vid = gl_VertexID;
  gl_Position = position;
}
)";

constexpr const char* kCoverFS = R"(#version 300 es
precision highp float;
out vec4 o;
void main() { o = vec4(1.0); }
)";

// A program and a framebuffer that several draws render into.
class Scene {
 public:
  Scene(const std::string& fs, int w, int h, const std::string& vs = kVS) : fb(w, h) {
    frontend::BuildResult b = frontend::build_program({vs, "test.vert"}, {fs, "test.frag"}, frontend::CompileOptions{});
    if (!b.ok()) {
      log = format_diagnostics(b.diagnostics);
      return;
    }
    prog_ = std::make_unique<interp::Program>(std::move(b.vertex), std::move(b.fragment));
    store_ = std::make_unique<interp::UniformStore>(*prog_);
    fb = interp::Framebuffer(w, h, prog_->draw_buffer_count());
    ok = true;
    clear();
  }

  void clear(float c = 0.0f) {
    fb.clear_color({c, c, c, c});
    fb.clear_depth(1.0f);
  }

  /// positions: 4 floats per vertex (clip space); attr: 4 floats per vertex or empty.
  interp::DrawResult draw(const std::vector<float>& positions, const std::vector<float>& attr = {},
                          interp::Topology topology = interp::Topology::kTriangles,
                          const interp::RenderState& state = {}) {
    interp::DrawCall call;
    call.topology = topology;
    call.count = uint32_t(positions.size() / 4);
    call.uniforms = store_.get();
    call.attribs = {{"position", 4, positions}};
    call.attribs.push_back({"attr", 4, attr.empty() ? std::vector<float>(positions.size(), 0.0f) : attr});
    return interp::draw(*prog_, call, state, fb);
  }

  const float* px(int x, int y) const { return fb.pixel(x, y); }

  bool ok = false;
  std::string log;
  interp::Framebuffer fb;

 private:
  std::unique_ptr<interp::Program> prog_;
  std::unique_ptr<interp::UniformStore> store_;
};

// Window coordinates -> NDC for the default viewport of a w x h target. With power-of-two
// sizes and coordinates on the 1/256 grid these are exact in binary32.
float ndc(double window, int size) { return float(window * 2.0 / size - 1.0); }

struct P2 {
  double x, y;
};

// Appends a triangle given in window coordinates, z = 0, w = 1.
void add_tri(std::vector<float>& pos, P2 a, P2 b, P2 c, int w, int h) {
  for (P2 p : {a, b, c}) pos.insert(pos.end(), {ndc(p.x, w), ndc(p.y, h), 0.0f, 1.0f});
}

double cross(P2 a, P2 b, P2 c) { return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y); }

// The fill rule as documented at the top, on exact coordinates: is window point p covered by
// triangle (a, b, c)?
bool covers(P2 a, P2 b, P2 c, P2 p) {
  if (cross(a, b, c) < 0) std::swap(b, c);  // counter-clockwise (y up)
  P2 v[3] = {a, b, c};
  for (int e = 0; e < 3; ++e) {
    P2 s = v[e], t = v[(e + 1) % 3];
    double ef = cross(s, t, p);  // > 0 inside
    double dx = t.x - s.x, dy = t.y - s.y;
    // Owned edges of a CCW triangle (y up): left edges run downwards; a horizontal edge is
    // owned when it runs in +x, i.e. the triangle lies above it.
    bool owned = dy < 0 || (dy == 0 && dx > 0);
    if (ef < 0 || (ef == 0 && !owned)) return false;
  }
  return true;
}

// Draws every triangle of `tris` (window coordinates) in its own draw and counts, per pixel,
// how many draws wrote it.
std::vector<int> coverage_counts(const std::vector<std::array<P2, 3>>& tris, int w, int h) {
  Scene s(kCoverFS, w, h);
  EXPECT_TRUE(s.ok) << s.log;
  std::vector<int> count(size_t(w) * h, 0);
  if (!s.ok) return count;
  for (const auto& t : tris) {
    s.clear(0.0f);
    std::vector<float> pos;
    add_tri(pos, t[0], t[1], t[2], w, h);
    interp::DrawResult r = s.draw(pos);
    EXPECT_TRUE(r.ok);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) count[size_t(y) * w + x] += s.px(x, y)[0] == 1.0f;
  }
  return count;
}

// ---- shared edges and the fill rule ----------------------------------------------------------

// The full-screen quad's diagonal runs exactly through pixel centers (x + y = 15 on 16x16).
TEST(Raster, SharedDiagonalThroughPixelCentersDrawsEveryPixelOnce) {
  for (int size : {16, 32}) {
    SCOPED_TRACE(size);
    double s = size;
    std::vector<std::array<P2, 3>> tris = {{P2{0, 0}, P2{s, 0}, P2{0, s}}, {P2{0, s}, P2{s, 0}, P2{s, s}}};
    std::vector<int> count = coverage_counts(tris, size, size);
    int bad = 0;
    for (int k = 0; k < size * size; ++k) bad += count[size_t(k)] != 1;
    EXPECT_EQ(bad, 0);
    // and the diagonal's pixels belong to the triangle whose left edge the diagonal is
    std::vector<int> upper = coverage_counts({tris[1]}, size, size);
    for (int x = 0; x < size; ++x) EXPECT_EQ(upper[size_t(size - 1 - x) * size + x], 1) << x;
  }
}

// A 32x32 target tiled by a jittered grid mesh whose outer vertices lie off screen: the union
// covers every pixel, so every pixel must be drawn by exactly one triangle. Some grid lines
// stay exactly on pixel centers (horizontal and vertical shared edges through centers), and
// half the triangles are given clockwise.
TEST(Raster, JitteredMeshDrawsEveryPixelExactlyOnce) {
  constexpr int kW = 32, kG = 8;
  uint32_t seed = 12345;
  auto rnd = [&seed]() {
    seed = seed * 1664525u + 1013904223u;
    return int((seed >> 8) % 513) - 256;  // -256..256 sub-pixels
  };
  std::vector<P2> v((kG + 1) * (kG + 1));
  double cell = 38.0 / kG;  // from -3 to 35
  for (int j = 0; j <= kG; ++j)
    for (int i = 0; i <= kG; ++i) {
      double x = -3.0 + i * cell, y = -3.0 + j * cell;
      bool interior = i > 0 && i < kG && j > 0 && j < kG;
      if (interior) {
        x = std::round(x * 256.0 + rnd()) / 256.0;  // on the 1/256 grid, jitter up to 1 px
        y = std::round(y * 256.0 + rnd()) / 256.0;
        if (j == 3) y = 9.5;   // a row of vertices on pixel centers: horizontal edges
        if (i == 5) x = 22.5;  // a column on pixel centers: vertical edges
        if (i == 2 && j == 6) x = 7.5, y = 24.5;  // a vertex exactly on a pixel center
      }
      v[size_t(j) * (kG + 1) + i] = {x, y};
    }
  std::vector<std::array<P2, 3>> tris;
  for (int j = 0; j < kG; ++j)
    for (int i = 0; i < kG; ++i) {
      P2 a = v[size_t(j) * (kG + 1) + i], b = v[size_t(j) * (kG + 1) + i + 1];
      P2 c = v[size_t(j + 1) * (kG + 1) + i], d = v[size_t(j + 1) * (kG + 1) + i + 1];
      std::array<P2, 3> t1, t2;
      if ((i + j) % 2) t1 = {a, b, d}, t2 = {a, d, c};
      else t1 = {a, b, c}, t2 = {c, b, d};
      ASSERT_GT(cross(t1[0], t1[1], t1[2]), 0);  // the mesh does not fold
      ASSERT_GT(cross(t2[0], t2[1], t2[2]), 0);
      if (rnd() > 0) std::swap(t1[1], t1[2]);  // clockwise
      if (rnd() > 0) std::swap(t2[1], t2[2]);
      tris.push_back(t1);
      tris.push_back(t2);
    }
  std::vector<int> count = coverage_counts(tris, kW, kW);
  int lost = 0, doubled = 0;
  for (int k = 0; k < kW * kW; ++k) {
    lost += count[size_t(k)] == 0;
    doubled += count[size_t(k)] > 1;
  }
  EXPECT_EQ(lost, 0);
  EXPECT_EQ(doubled, 0);
  // Each triangle's own coverage follows the fill rule exactly.
  Scene s(kCoverFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  int mismatches = 0;
  for (const auto& t : tris) {
    s.clear(0.0f);
    std::vector<float> pos;
    add_tri(pos, t[0], t[1], t[2], kW, kW);
    s.draw(pos);
    for (int y = 0; y < kW; ++y)
      for (int x = 0; x < kW; ++x) {
        bool want = covers(t[0], t[1], t[2], {x + 0.5, y + 0.5});
        if (want != (s.px(x, y)[0] == 1.0f) && mismatches++ < 8)
          ADD_FAILURE() << "pixel (" << x << "," << y << ") want " << want << " for triangle (" << t[0].x << ","
                        << t[0].y << ") (" << t[1].x << "," << t[1].y << ") (" << t[2].x << "," << t[2].y << ")";
      }
  }
  EXPECT_EQ(mismatches, 0);
}

// Four rectangles meeting at x = 5.5 and y = 9.5 (pixel centers): column 5 belongs to the
// rectangles on the right (their left edge), row 9 to those above (their bottom edge).
TEST(Raster, HorizontalAndVerticalSharedEdgesThroughPixelCenters) {
  constexpr int kW = 16;
  const double xs[3] = {0, 5.5, 16}, ys[3] = {0, 9.5, 16};
  std::vector<std::array<P2, 3>> all;
  std::vector<int> owner(kW * kW, -1), count(kW * kW, 0);
  Scene s(kCoverFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  for (int ry = 0; ry < 2; ++ry)
    for (int rx = 0; rx < 2; ++rx) {
      P2 a{xs[rx], ys[ry]}, b{xs[rx + 1], ys[ry]}, c{xs[rx], ys[ry + 1]}, d{xs[rx + 1], ys[ry + 1]};
      for (const auto& t : {std::array<P2, 3>{a, b, d}, std::array<P2, 3>{a, d, c}}) {
        s.clear(0.0f);
        std::vector<float> pos;
        add_tri(pos, t[0], t[1], t[2], kW, kW);
        s.draw(pos);
        for (int k = 0; k < kW * kW; ++k)
          if (s.px(k % kW, k / kW)[0] == 1.0f) {
            count[size_t(k)]++;
            owner[size_t(k)] = rx + 2 * ry;
          }
      }
    }
  for (int y = 0; y < kW; ++y)
    for (int x = 0; x < kW; ++x) {
      ASSERT_EQ(count[size_t(y) * kW + x], 1) << x << "," << y;
      int want = (x >= 5 ? 1 : 0) + (y >= 9 ? 2 : 0);
      EXPECT_EQ(owner[size_t(y) * kW + x], want) << "pixel (" << x << "," << y << ")";
    }
}

// One triangle with a bottom edge (y = 2.5), a left edge (x = 2.5) and a right-side
// hypotenuse (x + y = 13), all through pixel centers; its mirror image has a top edge, a
// right edge and a left-side hypotenuse. These are the triangles measured on llvmpipe.
// Winding must not matter.
TEST(Raster, FillRuleOnEdgesThroughPixelCenters) {
  constexpr int kW = 16;
  Scene s(kCoverFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  struct Case {
    std::array<P2, 3> t;
    bool (*want)(int x, int y);
  };
  const Case cases[] = {
      // bottom and left edges drawn, hypotenuse (a right edge) not
      {{P2{2.5, 2.5}, P2{10.5, 2.5}, P2{2.5, 10.5}}, [](int x, int y) { return x >= 2 && y >= 2 && x + y < 12; }},
      // top and right edges not drawn, hypotenuse (a left edge) drawn
      {{P2{10.5, 10.5}, P2{2.5, 10.5}, P2{10.5, 2.5}}, [](int x, int y) { return x < 10 && y < 10 && x + y >= 12; }},
  };
  for (const Case& c : cases)
    for (bool cw : {false, true}) {
      SCOPED_TRACE(cw ? "clockwise" : "counter-clockwise");
      s.clear(0.0f);
      std::vector<float> pos;
      if (cw) add_tri(pos, c.t[0], c.t[2], c.t[1], kW, kW);
      else add_tri(pos, c.t[0], c.t[1], c.t[2], kW, kW);
      ASSERT_TRUE(s.draw(pos).ok);
      for (int y = 0; y < kW; ++y)
        for (int x = 0; x < kW; ++x) {
          EXPECT_EQ(s.px(x, y)[0] == 1.0f, c.want(x, y)) << "pixel (" << x << "," << y << ")";
          EXPECT_EQ(c.want(x, y), covers(c.t[0], c.t[1], c.t[2], {x + 0.5, y + 0.5}));  // the reference agrees
        }
    }
}

// Vertices snap to 1/256 pixel: a left edge 1/1024 px right of a column of centers snaps onto
// it (drawn), 3/1024 px right snaps to 1/256 past it (not drawn), 3/1024 px left: drawn.
TEST(Raster, VerticesSnapToEightSubpixelBits) {
  constexpr int kW = 16;
  Scene s(kCoverFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  for (double off : {1.0 / 1024, 3.0 / 1024, -3.0 / 1024, -1.0 / 1024}) {
    SCOPED_TRACE(off);
    s.clear(0.0f);
    std::vector<float> pos;
    double x0 = 4.5 + off;
    add_tri(pos, {x0, 1}, {12, 1}, {x0, 14}, kW, kW);  // left edge x = x0 (vertical)
    ASSERT_TRUE(s.draw(pos).ok);
    bool column_drawn = std::llround(off * 256) <= 0;
    for (int y = 2; y < 13; ++y) EXPECT_EQ(s.px(4, y)[0] == 1.0f, column_drawn) << y;
    for (int y = 2; y < 13; ++y) EXPECT_EQ(s.px(3, y)[0], 0.0f) << y;
  }
}

// ---- interpolation, gl_FragCoord, gl_FrontFacing --------------------------------------------

struct Vec4d {
  double x, y, z, w;
};

// Perspective-correct attribute at a pixel: the point of the clip-space triangle that projects
// to the pixel center has weights beta with sum(beta_i (V_i.xy - ndc.xy * V_i.w)) = 0 and
// sum(beta) = 1; attributes are affine in clip space, so the value is sum(beta_i a_i).
bool solve_beta(const Vec4d v[3], double xn, double yn, double beta[3]) {
  double m[3][4];
  for (int i = 0; i < 3; ++i) {
    m[0][i] = v[i].x - xn * v[i].w;
    m[1][i] = v[i].y - yn * v[i].w;
    m[2][i] = 1.0;
  }
  m[0][3] = m[1][3] = 0.0;
  m[2][3] = 1.0;
  for (int c = 0; c < 3; ++c) {  // Gauss-Jordan with partial pivoting
    int p = c;
    for (int r = c + 1; r < 3; ++r)
      if (std::fabs(m[r][c]) > std::fabs(m[p][c])) p = r;
    if (std::fabs(m[p][c]) < 1e-300) return false;
    for (int k = 0; k < 4; ++k) std::swap(m[c][k], m[p][k]);
    for (int r = 0; r < 3; ++r) {
      if (r == c) continue;
      double f = m[r][c] / m[c][c];
      for (int k = 0; k < 4; ++k) m[r][k] -= f * m[c][k];
    }
  }
  for (int i = 0; i < 3; ++i) beta[i] = m[i][3] / m[i][i];
  return true;
}

double ulp_of(float v) {
  float a = std::fabs(v);
  return double(std::nextafter(a, std::numeric_limits<float>::infinity()) - a);
}

constexpr const char* kInterpFS = R"(#version 300 es
precision highp float;
in vec4 v_attr;
out vec4 o;
void main() { o = vec4(v_attr.x, v_attr.y, gl_FragCoord.z, gl_FragCoord.w); }
)";

// A quad whose four corners have w = 1, 2, 4 and 3 (window positions on pixel corners), with
// attributes in [1, 2] so no cancellation hides the error: each pixel's v_attr must match the
// perspective formula within a few ULP, gl_FragCoord.w = 1/w interpolated linearly in screen
// space, and gl_FragCoord.z linear in screen space.
TEST(Raster, PerspectiveCorrectInterpolationMatchesTheExactFormula) {
  constexpr int kW = 32;
  Scene s(kInterpFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  // window corners, w and attribute per corner
  struct Corner {
    double wx, wy, w, a, b, zn;
  } c[4] = {{1, 2, 1.0, 1.0, 2.0, -0.5}, {30, 1, 2.0, 1.75, 1.25, 0.25}, {31, 31, 4.0, 2.0, 1.0, 0.75}, {2, 29, 3.0, 1.25, 1.5, 0.0}};
  int tri_idx[2][3] = {{0, 1, 2}, {0, 2, 3}};
  std::vector<float> pos, attr;
  for (auto& t : tri_idx)
    for (int k : t) {
      const Corner& q = c[k];
      // clip = w * ndc, so that the division gives back the exact window position
      pos.insert(pos.end(), {float(ndc(q.wx, kW) * q.w), float(ndc(q.wy, kW) * q.w), float(q.zn * q.w), float(q.w)});
      attr.insert(attr.end(), {float(q.a), float(q.b), 0.0f, 1.0f});
    }
  ASSERT_TRUE(s.draw(pos, attr).ok);
  int checked = 0, worst_ulps = 0;
  double max_affine_gap = 0;
  for (int y = 0; y < kW; ++y)
    for (int x = 0; x < kW; ++x) {
      P2 p{x + 0.5, y + 0.5};
      for (auto& t : tri_idx) {
        P2 a{c[t[0]].wx, c[t[0]].wy}, b{c[t[1]].wx, c[t[1]].wy}, d{c[t[2]].wx, c[t[2]].wy};
        if (!covers(a, b, d, p)) continue;
        double area = cross(a, b, d);
        double l[3] = {cross(b, d, p) / area, cross(d, a, p) / area, cross(a, b, p) / area};  // screen barycentrics
        double inv_w = 0, va = 0, vb = 0, z = 0, affine = 0;
        for (int i = 0; i < 3; ++i) {
          const Corner& q = c[t[i]];
          inv_w += l[i] / q.w;
          va += l[i] * q.a / q.w;
          vb += l[i] * q.b / q.w;
          z += l[i] * (q.zn * 0.5 + 0.5);
          affine += l[i] * q.a;
        }
        va /= inv_w;
        vb /= inv_w;
        max_affine_gap = std::max(max_affine_gap, std::fabs(affine - va));
        const float* got = s.px(x, y);
        const double want[4] = {va, vb, z, inv_w};
        for (int k = 0; k < 4; ++k) {
          double ulps = std::fabs(double(got[k]) - want[k]) / ulp_of(float(want[k]));
          worst_ulps = std::max(worst_ulps, int(std::ceil(ulps)));
          EXPECT_LE(ulps, 8.0) << "pixel (" << x << "," << y << ") channel " << k << ": got " << got[k] << ", want "
                               << want[k];
        }
        ++checked;
      }
    }
  EXPECT_GT(checked, 700);
  EXPECT_GT(max_affine_gap, 0.05) << "the scene must tell perspective from affine interpolation";
}

TEST(Raster, FragCoordIsPixelCenterWithOriginLowerLeft) {
  constexpr int kW = 16, kH = 8;
  Scene s(R"(#version 300 es
precision highp float;
in vec4 v_attr;
out vec4 o;
void main() { o = vec4(gl_FragCoord.xy, v_attr.y, gl_FragCoord.z); }
)",
          kW, kH);
  ASSERT_TRUE(s.ok) << s.log;
  // full-screen quad; attr.y = NDC y, z_ndc = 0.5 everywhere
  std::vector<float> pos = {-1, -1, 0.5f, 1, 1, -1, 0.5f, 1, -1, 1, 0.5f, 1, -1, 1, 0.5f, 1, 1, -1, 0.5f, 1, 1, 1, 0.5f, 1};
  std::vector<float> attr;
  for (size_t k = 0; k < 6; ++k) attr.insert(attr.end(), {0, pos[k * 4 + 1], 0, 0});
  ASSERT_TRUE(s.draw(pos, attr).ok);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float* p = s.px(x, y);
      EXPECT_EQ(p[0], x + 0.5f);
      EXPECT_EQ(p[1], y + 0.5f);
      EXPECT_EQ(p[2], float((y + 0.5) * 2.0 / kH - 1.0)) << "row 0 is the bottom (NDC y = -1)";
      EXPECT_EQ(p[3], 0.75f) << "window z = z_ndc * 0.5 + 0.5";
    }
}

// z_ndc varies per vertex: gl_FragCoord.z must be the screen-linear interpolation of
// z_ndc * 0.5 + 0.5 (depth range [0, 1]).
TEST(Raster, FragCoordZIsLinearInScreenSpace) {
  constexpr int kW = 16;
  Scene s(kInterpFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  P2 a{1, 1}, b{15, 3}, c{4, 15};
  double zn[3] = {-0.75, 0.5, 0.875};
  std::vector<float> pos;
  P2 v[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) pos.insert(pos.end(), {ndc(v[i].x, kW), ndc(v[i].y, kW), float(zn[i]), 1.0f});
  ASSERT_TRUE(s.draw(pos).ok);
  int checked = 0;
  for (int y = 0; y < kW; ++y)
    for (int x = 0; x < kW; ++x) {
      P2 p{x + 0.5, y + 0.5};
      if (!covers(a, b, c, p)) {
        EXPECT_EQ(s.px(x, y)[2], 0.0f);
        continue;
      }
      double area = cross(a, b, c);
      double l[3] = {cross(b, c, p) / area, cross(c, a, p) / area, cross(a, b, p) / area};
      double z = 0;
      for (int i = 0; i < 3; ++i) z += l[i] * (zn[i] * 0.5 + 0.5);
      EXPECT_NEAR(s.px(x, y)[2], z, 4 * ulp_of(float(z))) << x << "," << y;
      EXPECT_EQ(s.px(x, y)[3], 1.0f) << "gl_FragCoord.w = 1/w = 1";
      ++checked;
    }
  EXPECT_GT(checked, 60);
}

TEST(Raster, FrontFacingFollowsWindingAndFrontFaceAndCulling) {
  constexpr int kW = 8;
  Scene s(R"(#version 300 es
precision highp float;
out vec4 o;
void main() { o = vec4(gl_FrontFacing ? 1.0 : 2.0); }
)",
          kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  const std::vector<float> ccw = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1};
  const std::vector<float> cw = {-1, -1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1};
  struct Case {
    const std::vector<float>* tri;
    bool front_ccw;
    interp::RenderState::Cull cull;
    float want;  // at pixel (1, 1); 0 = culled
  } cases[] = {
      {&ccw, true, interp::RenderState::Cull::kNone, 1.0f},  {&cw, true, interp::RenderState::Cull::kNone, 2.0f},
      {&ccw, false, interp::RenderState::Cull::kNone, 2.0f}, {&cw, false, interp::RenderState::Cull::kNone, 1.0f},
      {&ccw, true, interp::RenderState::Cull::kBack, 1.0f},  {&cw, true, interp::RenderState::Cull::kBack, 0.0f},
      {&ccw, true, interp::RenderState::Cull::kFront, 0.0f}, {&cw, true, interp::RenderState::Cull::kFront, 2.0f},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(testing_case_name(c.tri == &ccw, c.front_ccw, int(c.cull)));
    s.clear(0.0f);
    interp::RenderState st;
    st.front_ccw = c.front_ccw;
    st.cull = c.cull;
    ASSERT_TRUE(s.draw(*c.tri, {}, interp::Topology::kTriangles, st).ok);
    EXPECT_EQ(s.px(1, 1)[0], c.want);
    EXPECT_EQ(s.px(2, 3)[0], c.want);
    EXPECT_EQ(s.px(7, 7)[0], 0.0f);  // outside the lower-left half
  }
}

}  // namespace
}  // namespace fragcheck
