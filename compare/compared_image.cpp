// The shared image preparation of compare/ (compared_image.h).
#include "compare/compared_image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "interp/framebuffer.h"

namespace fragcheck::compare::detail {

std::string size_text(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

void prepare(const EngineImage& image, const char* which, ComparedImage* out) {
  if (image.width < 0 || image.height < 0)
    throw std::invalid_argument(std::string(which) + " image has a negative size " +
                                size_text(image.width, image.height));
  const size_t pixels = size_t(image.width) * size_t(image.height);
  auto check_length = [&](size_t have, size_t per_pixel, const char* field) {
    if (have != pixels * per_pixel)
      throw std::invalid_argument(std::string(which) + " image " +
                                  size_text(image.width, image.height) + ": " + field + " holds " +
                                  std::to_string(have) + " values, expected " +
                                  std::to_string(pixels * per_pixel));
  };
  if (image.rgba.empty() && image.rgba8.empty() && pixels > 0)
    throw std::invalid_argument(std::string(which) + " image has neither float nor RGBA8 values");
  if (!image.rgba.empty()) check_length(image.rgba.size(), 4, "rgba");
  if (!image.rgba8.empty()) check_length(image.rgba8.size(), 4, "rgba8");
  if (!image.covered.empty()) check_length(image.covered.size(), 1, "covered");

  out->width = image.width;
  out->height = image.height;
  if (image.rgba.empty()) {
    out->derived_rgba.resize(image.rgba8.size());
    for (size_t k = 0; k < image.rgba8.size(); ++k)
      out->derived_rgba[k] = float(image.rgba8[k]) / 255.0f;
    out->rgba = out->derived_rgba.data();
  } else {
    out->rgba = image.rgba.data();
  }
  if (image.rgba8.empty()) {
    out->derived_rgba8.resize(image.rgba.size());
    for (size_t k = 0; k < image.rgba.size(); ++k)
      out->derived_rgba8[k] = interp::to_unorm8(image.rgba[k]);
    out->rgba8 = out->derived_rgba8.data();
  } else {
    out->rgba8 = image.rgba8.data();
  }
  out->covered = image.covered.empty() ? nullptr : image.covered.data();
}

void check_inputs(const EngineImage& test, const EngineImage& reference,
                  const Tolerance& tolerance) {
  if (test.width != reference.width || test.height != reference.height)
    throw std::invalid_argument("image sizes differ: test " + size_text(test.width, test.height) +
                                ", reference " + size_text(reference.width, reference.height));
  if (tolerance.channels < 1 || tolerance.channels > 4)
    throw std::invalid_argument("tolerance compares " + std::to_string(tolerance.channels) +
                                " channels; it must be 1 to 4");
  if (tolerance.rgba8_steps < 0)
    throw std::invalid_argument("tolerance of " + std::to_string(tolerance.rgba8_steps) +
                                " RGBA8 steps is negative");
}

int pixel_steps(const ComparedImage& test, const ComparedImage& reference, size_t pixel,
                int channels) {
  int steps = 0;
  for (int c = 0; c < channels; ++c)
    steps = std::max(
        steps, std::abs(int(test.rgba8[pixel * 4 + c]) - int(reference.rgba8[pixel * 4 + c])));
  return steps;
}

bool pixel_has_nan(const ComparedImage& test, const ComparedImage& reference, size_t pixel,
                   int channels) {
  for (int c = 0; c < channels; ++c)
    if (std::isnan(test.rgba[pixel * 4 + c]) || std::isnan(reference.rgba[pixel * 4 + c]))
      return true;
  return false;
}

}  // namespace fragcheck::compare::detail
