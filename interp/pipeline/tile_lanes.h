// Where each of a batch's 64 lanes sits in its 8x8 tile: the 16 2x2 quads in rows of four,
// lanes 4q..4q+3 = quad q, lane 4q + i = pixel (i & 1, i >> 1) of the quad. Keeping a quad's
// four pixels in neighbouring lanes is what lets derivatives difference within a quad.
#pragma once

#include <cstdint>

#include "interp/compiled_stage.h"

namespace fragcheck::interp::pipeline {

/// The pixel of each lane and the lane of each pixel.
struct TileLanes {
  int x[kLanes], y[kLanes];       // pixel offset of each lane inside its tile
  uint8_t lane_of_pixel[kLanes];  // [y * 8 + x]: the lane of tile pixel (x, y)
};

/// Builds the layout at compile time (kTileLanes).
constexpr TileLanes make_tile_lanes() {
  TileLanes t{};
  for (int l = 0; l < kLanes; ++l) {
    int q = l >> 2, sub = l & 3;
    t.x[l] = (q % 4) * 2 + (sub & 1);
    t.y[l] = (q / 4) * 2 + (sub >> 1);
  }
  for (int l = 0; l < kLanes; ++l) t.lane_of_pixel[t.y[l] * 8 + t.x[l]] = uint8_t(l);
  return t;
}

/// The one lane layout of the rasterizer and the fragment stage.
inline constexpr TileLanes kTileLanes = make_tile_lanes();

}  // namespace fragcheck::interp::pipeline
