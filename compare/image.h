// The image an engine hands over for comparison: floats and/or the engine's own RGBA8 values,
// and which pixels a primitive covered. Every engine (engines/) produces one; compare/ reads it.
#pragma once

#include <cstdint>
#include <vector>

namespace fragcheck::compare {

struct EngineImage {
  int width = 0, height = 0;
  /// width*height*4 floats, row 0 = bottom, unclamped. May be empty when rgba8 is given (an
  /// engine that only reads back UNORM8): the floats are then taken as k/255.
  std::vector<float> rgba;
  /// width*height*4, the engine's own 8-bit result; empty = derived from rgba with
  /// interp::to_unorm8.
  std::vector<uint8_t> rgba8;
  /// width*height, 1 = a primitive wrote the pixel; empty = every pixel.
  std::vector<uint8_t> covered;
  /// The values are double-precision oracle results rounded to float, so a ULP distance against
  /// this image is a distance from the correctly rounded result. Carried into the report.
  bool exact_double = false;
};

}  // namespace fragcheck::compare
