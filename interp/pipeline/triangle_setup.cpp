// Triangle setup (triangle_setup.h).
#include "interp/pipeline/triangle_setup.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "interp/pipeline/clipping.h"

namespace fragcheck::interp::pipeline {

namespace {

/// Sets up the triangle of clipped corners `vs` whose flat varyings are `flat`. False when it
/// draws nothing: a position that is not finite, zero area, culled, or outside the viewport.
bool setup_triangle(const Vertex* const vs[3], const float* flat, const Viewport& vp, const RenderState& state,
                    Triangle* out) {
  Triangle& tri = *out;
  bool finite = true;
  for (int i = 0; i < 3; ++i) {
    float w = vs[i]->clip[3];
    float xn = vs[i]->clip[0] / w, yn = vs[i]->clip[1] / w, zn = vs[i]->clip[2] / w;
    double xw = (double(xn) + 1.0) * 0.5 * vp.w + vp.x;
    double yw = (double(yn) + 1.0) * 0.5 * vp.h + vp.y;
    finite = finite && std::isfinite(xw) && std::isfinite(yw);  // NaN/inf positions draw nothing
    double lim = 1 << 22;  // keep fixed point in range (guard band)
    tri.x[i] = int64_t(std::llround(std::clamp(xw, -lim, lim) * 256.0));
    tri.y[i] = int64_t(std::llround(std::clamp(yw, -lim, lim) * 256.0));
    tri.z[i] = zn * 0.5f + 0.5f;
    tri.inv_w[i] = 1.0f / w;
    tri.var[i] = vs[i]->varyings.data();
  }
  tri.flat = flat;
  if (!finite) return false;
  int64_t area2 = (tri.x[1] - tri.x[0]) * (tri.y[2] - tri.y[0]) - (tri.x[2] - tri.x[0]) * (tri.y[1] - tri.y[0]);
  if (area2 == 0) return false;
  bool ccw = area2 > 0;
  tri.front = ccw == state.front_ccw;
  if (state.cull == RenderState::Cull::kBack && !tri.front) return false;
  if (state.cull == RenderState::Cull::kFront && tri.front) return false;
  if (!ccw) {  // make counter-clockwise so inside means all edge functions >= 0
    std::swap(tri.x[1], tri.x[2]);
    std::swap(tri.y[1], tri.y[2]);
    std::swap(tri.z[1], tri.z[2]);
    std::swap(tri.inv_w[1], tri.inv_w[2]);
    std::swap(tri.var[1], tri.var[2]);
    area2 = -area2;
  }
  tri.area2 = area2;
  tri.inv_area = 1.0 / double(area2);
  int64_t mnx = std::min({tri.x[0], tri.x[1], tri.x[2]}), mxx = std::max({tri.x[0], tri.x[1], tri.x[2]});
  int64_t mny = std::min({tri.y[0], tri.y[1], tri.y[2]}), mxy = std::max({tri.y[0], tri.y[1], tri.y[2]});
  tri.minx = int(std::max<int64_t>({int64_t(vp.x), 0, (mnx >> 8) - 1}));
  tri.miny = int(std::max<int64_t>({int64_t(vp.y), 0, (mny >> 8) - 1}));
  tri.maxx = int(std::min<int64_t>({int64_t(vp.x + vp.w - 1), int64_t(vp.fb_width - 1), (mxx >> 8) + 1}));
  tri.maxy = int(std::min<int64_t>({int64_t(vp.y + vp.h - 1), int64_t(vp.fb_height - 1), (mxy >> 8) + 1}));
  return tri.minx <= tri.maxx && tri.miny <= tri.maxy;
}

}  // namespace

Viewport viewport_of(const RenderState& state, const Framebuffer& fb) {
  return {state.viewport_x, state.viewport_y, state.viewport_w < 0 ? fb.width : state.viewport_w,
          state.viewport_h < 0 ? fb.height : state.viewport_h, fb.width, fb.height};
}

void setup_triangles(const std::vector<TriangleIds>& prims, const ShadedVertices& shaded, const Viewport& viewport,
                     const RenderState& state, TriangleList* out) {
  const GuardBand guard = guard_band(viewport.w, viewport.h);
  std::vector<const Vertex*> poly_vertices;
  for (const TriangleIds& t : prims) {
    const Vertex* corners[3] = {&shaded.of(t[0]), &shaded.of(t[1]), &shaded.of(t[2])};
    // Every triangle of the clipped polygon is flat-shaded from the original provoking vertex.
    const float* flat_src = corners[2]->varyings.data();
    poly_vertices.assign(corners, corners + 3);
    if (needs_clipping(corners, guard)) {
      poly_vertices.clear();
      for (Vertex& v : clip_triangle(*corners[0], *corners[1], *corners[2], guard)) {
        out->clipped.push_back(std::move(v));
        poly_vertices.push_back(&out->clipped.back());
      }
    }
    if (poly_vertices.size() < 3) continue;
    for (size_t k = 1; k + 1 < poly_vertices.size(); ++k) {
      const Vertex* vs[3] = {poly_vertices[0], poly_vertices[k], poly_vertices[k + 1]};
      Triangle tri;
      if (setup_triangle(vs, flat_src, viewport, state, &tri)) out->triangles.push_back(tri);
    }
  }
}

}  // namespace fragcheck::interp::pipeline
