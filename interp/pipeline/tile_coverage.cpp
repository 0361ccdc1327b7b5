// Coverage of a tile by a triangle and its lanes' weights (tile_coverage.h).
#include "interp/pipeline/tile_coverage.h"

#include "interp/kernel_clones.h"

namespace fragcheck::interp::pipeline {

void edge_steps(const Triangle& tri, const int* lane_x, const int* lane_y, EdgeSteps* es) {
  // Edge e is opposite vertex e: E_e(p) = dx (p.y - y0) - dy (p.x - x0), inside when > 0,
  // or when 0 on a top or left edge.
  for (int e = 0; e < 3; ++e) {
    int i0 = (e + 1) % 3, i1 = (e + 2) % 3;
    es->edx[e] = tri.x[i1] - tri.x[i0];
    es->edy[e] = tri.y[i1] - tri.y[i0];
    // Left edges, and horizontal edges with the triangle above them: D3D's top-left rule read
    // in GL window coordinates with row 0 first, which is what llvmpipe does (bottom_edge_rule).
    es->top_left[e] = es->edy[e] < 0 || (es->edy[e] == 0 && es->edx[e] > 0);
    for (int l = 0; l < kLanes; ++l)
      es->step[e][l] = double(es->edx[e] * 256 * lane_y[l] - es->edy[e] * 256 * lane_x[l]);
  }
  for (int l = 0; l < kLanes; ++l) {
    if (lane_y[l] == 0 && lane_x[l] == 0) es->corner_lane[0] = l;
    if (lane_y[l] == 0 && lane_x[l] == 7) es->corner_lane[1] = l;
    if (lane_y[l] == 7 && lane_x[l] == 0) es->corner_lane[2] = l;
    if (lane_y[l] == 7 && lane_x[l] == 7) es->corner_lane[3] = l;
  }
}

FRAGCHECK_KERNEL_CLONES uint64_t cover_tile(const Triangle& tri, const EdgeSteps& es, int tx, int ty,
                                            const int* lane_x, const int* lane_y, float (*b)[kLanes], float* fz) {
  double base[3];
  int64_t ox = int64_t(tx) * 8 * 256 + 128, oy = int64_t(ty) * 8 * 256 + 128;
  for (int e = 0; e < 3; ++e) {
    int i0 = (e + 1) % 3;
    base[e] = double(es.edx[e] * (oy - tri.y[i0]) - es.edy[e] * (ox - tri.x[i0]));
  }
  int x0 = tx * 8, y0 = ty * 8;
  // Each edge function at the tile's four corner pixels; it is linear over the tile, so these
  // bound it everywhere in the tile. All four strictly outside one edge: no pixel is inside it
  // (most tiles of a triangle's bounding box that are not covered leave here, before any
  // per-lane work); all strictly inside every edge: see `full` below.
  bool inside_corners = true;
  for (int e = 0; e < 3; ++e) {
    bool outside = true;
    for (int c = 0; c < 4; ++c) {
      double v = base[e] + es.step[e][es.corner_lane[c]];
      outside = outside && v < 0.0;
      inside_corners = inside_corners && v > 0.0;
    }
    if (outside) return 0;
  }
  // Barycentrics and window z of every lane: plain double/float loops that vectorize.
  for (int e = 0; e < 3; ++e)
    for (int l = 0; l < kLanes; ++l) b[e][l] = float((base[e] + es.step[e][l]) * tri.inv_area);
  for (int l = 0; l < kLanes; ++l) fz[l] = b[0][l] * tri.z[0] + b[1][l] * tri.z[1] + b[2][l] * tri.z[2];
  // A tile strictly inside all three edges at its four corner pixels is inside them everywhere
  // (edge functions are linear). With the pixel bounds and every lane's depth in range too, the
  // per-lane test below would accept all 64 lanes, so it is skipped.
  bool full = inside_corners && x0 >= tri.minx && x0 + 7 <= tri.maxx && y0 >= tri.miny && y0 + 7 <= tri.maxy;
  if (full) {
    int depth_ok = 1;
    for (int l = 0; l < kLanes; ++l) depth_ok &= (fz[l] >= 0.0f) & (fz[l] <= 1.0f);
    if (depth_ok) return ~0ull;
  }
  int tl0 = es.top_left[0], tl1 = es.top_left[1], tl2 = es.top_left[2];
  uint8_t inside[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    int px = x0 + lane_x[l], py = y0 + lane_y[l];
    double e0 = base[0] + es.step[0][l], e1 = base[1] + es.step[1][l], e2 = base[2] + es.step[2][l];
    int in = (px >= tri.minx) & (px <= tri.maxx) & (py >= tri.miny) & (py <= tri.maxy);
    in &= (e0 > 0.0) | ((e0 == 0.0) & tl0);
    in &= (e1 > 0.0) | ((e1 == 0.0) & tl1);
    in &= (e2 > 0.0) | ((e2 == 0.0) & tl2);
    in &= (fz[l] >= 0.0f) & (fz[l] <= 1.0f);  // depth clipping
    inside[l] = uint8_t(in);
  }
  uint64_t cover = 0;
  for (int l = 0; l < kLanes; ++l) cover |= uint64_t(inside[l]) << l;
  return cover;
}

FRAGCHECK_KERNEL_CLONES void perspective_weights(const Triangle& tri, const float (*b)[kLanes], float (*pw)[kLanes],
                                                 float* fw) {
  for (int l = 0; l < kLanes; ++l) {
    float s0 = b[0][l] * tri.inv_w[0], s1 = b[1][l] * tri.inv_w[1], s2 = b[2][l] * tri.inv_w[2];
    float sum = s0 + s1 + s2;
    float inv = 1.0f / sum;
    pw[0][l] = s0 * inv;
    pw[1][l] = s1 * inv;
    pw[2][l] = s2 * inv;
    fw[l] = sum;
  }
}

}  // namespace fragcheck::interp::pipeline
