// Clipping in clip space, before the divide by w (Sutherland-Hodgman): against the near plane
// (z >= -w), against w > 0 (a vertex at or behind the eye has no window position), and against
// a guard band 2^16 pixels around the viewport centre (guard_band()). The far plane and the
// viewport's sides are not clipped: depth clipping and the pixel bounds do that per fragment.
#pragma once

#include <vector>

#include "interp/pipeline/vertex_stage.h"

namespace fragcheck::interp::pipeline {

/// The guard band: a vertex is inside when |clip x| <= x * w and |clip y| <= y * w.
struct GuardBand {
  float x, y;
};

/// The guard band of a viewport `width` x `height` pixels.
GuardBand guard_band(int width, int height);

/// Whether a triangle reaches past the near plane, w > 0 or the guard band. Nearly all do not,
/// and skip clipping.
bool needs_clipping(const Vertex* const corners[3], const GuardBand& guard);

/// The triangle (a, b, c) clipped to the near plane, w > 0 and the guard band: a convex polygon
/// in the same winding (fewer than three vertices: nothing is left). New vertices interpolate
/// position and varyings linearly in clip space, where that is the perspective-correct value.
std::vector<Vertex> clip_triangle(const Vertex& a, const Vertex& b, const Vertex& c, const GuardBand& guard);

}  // namespace fragcheck::interp::pipeline
