// Diff images: the heat map of RGBA8 step differences and the test | reference | heat map
// strip, written through OpenImageIO (heatmap.h).
#include "compare/heatmap.h"


#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "base/atomic_file.h"
#include "compare/compared_image.h"

namespace fragcheck::compare {

namespace {

using detail::ComparedImage;

using Rgb = std::array<uint8_t, 3>;

constexpr Rgb kOnlyOneCovered = {255, 0, 255};
constexpr Rgb kNeitherCovered = {64, 64, 64};
constexpr Rgb kNan = {255, 255, 255};

Rgb step_colour(int steps) {
  if (steps <= 0) return {0, 0, 0};
  if (steps == 1) return {0, 0, 160};
  if (steps == 2) return {230, 210, 0};
  // Red from a dim 3 steps to full brightness at 16 and beyond, so gross errors stand out from
  // the merely-over-tolerance ones.
  const int clamped = std::min(steps, 16);
  return {uint8_t(120 + (clamped - 3) * 135 / 13), 0, 0};
}

/// RGB heat map, bottom row first like the images.
std::vector<uint8_t> heatmap_pixels(const ComparedImage& test, const ComparedImage& reference,
                                    int channels) {
  const size_t pixels = size_t(test.width) * size_t(test.height);
  std::vector<uint8_t> rgb(pixels * 3);
  for (size_t p = 0; p < pixels; ++p) {
    const bool in_test = test.is_covered(p), in_reference = reference.is_covered(p);
    Rgb colour;
    if (in_test && in_reference)
      colour = detail::pixel_has_nan(test, reference, p, channels)
                   ? kNan
                   : step_colour(detail::pixel_steps(test, reference, p, channels));
    else
      colour = in_test || in_reference ? kOnlyOneCovered : kNeitherCovered;
    std::copy(colour.begin(), colour.end(), &rgb[p * 3]);
  }
  return rgb;
}

void set_error(std::string* error, const std::string& text) {
  if (error) *error = text;
}

/// Writes RGB pixels stored bottom row first; image files want the top row first.
bool write_rgb(const std::string& path, int width, int height,
               const std::vector<uint8_t>& bottom_up, std::string* error) {
  if (width <= 0 || height <= 0) {
    set_error(error,
              "cannot write '" + path + "': the image is empty (" + detail::size_text(width, height) + ")");
    return false;
  }
  AtomicFile file(path);  // in full or not at all; the temporary keeps the extension
  auto out = OIIO::ImageOutput::create(file.temp_path());
  if (!out) {
    set_error(error, "cannot write '" + path + "': " + OIIO::geterror());
    return false;
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  if (!out->open(file.temp_path(), spec)) {
    set_error(error, "cannot write '" + path + "': " + out->geterror());
    return false;
  }
  const size_t row_bytes = size_t(width) * 3;
  std::vector<uint8_t> top_down(bottom_up.size());
  for (int y = 0; y < height; ++y)
    std::copy_n(&bottom_up[size_t(height - 1 - y) * row_bytes], row_bytes,
                &top_down[size_t(y) * row_bytes]);
  const bool ok = out->write_image(OIIO::TypeDesc::UINT8, top_down.data());
  if (!ok) set_error(error, "cannot write '" + path + "': " + out->geterror());
  if (!out->close() && ok) {
    set_error(error, "cannot finish '" + path + "': " + out->geterror());
    return false;
  }
  std::string why;
  if (ok && !file.commit(&why)) {
    set_error(error, why);
    return false;
  }
  return ok;
}

}  // namespace

bool write_heatmap(const std::string& path, const EngineImage& test_image,
                   const EngineImage& reference_image, const Tolerance& tolerance,
                   std::string* error) {
  try {
    detail::check_inputs(test_image, reference_image, tolerance);
    ComparedImage test, reference;
    detail::prepare(test_image, "test", &test);
    detail::prepare(reference_image, "reference", &reference);
    return write_rgb(path, test.width, test.height,
                     heatmap_pixels(test, reference, tolerance.channels), error);
  } catch (const std::invalid_argument& e) {
    set_error(error, "cannot write '" + path + "': " + e.what());
    return false;
  }
}

bool write_side_by_side(const std::string& path, const EngineImage& test_image,
                        const EngineImage& reference_image, const Tolerance& tolerance,
                        std::string* error) {
  try {
    detail::check_inputs(test_image, reference_image, tolerance);
    ComparedImage test, reference;
    detail::prepare(test_image, "test", &test);
    detail::prepare(reference_image, "reference", &reference);
    const int w = test.width, h = test.height;
    const std::vector<uint8_t> heat = heatmap_pixels(test, reference, tolerance.channels);
    std::vector<uint8_t> rgb(size_t(w) * 3 * size_t(h) * 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const size_t p = size_t(y) * size_t(w) + size_t(x);
        uint8_t* row = &rgb[size_t(y) * size_t(w) * 9];
        std::copy_n(&test.rgba8[p * 4], 3, row + size_t(x) * 3);
        std::copy_n(&reference.rgba8[p * 4], 3, row + size_t(w + x) * 3);
        std::copy_n(&heat[p * 3], 3, row + size_t(2 * w + x) * 3);
      }
    return write_rgb(path, 3 * w, h, rgb, error);
  } catch (const std::invalid_argument& e) {
    set_error(error, "cannot write '" + path + "': " + e.what());
    return false;
  }
}

bool write_rgb_image(const std::string& path, int width, int height, const std::vector<uint8_t>& bottom_up,
                     std::string* error) {
  return write_rgb(path, width, height, bottom_up, error);
}

}  // namespace fragcheck::compare
