#include "harness/compare.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "interp/framebuffer.h"

namespace fragcheck::harness {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string size_text(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

/// One image as the comparison reads it. Engines may hand over floats, 8-bit values or both;
/// whatever is missing is derived once here so the per-pixel loop never has to ask.
struct PreparedImage {
  int width = 0, height = 0;
  std::vector<float> derived_rgba;
  std::vector<uint8_t> derived_rgba8;
  const float* rgba = nullptr;
  const uint8_t* rgba8 = nullptr;
  const uint8_t* covered = nullptr;

  PreparedImage() = default;
  // The pointers may point into this object's own vectors, so a copy would dangle.
  PreparedImage(const PreparedImage&) = delete;
  PreparedImage& operator=(const PreparedImage&) = delete;

  bool is_covered(size_t pixel) const { return covered == nullptr || covered[pixel] != 0; }
};

void prepare(const EngineImage& image, const char* which, PreparedImage* out) {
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

/// The value a UNORM framebuffer would hold before quantizing, so that PSNR describes what can
/// be seen. NaN goes to 0 like interp::to_unorm8.
double stored_value(float v) {
  if (!(v > 0.0f)) return 0.0;
  return v >= 1.0f ? 1.0 : double(v);
}

/// |a - b| that is 0 for equal infinities instead of NaN.
double abs_error(float a, float b) { return a == b ? 0.0 : std::fabs(double(a) - double(b)); }

double relative_error(float test, float reference, double abs) {
  if (abs == 0.0) return 0.0;
  if (std::isinf(reference)) return kInf;  // inf/inf would read NaN for a finite test value
  return abs / std::fabs(double(reference));
}

int pixel_steps(const PreparedImage& test, const PreparedImage& reference, size_t pixel,
                int channels) {
  int steps = 0;
  for (int c = 0; c < channels; ++c)
    steps = std::max(
        steps, std::abs(int(test.rgba8[pixel * 4 + c]) - int(reference.rgba8[pixel * 4 + c])));
  return steps;
}

bool pixel_has_nan(const PreparedImage& test, const PreparedImage& reference, size_t pixel,
                   int channels) {
  for (int c = 0; c < channels; ++c)
    if (std::isnan(test.rgba[pixel * 4 + c]) || std::isnan(reference.rgba[pixel * 4 + c]))
      return true;
  return false;
}

PixelValues pixel_values(const PreparedImage& test, const PreparedImage& reference, int x, int y) {
  PixelValues v;
  v.x = x;
  v.y = y;
  const size_t base = (size_t(y) * size_t(test.width) + size_t(x)) * 4;
  for (int c = 0; c < 4; ++c) {
    v.test[c] = test.rgba[base + c];
    v.reference[c] = reference.rgba[base + c];
    v.test8[c] = test.rgba8[base + c];
    v.reference8[c] = reference.rgba8[base + c];
  }
  return v;
}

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
std::vector<uint8_t> heatmap_pixels(const PreparedImage& test, const PreparedImage& reference,
                                    int channels) {
  const size_t pixels = size_t(test.width) * size_t(test.height);
  std::vector<uint8_t> rgb(pixels * 3);
  for (size_t p = 0; p < pixels; ++p) {
    const bool in_test = test.is_covered(p), in_reference = reference.is_covered(p);
    Rgb colour;
    if (in_test && in_reference)
      colour = pixel_has_nan(test, reference, p, channels)
                   ? kNan
                   : step_colour(pixel_steps(test, reference, p, channels));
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
              "cannot write '" + path + "': the image is empty (" + size_text(width, height) + ")");
    return false;
  }
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    set_error(error, "cannot write '" + path + "': " + OIIO::geterror());
    return false;
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec)) {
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
  return ok;
}

nlohmann::json json_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

nlohmann::json to_json(const PixelValues& v) {
  nlohmann::json test = nlohmann::json::array(), reference = nlohmann::json::array();
  for (int c = 0; c < 4; ++c) {
    test.push_back(json_number(v.test[c]));
    reference.push_back(json_number(v.reference[c]));
  }
  return {{"x", v.x},         {"y", v.y},
          {"test", test},     {"reference", reference},
          {"test8", v.test8}, {"reference8", v.reference8}};
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string float_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format("%.6g", v);
}

std::string steps_text(int steps) {
  return std::to_string(steps) + (steps == 1 ? " step" : " steps");
}

std::string pixel_text(const std::array<float, 4>& v, const std::array<uint8_t, 4>& v8) {
  std::string s = "(";
  for (int c = 0; c < 4; ++c)
    s += (c ? ", " : "") + (std::isfinite(v[c]) ? format("%.9g", v[c]) : float_text(v[c]));
  s += " = ";
  for (int c = 0; c < 4; ++c) s += (c ? "," : "") + std::to_string(v8[c]);
  return s + ")";
}

}  // namespace

uint64_t ulp_distance(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::numeric_limits<uint64_t>::max();
  // Sign-magnitude bits onto a line where integer order is float order; both zeros land on 0.
  auto ordered = [](float f) {
    const uint32_t bits = std::bit_cast<uint32_t>(f);
    const int64_t magnitude = int64_t(bits & 0x7fffffffu);
    return (bits & 0x80000000u) ? -magnitude : magnitude;
  };
  const int64_t d = ordered(a) - ordered(b);
  return uint64_t(d < 0 ? -d : d);
}

CompareReport compare_images(const EngineImage& test_image, const EngineImage& reference_image,
                             const Tolerance& tolerance) {
  check_inputs(test_image, reference_image, tolerance);
  PreparedImage test, reference;
  prepare(test_image, "test", &test);
  prepare(reference_image, "reference", &reference);

  CompareReport report;
  report.width = test.width;
  report.height = test.height;
  report.tolerance = tolerance;
  report.test_exact_double = test_image.exact_double;
  report.reference_exact_double = reference_image.exact_double;

  const int channels = tolerance.channels;
  const bool use_abs = tolerance.abs >= 0;
  double sum_abs = 0, sum_squared = 0, sum_squared_stored = 0;
  uint64_t finite_channels = 0;
  double worst_abs = -1;
  int worst_steps = -1;

  for (int y = 0; y < test.height; ++y)
    for (int x = 0; x < test.width; ++x) {
      const size_t p = size_t(y) * size_t(test.width) + size_t(x);
      const bool in_test = test.is_covered(p), in_reference = reference.is_covered(p);
      if (!in_test || !in_reference) {
        if (in_test) ++report.only_test;
        if (in_reference) ++report.only_reference;
        continue;
      }
      ++report.compared;
      bool over = false;
      double pixel_abs = 0;
      for (int c = 0; c < channels; ++c) {
        const float a = test.rgba[p * 4 + c], b = reference.rgba[p * 4 + c];
        const double stored_diff = stored_value(a) - stored_value(b);
        sum_squared_stored += stored_diff * stored_diff;
        report.max_ulp = std::max(report.max_ulp, ulp_distance(a, b));
        if (std::isnan(a) || std::isnan(b)) {
          ++report.nan_channels;
          over = true;
          pixel_abs = kInf;
          report.channel_max_abs[c] = kInf;
          continue;
        }
        const double e = abs_error(a, b);
        ++finite_channels;
        sum_abs += e;
        sum_squared += e * e;
        pixel_abs = std::max(pixel_abs, e);
        report.channel_max_abs[c] = std::max(report.channel_max_abs[c], e);
        if (b != 0.0f) report.max_rel = std::max(report.max_rel, relative_error(a, b, e));
        if (use_abs && e > tolerance.abs) over = true;
      }
      const int steps = pixel_steps(test, reference, p, channels);
      if (steps > tolerance.rgba8_steps) over = true;
      if (over) ++report.over_tolerance;
      ++report.steps_histogram[size_t(std::min(steps, 3))];
      report.max_rgba8_steps = std::max(report.max_rgba8_steps, steps);
      report.max_abs = std::max(report.max_abs, pixel_abs);
      // Strictly greater, so ties keep the first pixel in storage order.
      if (pixel_abs > worst_abs) {
        worst_abs = pixel_abs;
        report.worst = pixel_values(test, reference, x, y);
      }
      if (steps > worst_steps) {
        worst_steps = steps;
        report.worst_steps = pixel_values(test, reference, x, y);
      }
      report.has_worst = true;
    }

  if (finite_channels > 0) {
    report.mean_abs = sum_abs / double(finite_channels);
    report.rmse = std::sqrt(sum_squared / double(finite_channels));
  }
  if (report.compared > 0) {
    report.fraction_over = double(report.over_tolerance) / double(report.compared);
    const double mse_stored = sum_squared_stored / (double(report.compared) * channels);
    report.psnr = mse_stored > 0 ? 10.0 * std::log10(1.0 / mse_stored) : kInf;
  }
  return report;
}

nlohmann::json to_json(const CompareReport& r) {
  nlohmann::json channel_max = nlohmann::json::array();
  for (double v : r.channel_max_abs) channel_max.push_back(json_number(v));
  nlohmann::json j = {
      {"width", r.width},
      {"height", r.height},
      {"tolerance",
       {{"rgba8_steps", r.tolerance.rgba8_steps},
        {"abs", r.tolerance.abs >= 0 ? json_number(r.tolerance.abs) : nlohmann::json(nullptr)},
        {"channels", r.tolerance.channels}}},
      {"test_exact_double", r.test_exact_double},
      {"reference_exact_double", r.reference_exact_double},
      {"compared", r.compared},
      {"only_test", r.only_test},
      {"only_reference", r.only_reference},
      {"max_abs", json_number(r.max_abs)},
      {"mean_abs", json_number(r.mean_abs)},
      {"rmse", json_number(r.rmse)},
      {"psnr", json_number(r.psnr)},
      {"max_rel", json_number(r.max_rel)},
      {"channel_max_abs", channel_max},
      {"max_rgba8_steps", r.max_rgba8_steps},
      {"max_ulp", r.max_ulp},
      {"nan_channels", r.nan_channels},
      {"over_tolerance", r.over_tolerance},
      {"fraction_over", json_number(r.fraction_over)},
      {"steps_histogram", r.steps_histogram},
  };
  j["worst"] = r.has_worst ? to_json(r.worst) : nlohmann::json(nullptr);
  j["worst_steps"] = r.has_worst ? to_json(r.worst_steps) : nlohmann::json(nullptr);
  return j;
}

std::string summary_line(const CompareReport& r) {
  std::string s = size_text(r.width, r.height) + ": ";
  if (r.compared == 0) {
    s += "no pixel covered in both images";
  } else {
    s += std::to_string(r.compared) + " compared, " + std::to_string(r.over_tolerance) +
         " over tolerance (" + format("%.3g", 100.0 * r.fraction_over) + "%, ±" +
         steps_text(r.tolerance.rgba8_steps) +
         (r.tolerance.abs >= 0 ? ", abs " + float_text(r.tolerance.abs) : "") +
         (r.tolerance.channels == 4 ? ""
                                    : ", " + std::to_string(r.tolerance.channels) + " channels") +
         "), max " + steps_text(r.max_rgba8_steps) + ", max abs " + float_text(r.max_abs) +
         ", mean abs " + float_text(r.mean_abs) + ", RMSE " + float_text(r.rmse) + ", PSNR " +
         (std::isinf(r.psnr) ? "inf" : format("%.2f", r.psnr)) + " dB, max ULP " +
         (r.max_ulp == std::numeric_limits<uint64_t>::max() ? "max" : std::to_string(r.max_ulp));
    if (r.nan_channels) s += ", " + std::to_string(r.nan_channels) + " NaN channels";
    if (r.has_worst && r.max_abs > 0)
      s += "; worst at (" + std::to_string(r.worst.x) + ", " + std::to_string(r.worst.y) +
           " from bottom) test " + pixel_text(r.worst.test, r.worst.test8) + " reference " +
           pixel_text(r.worst.reference, r.worst.reference8);
  }
  if (r.only_test || r.only_reference)
    s += "; " + std::to_string(r.only_test + r.only_reference) + " edge pixels (" +
         std::to_string(r.only_test) + " test only, " + std::to_string(r.only_reference) +
         " reference only)";
  return s;
}

bool write_heatmap(const std::string& path, const EngineImage& test_image,
                   const EngineImage& reference_image, const Tolerance& tolerance,
                   std::string* error) {
  try {
    check_inputs(test_image, reference_image, tolerance);
    PreparedImage test, reference;
    prepare(test_image, "test", &test);
    prepare(reference_image, "reference", &reference);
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
    check_inputs(test_image, reference_image, tolerance);
    PreparedImage test, reference;
    prepare(test_image, "test", &test);
    prepare(reference_image, "reference", &reference);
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

}  // namespace fragcheck::harness
