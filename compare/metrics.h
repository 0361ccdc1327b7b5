// Comparing one engine's render with a reference render: the numbers every engine's report
// carries (DESIGN.md "Comparison and tolerance"). RGBA8 steps are the verdict, since that is
// what a GL implementation is held to (SPEC-NOTES.md D: truncation and dithering are
// conformant, hence the default ±1 step); the float statistics say how far inside or outside
// that an engine is. The diff images that show where they come from are in heatmap.h.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compare/image.h"

namespace fragcheck::compare {

struct Tolerance {
  int rgba8_steps = 1;  // spec allows ±1 step; must be >= 0
  double abs = -1;      // float abs tolerance; < 0 = not used
  int channels = 4;     // compare the first 1..4 channels: RGB (3) or RGBA (4)
};

struct PixelValues {
  int x = 0, y = 0;  // y counts from the bottom row, as the images store it
  std::array<float, 4> test{}, reference{};
  std::array<uint8_t, 4> test8{}, reference8{};
};

/// Statistics run over the pixels covered in both images and over the compared channels.
///
/// NaN: a channel where either float is NaN has no finite error. It makes its pixel over
/// tolerance, max_abs = inf and max_ulp the maximum uint64; it is counted in nan_channels and
/// left out of mean_abs, rmse and max_rel (which would otherwise all read NaN and hide the rest
/// of the image). psnr is computed on the values as the framebuffer would store them (clamped
/// to [0, 1], NaN -> 0, as interp::to_unorm8 does), so NaN channels do count there.
/// Infinities are ordinary values: inf vs inf is 0 error, inf vs finite is inf.
struct CompareReport {
  int width = 0, height = 0;
  Tolerance tolerance;  // what over_tolerance was judged against
  bool test_exact_double = false, reference_exact_double = false;
  uint64_t compared = 0;  // covered in both
  /// Edge pixels: covered in one image only. Reported apart and not in any statistic, since a
  /// one-pixel rasterization difference on an edge is conformant and would swamp the errors.
  uint64_t only_test = 0, only_reference = 0;
  double max_abs = 0, mean_abs = 0, rmse = 0;             // raw float values
  double psnr = std::numeric_limits<double>::infinity();  // clamped values; inf = identical
  double max_rel = 0;  // |test - ref| / |ref| over channels whose reference is nonzero
  std::array<double, 4> channel_max_abs{};  // max_abs per channel (uncompared channels stay 0)
  int max_rgba8_steps = 0;
  uint64_t max_ulp = 0;
  uint64_t nan_channels = 0;
  uint64_t over_tolerance = 0;  // compared pixels
  double fraction_over = 0;     // over_tolerance / compared; 0 when nothing was compared
  /// Compared pixels whose worst channel differs by 0, 1, 2, >= 3 steps.
  std::array<uint64_t, 4> steps_histogram{};
  /// Largest float abs error (NaN counts as inf); ties go to the first pixel in storage order
  /// (bottom row first, left to right). Set whenever anything was compared, so an identical
  /// image reports its first compared pixel with zero error.
  PixelValues worst;
  PixelValues worst_steps;  // the same, by RGBA8 step difference
  bool has_worst = false;
};

/// ULP distance between two float32 values, through the mapping of floats onto integers that
/// keeps their order: adjacent floats are 1 apart, +0 and -0 are 0 apart, and the distance
/// across zero is the sum of both sides. NaN against anything (NaN included) is the maximum.
uint64_t ulp_distance(float a, float b);

/// Throws std::invalid_argument when the sizes differ (naming both), when a buffer's length
/// does not match its image's size, or for a tolerance out of range.
CompareReport compare_images(const EngineImage& test, const EngineImage& reference,
                             const Tolerance& tolerance);

/// Every field; inf and NaN become the strings "inf", "-inf", "nan" since JSON has no such
/// numbers.
nlohmann::json to_json(const CompareReport& report);

/// One line for a console or log.
std::string summary_line(const CompareReport& report);

}  // namespace fragcheck::compare
