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
#include <bit>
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
                          const interp::RenderState& state = {}, const std::vector<uint32_t>& indices = {}) {
    interp::DrawCall call;
    call.topology = topology;
    call.count = uint32_t(indices.empty() ? positions.size() / 4 : indices.size());
    call.indices = indices;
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
      EXPECT_NEAR(s.px(x, y)[3], 1.0f, 2 * ulp_of(1.0f)) << "gl_FragCoord.w = 1/w = 1";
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
    SCOPED_TRACE(std::string(c.tri == &ccw ? "ccw" : "cw") + (c.front_ccw ? " front=ccw" : " front=cw") +
                 " cull=" + std::to_string(int(c.cull)));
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

// ---- near-plane clipping -------------------------------------------------------------------

// Checks a clip-space triangle against the analytic rule: a pixel is drawn where its center's
// preimage on the triangle (weights beta >= 0) has w > 0 and -w <= z <= w, and there the
// attribute, gl_FragCoord.z and gl_FragCoord.w follow from beta. Pixels within a small margin
// of any boundary are not judged. Returns {pixels that must be drawn, pixels inside the
// unclipped triangle's weights that the near plane or w <= 0 removes}.
struct ClipEval {
  bool solved = false;
  double min_beta = 0, w = 0, z = 0, a = 0;
};

ClipEval eval_clip(const Vec4d v[3], const double a[3], double x, double y, int w, int h) {
  ClipEval e;
  double beta[3];
  if (!solve_beta(v, x * 2.0 / w - 1.0, y * 2.0 / h - 1.0, beta)) return e;
  e.solved = true;
  e.min_beta = 1;
  for (int i = 0; i < 3; ++i) {
    e.w += beta[i] * v[i].w;
    e.z += beta[i] * v[i].z;
    e.a += beta[i] * a[i];
    e.min_beta = std::min(e.min_beta, beta[i]);
  }
  return e;
}

// Checks a clip-space triangle against the analytic rule: a pixel is drawn where its center's
// preimage on the triangle (weights beta >= 0) has w > 0 and -w <= z <= w, and there the
// attribute, gl_FragCoord.z and gl_FragCoord.w follow from beta. Pixels within a small margin
// of any boundary are not judged. The vertices the clipper makes are snapped to the 1/256
// pixel grid like any other, which moves values by a small fraction of their per-pixel change,
// so the tolerance is 1/128 of that change plus float rounding. Returns {pixels that must be
// drawn, pixels inside the triangle's weights that the near plane or w <= 0 removes}.
std::pair<int, int> check_clipped(Scene& s, const Vec4d v[3], const double a[3], int w, int h) {
  s.clear(-1.0f);
  std::vector<float> pos, attr;
  for (int i = 0; i < 3; ++i) {
    pos.insert(pos.end(), {float(v[i].x), float(v[i].y), float(v[i].z), float(v[i].w)});
    attr.insert(attr.end(), {float(a[i]), 0.0f, 0.0f, 0.0f});
  }
  interp::DrawResult r = s.draw(pos, attr);
  EXPECT_TRUE(r.ok);
  int drawn = 0, removed = 0, failures = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* got = s.px(x, y);
      bool was_drawn = got[0] != -1.0f;
      ClipEval e = eval_clip(v, a, x + 0.5, y + 0.5, w, h);
      if (!e.solved) continue;
      const double m = 1e-3;
      bool inside = e.min_beta > m, outside = e.min_beta < -m;
      bool in_front = e.w > 0 && (e.z + e.w) > m * e.w && (e.w - e.z) > m * e.w;
      bool behind = e.w < 0 || (e.z + e.w) < -m * std::fabs(e.w) || (e.w - e.z) < -m * std::fabs(e.w);
      if (inside && in_front) {
        ++drawn;
        if (!was_drawn) {
          if (failures++ < 8) ADD_FAILURE() << "pixel (" << x << "," << y << ") must be drawn";
          continue;
        }
        ClipEval ex = eval_clip(v, a, x + 1.5, y + 0.5, w, h), ey = eval_clip(v, a, x + 0.5, y + 1.5, w, h);
        const double want[3] = {e.a, 0.5 * e.z / e.w + 0.5, 1.0 / e.w};
        const double step[3] = {std::fabs(ex.a - e.a) + std::fabs(ey.a - e.a),
                                0.5 * (std::fabs(ex.z / ex.w - e.z / e.w) + std::fabs(ey.z / ey.w - e.z / e.w)),
                                std::fabs(1.0 / ex.w - 1.0 / e.w) + std::fabs(1.0 / ey.w - 1.0 / e.w)};
        const int channel[3] = {0, 2, 3};
        for (int k = 0; k < 3; ++k) {
          double tol = 1e-6 + 1e-5 * std::fabs(want[k]) + step[k] / 128.0;
          if (!(std::fabs(got[channel[k]] - want[k]) <= tol) && failures++ < 8)
            ADD_FAILURE() << "pixel (" << x << "," << y << ") channel " << channel[k] << ": got " << got[channel[k]]
                          << ", want " << want[k] << " +- " << tol;
        }
      } else if (outside || behind) {
        removed += inside;
        if (was_drawn && failures++ < 8) ADD_FAILURE() << "pixel (" << x << "," << y << ") must not be drawn";
      }
    }
  EXPECT_EQ(failures, 0);
  return {drawn, removed};
}

TEST(Raster, NearPlaneClippingDrawsOnlyTheVisiblePart) {
  constexpr int kW = 32;
  Scene s(kInterpFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  const double a[3] = {1.0, 1.5, 2.0};
  struct Case {
    const char* what;
    Vec4d v[3];
    int min_drawn, min_removed;  // what the analytic rule gives: 392/49, 185/52, 151/198, 318/0
  } cases[] = {
      {"one vertex in front of the eye but behind the near plane",
       {{-2.0, -1.5, -3.0, 0.5}, {0.9, -0.8, 0.2, 1.0}, {-0.5, 0.9, 1.0, 2.0}}, 350, 40},
      {"one vertex behind the eye (w < 0)", {{0.1, -1.0, 0.5, -0.3}, {0.9, -0.8, 0.2, 1.0}, {-0.5, 0.9, 1.0, 2.0}}, 150, 40},
      {"two vertices behind the near plane", {{-0.9, -0.9, -1.5, 1.0}, {0.9, -0.8, -2.5, 1.2}, {0.1, 0.9, 0.5, 1.0}}, 130, 150},
      {"a vertex with w = 0", {{0.5, 0.5, 0.0, 0.0}, {-0.5, -0.5, 0.0, 1.0}, {0.5, -0.8, 0.0, 1.0}}, 300, 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    auto [drawn, removed] = check_clipped(s, c.v, a, kW, kW);
    EXPECT_GE(drawn, c.min_drawn);
    EXPECT_GE(removed, c.min_removed);
  }
}

TEST(Raster, TrianglesEntirelyBehindTheNearPlaneOrTheEyeDrawNothing) {
  constexpr int kW = 16;
  Scene s(kCoverFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  const std::vector<std::vector<float>> cases = {
      {-1, -1, -2, 1, 1, -1, -2, 1, -1, 1, -2, 1},          // z < -w everywhere
      {-1, -1, -1.5f, 1, 1, -1, -3, 2, -1, 1, -1.01f, 1},   // z < -w, varying w
      {1, 1, 0, -1, -1, 1, 0, -1, 1, -1, 0, -1},            // w < 0 everywhere
      {0.5f, 0.5f, 0, 0, -0.5f, 0, 0, 0, 0, -0.5f, 0, 0},  // w = 0 everywhere
      {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},                 // all zero
  };
  for (const auto& tri : cases) {
    s.clear(0.0f);
    ASSERT_TRUE(s.draw(tri).ok);
    int drawn = 0;
    for (int k = 0; k < kW * kW; ++k) drawn += s.px(k % kW, k / kW)[0] != 0.0f;
    EXPECT_EQ(drawn, 0);
  }
}

// ---- depth test ------------------------------------------------------------------------------

constexpr const char* kAttrFS = R"(#version 300 es
precision highp float;
in vec4 v_attr;
out vec4 o;
void main() { o = v_attr; }
)";

std::vector<float> flat_attr(int vertices, float value) {
  std::vector<float> a;
  for (int k = 0; k < vertices; ++k) a.insert(a.end(), {value, 0, 0, 1});
  return a;
}

// A: the lower-left half at z_ndc -0.2 (window 0.4), colour 1; B: the full screen at z_ndc 0.4
// (window 0.7), colour 2. With LESS, A wins where it covers, in either draw order, in one draw
// call or two.
TEST(Raster, DepthTestLessKeepsTheNearerTriangleInBothOrders) {
  constexpr int kW = 16;
  Scene s(kAttrFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  const std::vector<float> a = {-1, -1, -0.2f, 1, 1, -1, -0.2f, 1, -1, 1, -0.2f, 1};
  const std::vector<float> b = {-1, -1, 0.4f, 1, 1, -1, 0.4f, 1, -1, 1, 0.4f, 1,
                                -1, 1, 0.4f, 1, 1, -1, 0.4f, 1, 1, 1, 0.4f, 1};
  interp::RenderState st;
  st.depth_test = true;
  auto in_a = [](int x, int y) { return x + y < 15; };  // x + y = 15 is A's right edge
  auto check = [&](const char* what) {
    SCOPED_TRACE(what);
    for (int y = 0; y < kW; ++y)
      for (int x = 0; x < kW; ++x) {
        EXPECT_EQ(s.px(x, y)[0], in_a(x, y) ? 1.0f : 2.0f) << x << "," << y;
        EXPECT_NEAR(s.fb.depth[size_t(y) * kW + x], in_a(x, y) ? 0.4 : 0.7, 1e-6) << x << "," << y;
      }
  };
  for (bool a_first : {true, false}) {
    std::vector<float> pos = a_first ? a : b, attr = flat_attr(a_first ? 3 : 6, a_first ? 1.0f : 2.0f);
    const std::vector<float>& second = a_first ? b : a;
    std::vector<float> second_attr = flat_attr(a_first ? 6 : 3, a_first ? 2.0f : 1.0f);
    s.clear(0.0f);
    ASSERT_TRUE(s.draw(pos, attr, interp::Topology::kTriangles, st).ok);
    ASSERT_TRUE(s.draw(second, second_attr, interp::Topology::kTriangles, st).ok);
    check(a_first ? "two draws, A first" : "two draws, B first");
    std::vector<float> both = pos, both_attr = attr;
    both.insert(both.end(), second.begin(), second.end());
    both_attr.insert(both_attr.end(), second_attr.begin(), second_attr.end());
    s.clear(0.0f);
    ASSERT_TRUE(s.draw(both, both_attr, interp::Topology::kTriangles, st).ok);
    check(a_first ? "one draw, A first" : "one draw, B first");
  }
}

// Primitive order when a whole tile meets quads still waiting in its row's batch: A covers a
// corner of tile (0, 0) only, so its quads wait for more; B, drawn after A in the same call,
// covers every tile whole and goes straight to the registers. A's waiting quads must still be
// written first (B wins everywhere), whatever the thread count.
TEST(Raster, WholeTileOfALaterTriangleLandsAfterWaitingQuadsOfAnEarlierOne) {
  constexpr int kW = 32;
  Scene s(kAttrFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  std::vector<float> pos, attr = flat_attr(3, 1.0f);
  add_tri(pos, {0.25, 0.25}, {5.75, 0.25}, {0.25, 5.75}, kW, kW);       // A: pixels of tile (0, 0)
  add_tri(pos, {-40, -40}, {120, -40}, {-40, 120}, kW, kW);            // B: the whole target
  std::vector<float> b_attr = flat_attr(3, 2.0f);
  attr.insert(attr.end(), b_attr.begin(), b_attr.end());
  // The same two triangles B first: A's quads, waiting at the end of the call, land last.
  std::vector<float> pos_ba(pos.begin() + 12, pos.end()), attr_ba = b_attr;
  pos_ba.insert(pos_ba.end(), pos.begin(), pos.begin() + 12);
  attr_ba.insert(attr_ba.end(), attr.begin(), attr.begin() + 12);
  auto in_a = [](int x, int y) { return covers({0.25, 0.25}, {5.75, 0.25}, {0.25, 5.75}, {x + 0.5, y + 0.5}); };
  for (int threads : {1, 2}) {
    interp::RenderState st;
    st.threads = threads;
    for (bool a_first : {true, false}) {
      s.clear(0.0f);
      ASSERT_TRUE(s.draw(a_first ? pos : pos_ba, a_first ? attr : attr_ba, interp::Topology::kTriangles, st).ok);
      for (int y = 0; y < kW; ++y)
        for (int x = 0; x < kW; ++x) {  // interpolated: 1 or 2 within rounding
          float want = !a_first && in_a(x, y) ? 1.0f : 2.0f;
          ASSERT_NEAR(s.px(x, y)[0], want, 1e-5f) << x << "," << y << ", " << threads << " threads, A "
                                                  << (a_first ? "first" : "last");
        }
    }
    // C covers tile columns 1-3 whole but not tile (0, 0): A's waiting quads are elsewhere in
    // the row and must survive C's whole tiles.
    std::vector<float> pos_ac(pos.begin(), pos.begin() + 12), attr_ac = attr;
    add_tri(pos_ac, {8, -200}, {300, 50}, {8, 300}, kW, kW);
    s.clear(0.0f);
    ASSERT_TRUE(s.draw(pos_ac, attr_ac, interp::Topology::kTriangles, st).ok);
    for (int y = 0; y < kW; ++y)
      for (int x = 0; x < kW; ++x) {
        float want = x >= 8 ? 2.0f : in_a(x, y) ? 1.0f : 0.0f;
        ASSERT_NEAR(s.px(x, y)[0], want, 1e-5f) << x << "," << y << ", " << threads << " threads, A then C";
      }
  }
}

// Whole tiles are written row by row (streaming stores); a capture, a discard or a depth test
// sends the same fragments down the per-lane path. Both must leave the same framebuffer words.
TEST(Raster, WholeTileWritesMatchThePerLanePath) {
  constexpr int kW = 40;  // not a multiple of 8: the last tile column and row are partial
  constexpr const char* kDiscardFS = R"(#version 300 es
precision highp float;
in vec4 v_attr;
uniform float cut;
out vec4 o;
void main() {
  if (v_attr.x > cut) discard;
  o = vec4(v_attr.x, v_attr.y * 3.0, gl_FragCoord.x, 1.0 / (1.0 + v_attr.z));
}
)";
  std::vector<float> pos, attr;
  add_tri(pos, {-3.3, -2.1}, {47.9, 1.7}, {5.2, 45.6}, kW, kW);
  add_tri(pos, {47.9, 1.7}, {44.1, 43.3}, {5.2, 45.6}, kW, kW);
  for (float a : {0.1f, 0.7f, 0.3f, 0.9f, 0.2f, 0.4f, 0.5f, 0.8f, 0.6f, 0.15f, 0.35f, 0.55f,
                  0.9f, 0.1f, 0.25f, 0.45f, 0.3f, 0.6f, 0.7f, 0.05f, 0.2f, 0.8f, 0.4f, 0.65f})
    attr.push_back(a);
  auto render = [&](float cut, bool capture, bool depth) {
    frontend::BuildResult b = frontend::build_program({std::string(kVS), "t.vert"}, {std::string(kDiscardFS), "t.frag"},
                                                      frontend::CompileOptions{});
    EXPECT_TRUE(b.ok()) << format_diagnostics(b.diagnostics);
    interp::Program prog(std::move(b.vertex), std::move(b.fragment));
    interp::UniformStore u(prog);
    u.set("cut", {cut});
    interp::Framebuffer fb(kW, kW);
    fb.clear_color({-1, -1, -1, -1});
    fb.clear_depth(1.0f);
    interp::DrawCall call;
    call.count = 6;
    call.uniforms = &u;
    call.attribs = {{"position", 4, pos}, {"attr", 4, attr}};
    interp::FragmentCapture cap;
    if (capture) call.capture = &cap;
    interp::RenderState st;
    st.depth_test = depth;
    EXPECT_TRUE(interp::draw(prog, call, st, fb).ok);
    return fb.color[0];
  };
  for (float cut : {2.0f, 0.5f}) {  // 2.0: nothing discarded; 0.5: about half of the pixels
    SCOPED_TRACE(cut);
    std::vector<float> whole = render(cut, false, false);
    int written = 0;
    for (size_t k = 0; k < whole.size(); k += 4) written += whole[k + 3] != -1.0f;
    EXPECT_GT(written, cut > 1.0f ? kW * kW * 9 / 10 : kW * kW / 5);
    for (auto [capture, depth] : {std::pair{true, false}, std::pair{false, true}}) {
      std::vector<float> per_lane = render(cut, capture, depth);
      ASSERT_EQ(per_lane.size(), whole.size());
      for (size_t k = 0; k < whole.size(); ++k)
        ASSERT_EQ(std::bit_cast<uint32_t>(per_lane[k]), std::bit_cast<uint32_t>(whole[k]))
            << "word " << k << (capture ? " (capture)" : " (depth test)");
    }
  }
}

TEST(Raster, DepthTestEqualDepthKeepsTheFirstAndFarPlaneFails) {
  constexpr int kW = 8;
  Scene s(kAttrFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  interp::RenderState st;
  st.depth_test = true;
  const std::vector<float> t = {-1, -1, 0.25f, 1, 3, -1, 0.25f, 1, -1, 3, 0.25f, 1};
  s.clear(0.0f);
  ASSERT_TRUE(s.draw(t, flat_attr(3, 1.0f), interp::Topology::kTriangles, st).ok);
  ASSERT_TRUE(s.draw(t, flat_attr(3, 2.0f), interp::Topology::kTriangles, st).ok);
  EXPECT_EQ(s.px(3, 3)[0], 1.0f) << "LESS fails for equal depth";
  // z_ndc = 1 gives window z = 1, which does not pass LESS against the cleared 1.0 ...
  const std::vector<float> far = {-1, -1, 1, 1, 3, -1, 1, 1, -1, 3, 1, 1};
  s.clear(0.0f);
  ASSERT_TRUE(s.draw(far, flat_attr(3, 3.0f), interp::Topology::kTriangles, st).ok);
  EXPECT_EQ(s.px(3, 3)[0], 0.0f);
  // ... but is drawn without the depth test, which also leaves the depth buffer alone
  ASSERT_TRUE(s.draw(far, flat_attr(3, 3.0f)).ok);
  EXPECT_EQ(s.px(3, 3)[0], 3.0f);
  ASSERT_TRUE(s.draw(t, flat_attr(3, 4.0f)).ok);
  EXPECT_EQ(s.fb.depth[3 * kW + 3], 1.0f);
  // depth_write = false: the test still runs, the buffer keeps its value
  st.depth_write = false;
  s.clear(0.0f);
  ASSERT_TRUE(s.draw(t, flat_attr(3, 5.0f), interp::Topology::kTriangles, st).ok);
  ASSERT_TRUE(s.draw(t, flat_attr(3, 6.0f), interp::Topology::kTriangles, st).ok);
  EXPECT_EQ(s.px(3, 3)[0], 6.0f);
  EXPECT_EQ(s.fb.depth[3 * kW + 3], 1.0f);
}

// Two planes crossing: A's window z runs 0.25..0.75 from left to right, B is flat at 0.55;
// A is kept exactly where its z at the pixel center is smaller.
TEST(Raster, DepthTestIntersectingPlanes) {
  constexpr int kW = 16;
  Scene s(kAttrFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  interp::RenderState st;
  st.depth_test = true;
  std::vector<float> a, b;
  for (float p : {-1.f, -1.f, 1.f, -1.f, -1.f, 1.f, -1.f, 1.f, 1.f, -1.f, 1.f, 1.f}) a.push_back(p), b.push_back(p);
  std::vector<float> pa, pb;
  for (size_t k = 0; k < 6; ++k) {
    float x = a[k * 2], y = a[k * 2 + 1];
    pa.insert(pa.end(), {x, y, 0.5f * x, 1});
    pb.insert(pb.end(), {x, y, 0.1f, 1});
  }
  for (bool a_first : {true, false}) {
    s.clear(0.0f);
    ASSERT_TRUE(s.draw(a_first ? pa : pb, flat_attr(6, a_first ? 1.0f : 2.0f), interp::Topology::kTriangles, st).ok);
    ASSERT_TRUE(s.draw(a_first ? pb : pa, flat_attr(6, a_first ? 2.0f : 1.0f), interp::Topology::kTriangles, st).ok);
    for (int y = 0; y < kW; ++y)
      for (int x = 0; x < kW; ++x) {
        double xn = (x + 0.5) / 8.0 - 1.0;
        double za = 0.5 + 0.25 * xn, zb = 0.5 + 0.05;
        EXPECT_EQ(s.px(x, y)[0], za < zb ? 1.0f : 2.0f) << x << "," << y;
      }
  }
}

// ---- viewport ------------------------------------------------------------------------------

TEST(Raster, ViewportOffsetMapsNdcAndLimitsDrawing) {
  constexpr int kW = 16;
  Scene s(R"(#version 300 es
precision highp float;
in vec4 v_attr;
out vec4 o;
void main() { o = vec4(gl_FragCoord.xy, v_attr.xy); }
)",
          kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  interp::RenderState st;
  st.viewport_x = 5;
  st.viewport_y = 3;
  st.viewport_w = 8;
  st.viewport_h = 4;
  // first the viewport-filling quad (attr = NDC), then a triangle three times as large
  const std::vector<float> quad = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1};
  const std::vector<float> big = {-1, -1, 0, 1, 5, -1, 0, 1, -1, 5, 0, 1};
  for (const auto* pos : {&quad, &big}) {
    std::vector<float> attr;
    for (size_t k = 0; k < pos->size() / 4; ++k) attr.insert(attr.end(), {(*pos)[k * 4], (*pos)[k * 4 + 1], 0, 0});
    s.clear(-1.0f);
    ASSERT_TRUE(s.draw(*pos, attr, interp::Topology::kTriangles, st).ok);
    for (int y = 0; y < kW; ++y)
      for (int x = 0; x < kW; ++x) {
        const float* p = s.px(x, y);
        bool in = x >= 5 && x < 13 && y >= 3 && y < 7;
        if (!in) {
          EXPECT_EQ(p[0], -1.0f) << "outside the viewport: " << x << "," << y;
          continue;
        }
        EXPECT_EQ(p[0], x + 0.5f);
        EXPECT_EQ(p[1], y + 0.5f);
        EXPECT_NEAR(p[2], (x - 5 + 0.5) / 4.0 - 1.0, 1e-6) << x << "," << y;
        EXPECT_NEAR(p[3], (y - 3 + 0.5) / 2.0 - 1.0, 1e-6) << x << "," << y;
      }
  }
}

// ---- strips, fans, provoking vertex --------------------------------------------------------

constexpr const char* kFlatFS = R"(#version 300 es
precision highp float;
flat in vec4 v_flat;
flat in int v_vid;
out vec4 o;
void main() { o = vec4(v_flat.x, float(v_vid), gl_FrontFacing ? 1.0 : 2.0, 1.0); }
)";

// Draws `verts` (window coordinates) with `topology` and checks every pixel whose center is
// inside exactly one of `tris` (indices into verts, in GL's primitive order): the flat inputs
// come from the triangle's last vertex (GL ES 3.0 Table 2.12: 3i, i+2, i+2 for triangles,
// strips and fans), and gl_FrontFacing is `front`.
void check_flat(interp::Topology topology, const std::vector<P2>& verts, const std::vector<std::array<int, 3>>& tris,
                bool front, const std::vector<uint32_t>& indices = {}) {
  constexpr int kW = 32, kH = 16;
  Scene s(kFlatFS, kW, kH);
  ASSERT_TRUE(s.ok) << s.log;
  s.clear(-1.0f);
  std::vector<float> pos, attr;
  for (size_t k = 0; k < verts.size(); ++k) {
    pos.insert(pos.end(), {ndc(verts[k].x, kW), ndc(verts[k].y, kH), 0.0f, 1.0f});
    attr.insert(attr.end(), {float(100 + 7 * k), 0, 0, 0});
  }
  ASSERT_TRUE(s.draw(pos, attr, topology, {}, indices).ok);
  int checked = 0;
  std::vector<int> seen(tris.size(), 0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      int which = -1, hits = 0;
      for (size_t t = 0; t < tris.size(); ++t)
        if (covers(verts[size_t(tris[t][0])], verts[size_t(tris[t][1])], verts[size_t(tris[t][2])], {x + 0.5, y + 0.5})) {
          which = int(t);
          ++hits;
        }
      const float* p = s.px(x, y);
      if (hits == 0) {
        EXPECT_EQ(p[0], -1.0f) << x << "," << y;
        continue;
      }
      ASSERT_EQ(hits, 1) << "test geometry overlaps at " << x << "," << y;
      int provoking = tris[size_t(which)][2];
      EXPECT_EQ(p[0], float(100 + 7 * provoking)) << "triangle " << which << " at " << x << "," << y;
      EXPECT_EQ(p[1], float(provoking)) << "gl_VertexID of the provoking vertex, triangle " << which;
      EXPECT_EQ(p[2], front ? 1.0f : 2.0f) << "triangle " << which;
      ++checked;
      seen[size_t(which)]++;
    }
  for (size_t t = 0; t < tris.size(); ++t) EXPECT_GT(seen[t], 0) << "triangle " << t << " covers no pixel center";
  EXPECT_GT(checked, 100);
}

const std::vector<P2> kStrip = {{1, 14}, {3, 1}, {9, 15}, {12, 2}, {18, 13}, {22, 1}, {28, 14}, {31, 2}};

TEST(Raster, TriangleStripKeepsWindingAndUsesTheLastVertexAsProvoking) {
  // GL's strip triangle i is (i, i+1, i+2) for even i and (i+1, i, i+2) for odd i.
  std::vector<std::array<int, 3>> tris;
  for (int i = 0; i + 2 < 8; ++i) tris.push_back(i % 2 ? std::array<int, 3>{i + 1, i, i + 2} : std::array<int, 3>{i, i + 1, i + 2});
  for (const auto& t : tris) ASSERT_GT(cross(kStrip[size_t(t[0])], kStrip[size_t(t[1])], kStrip[size_t(t[2])]), 0);
  check_flat(interp::Topology::kTriangleStrip, kStrip, tris, true);
  // the same strip started the other way round is clockwise throughout
  std::vector<P2> mirrored = kStrip;
  for (P2& p : mirrored) p.y = 16 - p.y;
  check_flat(interp::Topology::kTriangleStrip, mirrored, tris, false);
}

TEST(Raster, TriangleFanKeepsWindingAndUsesTheLastVertexAsProvoking) {
  const std::vector<P2> fan = {{16, 8}, {31, 8}, {24, 15}, {8, 15}, {1, 8}, {8, 1}, {24, 1}};
  std::vector<std::array<int, 3>> tris;
  for (int i = 1; i + 1 < 7; ++i) tris.push_back({0, i, i + 1});
  for (const auto& t : tris) ASSERT_GT(cross(fan[size_t(t[0])], fan[size_t(t[1])], fan[size_t(t[2])]), 0);
  check_flat(interp::Topology::kTriangleFan, fan, tris, true);
  std::vector<P2> mirrored = fan;
  for (P2& p : mirrored) p.x = 32 - p.x;
  check_flat(interp::Topology::kTriangleFan, mirrored, tris, false);
}

TEST(Raster, IndependentTrianglesUseTheirThirdVertexAsProvoking) {
  const std::vector<P2> v = {{1, 1}, {15, 1}, {1, 15}, {31, 15}, {17, 15}, {31, 1}};
  check_flat(interp::Topology::kTriangles, v, {{0, 1, 2}, {3, 4, 5}}, true);
}

// With indices, the provoking vertex is the one at the triangle's last index position.
TEST(Raster, IndexedStripTakesTheProvokingVertexByIndexPosition) {
  constexpr int kW = 32, kH = 16;
  Scene s(kFlatFS, kW, kH);
  ASSERT_TRUE(s.ok) << s.log;
  s.clear(-1.0f);
  // vertices stored in reverse; the index list restores the strip order of kStrip
  std::vector<float> pos, attr;
  for (int k = 7; k >= 0; --k) {
    pos.insert(pos.end(), {ndc(kStrip[size_t(k)].x, kW), ndc(kStrip[size_t(k)].y, kH), 0.0f, 1.0f});
    attr.insert(attr.end(), {float(100 + 7 * k), 0, 0, 0});
  }
  std::vector<uint32_t> idx = {7, 6, 5, 4, 3, 2, 1, 0};
  ASSERT_TRUE(s.draw(pos, attr, interp::Topology::kTriangleStrip, {}, idx).ok);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int i = 0; i + 2 < 8; ++i) {
        std::array<int, 3> t = i % 2 ? std::array<int, 3>{i + 1, i, i + 2} : std::array<int, 3>{i, i + 1, i + 2};
        if (!covers(kStrip[size_t(t[0])], kStrip[size_t(t[1])], kStrip[size_t(t[2])], {x + 0.5, y + 0.5})) continue;
        EXPECT_EQ(s.px(x, y)[0], float(100 + 7 * (i + 2))) << x << "," << y;
        EXPECT_EQ(s.px(x, y)[1], float(7 - (i + 2))) << "gl_VertexID is the index value";
        EXPECT_EQ(s.px(x, y)[2], 1.0f);
      }
}

// ---- degenerate and hostile geometry -------------------------------------------------------

TEST(Raster, ZeroAreaTrianglesDrawNothing) {
  constexpr int kW = 16;
  Scene s(kCoverFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  const std::vector<std::array<P2, 3>> cases = {
      {P2{0.5, 0.5}, P2{15.5, 15.5}, P2{8.5, 8.5}},        // collinear, through pixel centers
      {P2{2, 3}, P2{2, 3}, P2{2, 3}},                      // one point
      {P2{1, 1}, P2{1, 1}, P2{14, 9}},                     // two coincident vertices
      {P2{3.5, 1}, P2{3.5, 15}, P2{3.5, 7}},               // vertical, through pixel centers
      {P2{1, 1}, P2{15, 15}, P2{8, 8 + 1.0 / 1024}},       // snaps to collinear on the 1/256 grid
  };
  for (const auto& t : cases) {
    s.clear(0.0f);
    std::vector<float> pos;
    add_tri(pos, t[0], t[1], t[2], kW, kW);
    ASSERT_TRUE(s.draw(pos).ok);
    int drawn = 0;
    for (int k = 0; k < kW * kW; ++k) drawn += s.px(k % kW, k / kW)[0] != 0.0f;
    EXPECT_EQ(drawn, 0) << "(" << t[0].x << "," << t[0].y << ") (" << t[1].x << "," << t[1].y << ") (" << t[2].x
                        << "," << t[2].y << ")";
  }
}

// A triangle reaching far beyond the guard band still covers the whole screen, and since
// w = 1 its attribute (= NDC x) is affine in screen space: each pixel gets its own NDC x.
TEST(Raster, HugeTriangleCoversTheScreenAndInterpolatesCorrectly) {
  constexpr int kW = 16;
  Scene s(kInterpFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  for (float big : {1e3f, 1e5f, 1e7f}) {
    SCOPED_TRACE(big);
    s.clear(-1.0f);
    const std::vector<float> pos = {-1, -1, 0, 1, big, -1, 0, 1, -1, big, 0, 1};
    const std::vector<float> attr = {-1, -1, 0, 0, big, -1, 0, 0, -1, big, 0, 0};
    ASSERT_TRUE(s.draw(pos, attr).ok);
    int bad = 0;
    for (int y = 0; y < kW; ++y)
      for (int x = 0; x < kW; ++x) {
        const float* p = s.px(x, y);
        double xn = (x + 0.5) / 8.0 - 1.0, yn = (y + 0.5) / 8.0 - 1.0;
        bool ok = std::fabs(p[0] - xn) < 1e-3 && std::fabs(p[1] - yn) < 1e-3;
        if (!ok && bad++ < 4)
          ADD_FAILURE() << "pixel (" << x << "," << y << "): got (" << p[0] << "," << p[1] << "), want (" << xn << ","
                        << yn << ")";
      }
    EXPECT_EQ(bad, 0);
  }
}

// Hostile positions must neither crash nor hang; the draw reports success.
TEST(Raster, HugeInfiniteAndNanCoordinatesDoNotCrash) {
  constexpr int kW = 16;
  Scene s(kInterpFS, kW, kW);
  ASSERT_TRUE(s.ok) << s.log;
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const float mx = std::numeric_limits<float>::max();
  const std::vector<std::vector<float>> cases = {
      {-1, -1, 0, 1, 1e30f, -1, 0, 1, -1, 1e30f, 0, 1},
      {-1e30f, -1e30f, 0, 1, 1e30f, -1e30f, 0, 1, 0, 1e30f, 0, 1},
      {-1, -1, 1e30f, 1, 1, -1, -1e30f, 1, -1, 1, 0, 1},
      {-1e30f, -1e30f, 0, 1e30f, 1e30f, -1e30f, 0, 1e30f, 0, 1e30f, 0, 1e30f},
      {-1, -1, 0, 1e-30f, 1, -1, 0, 1e-30f, -1, 1, 0, 1},
      {-mx, -mx, 0, 1, mx, -mx, 0, 1, 0, mx, 0, 1},
      {-1, -1, 0, 1, inf, -1, 0, 1, -1, inf, 0, 1},
      {-1, -1, 0, 1, -inf, inf, 0, inf, -1, 1, 0, 1},
      {nan, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1},
      {-1, -1, 0, nan, 1, -1, 0, 1, -1, 1, nan, 1},
  };
  for (size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE(k);
    s.clear(-1.0f);
    std::vector<float> attr(12, 0.5f);
    EXPECT_TRUE(s.draw(cases[k], attr).ok);
  }
  // the first case is also a real triangle: it covers the whole screen
  s.clear(-1.0f);
  ASSERT_TRUE(s.draw(cases[0]).ok);
  for (int k = 0; k < kW * kW; ++k) EXPECT_NE(s.px(k % kW, k / kW)[0], -1.0f) << k;
}

}  // namespace
}  // namespace fragcheck
