// Diff images that show where a comparison's errors are: a heat map of RGBA8 step differences,
// and test | reference | heat map side by side. Written through OpenImageIO.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compare/image.h"
#include "compare/metrics.h"

namespace fragcheck::compare {

/// Per pixel, the largest RGBA8 step difference over the compared channels on a ramp:
/// 0 black, 1 dark blue, 2 yellow, >= 3 red brightening up to 16 steps. A pixel with a NaN is
/// white (its 8-bit values may well agree); covered by only one image magenta; covered by
/// neither dark grey. Top row first in the file; RGB; format by extension (PNG intended).
/// Returns false with `error` set instead of throwing, for bad images too.
bool write_heatmap(const std::string& path, const EngineImage& test, const EngineImage& reference,
                   const Tolerance& tolerance, std::string* error);

/// test | reference | heat map side by side (3 * width by height), RGB: alpha is left out
/// because a viewer would composite it away and hide the colour being compared.
bool write_side_by_side(const std::string& path, const EngineImage& test,
                        const EngineImage& reference, const Tolerance& tolerance,
                        std::string* error);

/// RGB pixels (width*height*3, bottom row first, as images here are held) to an image file
/// written atomically; false with `error` set.
bool write_rgb_image(const std::string& path, int width, int height, const std::vector<uint8_t>& bottom_up,
                     std::string* error);

}  // namespace fragcheck::compare
