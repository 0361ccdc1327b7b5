// Clipping (clipping.h).
#include "interp/pipeline/clipping.h"

#include <algorithm>
#include <cmath>

namespace fragcheck::interp::pipeline {

namespace {

Vertex lerp_vertex(const Vertex& a, const Vertex& b, float t) {
  Vertex v;
  for (int k = 0; k < 4; ++k) v.clip[k] = a.clip[k] + (b.clip[k] - a.clip[k]) * t;
  v.varyings.resize(a.varyings.size());
  for (size_t k = 0; k < a.varyings.size(); ++k) v.varyings[k] = a.varyings[k] + (b.varyings[k] - a.varyings[k]) * t;
  return v;
}

// Clip a polygon against one plane dist(v) >= 0.
template <class D>
std::vector<Vertex> clip_plane(const std::vector<Vertex>& poly, D dist) {
  std::vector<Vertex> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vertex& a = poly[i];
    const Vertex& b = poly[(i + 1) % poly.size()];
    float da = dist(a), db = dist(b);
    if (da >= 0) out.push_back(a);
    // interpolate from the inside vertex: exact when the outside one is huge
    if ((da >= 0) != (db >= 0))
      out.push_back(da >= 0 ? lerp_vertex(a, b, da / (da - db)) : lerp_vertex(b, a, db / (db - da)));
  }
  return out;
}

}  // namespace

GuardBand guard_band(int width, int height) {
  // Guard band: clip x and y at 2^16 pixels around the viewport centre, so window coordinates
  // stay where 24.8 edge functions are exact in double and the clamp in triangle setup never
  // bends an edge (clamping a far vertex would distort coverage and varyings).
  return {float(65536.0 * 2.0 / std::max(width, 1)), float(65536.0 * 2.0 / std::max(height, 1))};
}

bool needs_clipping(const Vertex* const corners[3], const GuardBand& guard) {
  bool need_clip = false;
  for (int i = 0; i < 3; ++i) {
    const Vertex* v = corners[i];
    need_clip = need_clip || v->clip[2] < -v->clip[3] || v->clip[3] <= 0 ||
                std::fabs(v->clip[0]) > guard.x * v->clip[3] || std::fabs(v->clip[1]) > guard.y * v->clip[3];
  }
  return need_clip;
}

std::vector<Vertex> clip_triangle(const Vertex& a, const Vertex& b, const Vertex& c, const GuardBand& guard) {
  const float guard_x = guard.x, guard_y = guard.y;
  std::vector<Vertex> poly{a, b, c};
  poly = clip_plane(poly, [](const Vertex& v) { return v.clip[2] + v.clip[3]; });
  poly = clip_plane(poly, [](const Vertex& v) { return v.clip[3] - 1e-6f; });
  poly = clip_plane(poly, [guard_x](const Vertex& v) { return guard_x * v.clip[3] - v.clip[0]; });
  poly = clip_plane(poly, [guard_x](const Vertex& v) { return guard_x * v.clip[3] + v.clip[0]; });
  poly = clip_plane(poly, [guard_y](const Vertex& v) { return guard_y * v.clip[3] - v.clip[1]; });
  poly = clip_plane(poly, [guard_y](const Vertex& v) { return guard_y * v.clip[3] + v.clip[1]; });
  return poly;
}

}  // namespace fragcheck::interp::pipeline
