// The per-engine verdict of `compare --tolerance spec`: each pixel an engine wrote is inside
// the RGBA8 range the spec allows there (pixel_bounds.h), outside it, or not judged (unbounded,
// an edge, or covered by only one of the engine and the interpreter).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compare/image.h"
#include "spec_check/pixel_bounds.h"

namespace fragcheck::spec_check {

struct OutsidePixel {
  int x = 0, y = 0, channel = 0;
  uint8_t value = 0, lo = 0, hi = 0;
};

struct EngineVerdict {
  uint64_t judged = 0, inside = 0, outside = 0;
  uint64_t unbounded = 0, edge = 0, coverage_differs = 0;  // covered pixels not judged
  std::vector<OutsidePixel> first_outside;                 // up to 10, in row order
  /// Some pixel was judged and none lies outside its bounds.
  bool conformant() const { return judged > 0 && outside == 0; }
};

/// What the judge said of one pixel, for maps.
enum class PixelVerdict : uint8_t { kNotCovered, kInside, kOutside, kUnbounded, kEdge, kCoverageDiffers };

/// `per_pixel` (optional) receives each pixel's verdict, row 0 = bottom.
EngineVerdict judge(const PixelBounds& bounds, const compare::EngineImage& image,
                    std::vector<PixelVerdict>* per_pixel = nullptr);

/// A verdict map as RGB (bottom row first): inside dark green, outside red, unbounded magenta,
/// edge grey, covered by one side only yellow, covered by neither black.
std::vector<uint8_t> verdict_map_rgb(const std::vector<PixelVerdict>& per_pixel);

}  // namespace fragcheck::spec_check
