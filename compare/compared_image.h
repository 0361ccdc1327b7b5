// One image as the comparison reads it (metrics.cpp and heatmap.cpp): engines hand over
// floats, 8-bit values or both, and whatever is missing is derived once here so the per-pixel
// loops never have to ask. Internal to compare/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "compare/image.h"
#include "compare/metrics.h"

namespace fragcheck::compare::detail {

/// One image as the comparison reads it. Engines may hand over floats, 8-bit values or both;
/// whatever is missing is derived once here so the per-pixel loop never has to ask.
struct ComparedImage {
  int width = 0, height = 0;
  std::vector<float> derived_rgba;
  std::vector<uint8_t> derived_rgba8;
  const float* rgba = nullptr;
  const uint8_t* rgba8 = nullptr;
  const uint8_t* covered = nullptr;

  ComparedImage() = default;
  // The pointers may point into this object's own vectors, so a copy would dangle.
  ComparedImage(const ComparedImage&) = delete;
  ComparedImage& operator=(const ComparedImage&) = delete;

  bool is_covered(size_t pixel) const { return covered == nullptr || covered[pixel] != 0; }
};

std::string size_text(int width, int height);
/// Checks the lengths of `image`'s buffers against its size (throws std::invalid_argument
/// naming `which` image) and fills `out`.
void prepare(const EngineImage& image, const char* which, ComparedImage* out);
/// Throws std::invalid_argument when the sizes differ or the tolerance is out of range.
void check_inputs(const EngineImage& test, const EngineImage& reference, const Tolerance& tolerance);
/// The largest RGBA8 step difference of one pixel over the first `channels` channels.
int pixel_steps(const ComparedImage& test, const ComparedImage& reference, size_t pixel, int channels);
bool pixel_has_nan(const ComparedImage& test, const ComparedImage& reference, size_t pixel, int channels);

}  // namespace fragcheck::compare::detail
