// Triangle setup: each assembled triangle is clipped where it needs to be, the polygon fanned
// back into triangles, and each transformed to window coordinates in 24.8 fixed point (8
// sub-pixel bits, like llvmpipe), culled by its winding, turned counter-clockwise and bounded
// by the pixels it may cover. What comes out is all the rasterizer needs per triangle.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "interp/framebuffer.h"
#include "interp/pipeline/primitive_assembly.h"
#include "interp/pipeline/vertex_stage.h"
#include "interp/renderer.h"

namespace fragcheck::interp::pipeline {

/// The viewport in window pixels and the size of the framebuffer it draws into.
struct Viewport {
  int x, y, w, h;
  int fb_width, fb_height;
};

/// RenderState's viewport, -1 sizes meaning the whole framebuffer.
Viewport viewport_of(const RenderState& state, const Framebuffer& fb);

/// A triangle ready to rasterize, counter-clockwise in window space.
struct Triangle {
  // window-space vertices
  int64_t x[3], y[3];  // 24.8 fixed point
  float z[3], inv_w[3];
  const float* var[3];  // varyings of each corner
  const float* flat;    // provoking vertex varyings
  bool front;
  int minx, miny, maxx, maxy;  // pixel bounds (inclusive)
  double inv_area;
  int64_t area2;
};

/// The triangles of a draw in primitive order, and the vertices clipping made for them.
struct TriangleList {
  // Vertices made by clipping; a deque keeps their addresses stable as it grows. Triangles
  // that need no clipping (nearly all) point at the shaded vertices directly.
  std::deque<Vertex> clipped;
  std::vector<Triangle> triangles;
};

/// Sets up `prims` over the shaded vertices into `out` (which must not move afterwards:
/// Triangle::var points into it and into `shaded`). Triangles that draw nothing are dropped.
void setup_triangles(const std::vector<TriangleIds>& prims, const ShadedVertices& shaded, const Viewport& viewport,
                     const RenderState& state, TriangleList* out);

}  // namespace fragcheck::interp::pipeline
