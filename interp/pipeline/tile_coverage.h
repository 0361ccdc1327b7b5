// Rasterizing one triangle over one 8x8 tile: GL's top-left fill rule at pixel centres on edge
// functions in 24.8 fixed point, depth clipping, and the screen-space barycentrics, window z
// and perspective weights of all 64 lanes, helper lanes included (derivatives need them).
// These are the rasterizer's hot loops: plain 64-lane loops that tile_coverage.cpp builds
// twice (FRAGCHECK_KERNEL_CLONES, kernel_clones.h). The attribute goes on the definitions
// only: on a declaration, GCC makes every caller emit its own resolver of clones it cannot see.
#pragma once

#include <cstdint>

#include "interp/compiled_stage.h"
#include "interp/pipeline/triangle_setup.h"

namespace fragcheck::interp::pipeline {

/// Per-triangle edge-function steps from a tile's first pixel centre to each lane, in
/// lane order. They are exact integers held in double.
struct EdgeSteps {
  int64_t edx[3], edy[3];
  bool top_left[3];
  int corner_lane[4];  // lanes of the tile's corner pixels (0,0), (7,0), (0,7), (7,7)
  alignas(64) double step[3][kLanes];
};

/// The steps of `tri` for the lane layout `lane_x`, `lane_y` (TileLanes), once per triangle.
void edge_steps(const Triangle& tri, const int* lane_x, const int* lane_y, EdgeSteps* es);

/// Coverage of one 8x8 tile by `tri` (GL top-left rule at pixel centres, depth clipping) and
/// the screen-space barycentrics and window z of all 64 lanes (left unset when no lane is
/// covered). Edge functions are exact
/// integers in 24.8 fixed point, summed in double, which holds them exactly, so the loop
/// vectorizes without changing a bit.
uint64_t cover_tile(const Triangle& tri, const EdgeSteps& es, int tx, int ty, const int* lane_x, const int* lane_y,
                    float (*b)[kLanes], float* fz);

/// Perspective-correct weights of every lane (helpers included) and 1/w for gl_FragCoord.w.
void perspective_weights(const Triangle& tri, const float (*b)[kLanes], float (*pw)[kLanes], float* fw);

}  // namespace fragcheck::interp::pipeline
