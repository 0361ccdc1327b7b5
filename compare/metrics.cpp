// The numbers every engine's report carries against a reference image (metrics.h).
#include "compare/metrics.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "compare/compared_image.h"

namespace fragcheck::compare {

namespace {

using detail::ComparedImage;

constexpr double kInf = std::numeric_limits<double>::infinity();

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

PixelValues pixel_values(const ComparedImage& test, const ComparedImage& reference, int x, int y) {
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
  detail::check_inputs(test_image, reference_image, tolerance);
  ComparedImage test, reference;
  detail::prepare(test_image, "test", &test);
  detail::prepare(reference_image, "reference", &reference);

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
      const int steps = detail::pixel_steps(test, reference, p, channels);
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
  std::string s = detail::size_text(r.width, r.height) + ": ";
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

}  // namespace fragcheck::compare
