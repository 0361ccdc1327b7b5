#include "compare/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fragcheck::compare {

namespace {

constexpr double kWidth = 800, kHeight = 500;
// Wide left and bottom margins leave room for tick labels and the rotated axis title.
constexpr double kLeft = 90, kRight = 40, kTop = 50, kBottom = 70;
constexpr double kPlotWidth = kWidth - kLeft - kRight, kPlotHeight = kHeight - kTop - kBottom;

// The epsilon keeps exact powers of ten, whose log10 may come out a hair off, on their own
// decade instead of widening the axis by one.
double floor_log10(double v) { return std::floor(std::log10(v) + 1e-9); }
double ceil_log10(double v) { return std::ceil(std::log10(v) - 1e-9); }

/// 1, 2 or 5 times a power of ten, giving about `target` intervals over `range`.
double nice_step(double range, int target) {
  const double raw = range / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * magnitude;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string coord(double v) { return format("%.1f", v); }

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 forbids most control characters even as references, so they cannot be kept.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n' && ch != '\r')
          out += '?';
        else
          out += ch;
    }
  }
  return out;
}

/// Where `v` falls along the axis, 0 = low end, 1 = high end.
double axis_fraction(const PlotAxis& axis, double v) {
  if (!std::isfinite(v)) return 1.0;
  double f;
  if (axis.log)
    f = v <= 0 ? 0.0
               : (std::log10(v) - std::log10(axis.low)) /
                     (std::log10(axis.high) - std::log10(axis.low));
  else
    f = (v - axis.low) / (axis.high - axis.low);
  return std::clamp(f, 0.0, 1.0);
}

struct Tick {
  double fraction;
  std::string label;
  bool stands_for_no_value;  // the 0 floor or the inf ceiling: dashed, to set it apart
};

std::string power_of_ten_label(int exponent) {
  if (exponent >= -3 && exponent <= 4) return format("%g", std::pow(10.0, exponent));
  return "1e" + std::to_string(exponent);
}

std::vector<Tick> axis_ticks(const PlotAxis& axis) {
  std::vector<Tick> ticks;
  if (axis.log) {
    const int low = int(std::lround(std::log10(axis.low)));
    const int high = int(std::lround(std::log10(axis.high))) - (axis.infinity_ceiling ? 1 : 0);
    // Past about eight decades every label would collide with the next.
    const int stride = std::max(1, (high - low + 7) / 8);
    for (int k = low; k <= high; k += stride) {
      const bool zero = axis.zero_floor && k == low;
      ticks.push_back(
          {axis_fraction(axis, std::pow(10.0, k)), zero ? "0" : power_of_ten_label(k), zero});
    }
    ticks.front().fraction = 0.0;  // the floor line exactly, whatever pow rounded to
  } else {
    const double high = axis.infinity_ceiling ? axis.high - axis.step : axis.high;
    for (int i = 0;; ++i) {
      double v = axis.low + i * axis.step;
      if (v > high + axis.step * 1e-9) break;
      if (std::fabs(v) < axis.step * 1e-9) v = 0;  // not "-1.2e-17" where the axis crosses zero
      ticks.push_back({axis_fraction(axis, v), format("%g", v), false});
    }
  }
  if (axis.infinity_ceiling) ticks.push_back({1.0, "inf", true});
  return ticks;
}

std::string value_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format("%g", v);
}

}  // namespace

PlotAxis choose_plot_axis(const std::vector<double>& values) {
  double min_positive = std::numeric_limits<double>::infinity(), max_positive = 0;
  double min_finite = 0, max_finite = 0;  // starting at 0 puts 0 on every linear axis
  bool has_non_positive = false, has_non_finite = false;
  for (double v : values) {
    if (!std::isfinite(v)) {
      has_non_finite = true;
      continue;
    }
    if (v > 0) {
      min_positive = std::min(min_positive, v);
      max_positive = std::max(max_positive, v);
    } else {
      has_non_positive = true;
    }
    min_finite = std::min(min_finite, v);
    max_finite = std::max(max_finite, v);
  }
  PlotAxis axis;
  axis.infinity_ceiling = has_non_finite;
  if (max_positive > 0 && max_positive / min_positive > 10) {
    axis.log = true;
    double low = floor_log10(min_positive);
    double high = ceil_log10(max_positive);
    if (has_non_positive) {
      axis.zero_floor = true;
      low -= 1;
    }
    if (has_non_finite) high += 1;
    axis.low = std::pow(10.0, low);
    axis.high = std::pow(10.0, high);
    return axis;
  }
  if (max_finite <= min_finite) max_finite = min_finite + 1;  // all zero, or no finite data
  axis.step = nice_step(max_finite - min_finite, 5);
  axis.low = std::floor(min_finite / axis.step) * axis.step;
  axis.high = std::ceil(max_finite / axis.step) * axis.step + (has_non_finite ? axis.step : 0.0);
  return axis;
}

std::string error_time_svg(const std::vector<PlotPoint>& points, const std::string& title,
                           const std::string& x_label, const std::string& y_label) {
  std::vector<double> times, errors;
  for (const PlotPoint& p : points) {
    times.push_back(p.time_ms);
    errors.push_back(p.error);
  }
  const PlotAxis x_axis = choose_plot_axis(times), y_axis = choose_plot_axis(errors);
  auto screen_x = [&](double v) { return kLeft + axis_fraction(x_axis, v) * kPlotWidth; };
  auto screen_y = [&](double v) { return kTop + (1.0 - axis_fraction(y_axis, v)) * kPlotHeight; };

  std::string svg;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + coord(kWidth) + "\" height=\"" +
         coord(kHeight) + "\" viewBox=\"0 0 " + coord(kWidth) + " " + coord(kHeight) +
         "\" font-family=\"sans-serif\" font-size=\"12\" data-x-scale=\"" +
         (x_axis.log ? "log" : "linear") + "\" data-y-scale=\"" + (y_axis.log ? "log" : "linear") +
         "\">\n";
  svg += "<title>" + xml_escape(title) + "</title>\n";
  svg += "<rect x=\"0\" y=\"0\" width=\"" + coord(kWidth) + "\" height=\"" + coord(kHeight) +
         "\" fill=\"white\"/>\n";
  svg += "<text x=\"" + coord(kWidth / 2) + "\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">" +
         xml_escape(title) + "</text>\n";

  for (const Tick& t : axis_ticks(x_axis)) {
    const double x = kLeft + t.fraction * kPlotWidth;
    svg += "<line x1=\"" + coord(x) + "\" y1=\"" + coord(kTop) + "\" x2=\"" + coord(x) +
           "\" y2=\"" + coord(kTop + kPlotHeight) + "\" stroke=\"#dddddd\"" +
           (t.stands_for_no_value ? " stroke-dasharray=\"4 3\"" : "") + "/>\n";
    svg += "<text x=\"" + coord(x) + "\" y=\"" + coord(kTop + kPlotHeight + 18) +
           "\" text-anchor=\"middle\">" + xml_escape(t.label) + "</text>\n";
  }
  for (const Tick& t : axis_ticks(y_axis)) {
    const double y = kTop + (1.0 - t.fraction) * kPlotHeight;
    svg += "<line x1=\"" + coord(kLeft) + "\" y1=\"" + coord(y) + "\" x2=\"" +
           coord(kLeft + kPlotWidth) + "\" y2=\"" + coord(y) + "\" stroke=\"#dddddd\"" +
           (t.stands_for_no_value ? " stroke-dasharray=\"4 3\"" : "") + "/>\n";
    svg += "<text x=\"" + coord(kLeft - 8) + "\" y=\"" + coord(y + 4) + "\" text-anchor=\"end\">" +
           xml_escape(t.label) + "</text>\n";
  }
  svg += "<rect x=\"" + coord(kLeft) + "\" y=\"" + coord(kTop) + "\" width=\"" + coord(kPlotWidth) +
         "\" height=\"" + coord(kPlotHeight) + "\" fill=\"none\" stroke=\"black\"/>\n";
  svg += "<text x=\"" + coord(kLeft + kPlotWidth / 2) + "\" y=\"" + coord(kHeight - 20) +
         "\" text-anchor=\"middle\">" + xml_escape(x_label) + (x_axis.log ? " (log)" : "") +
         "</text>\n";
  const double y_label_x = 24, y_label_y = kTop + kPlotHeight / 2;
  svg += "<text x=\"" + coord(y_label_x) + "\" y=\"" + coord(y_label_y) +
         "\" text-anchor=\"middle\" transform=\"rotate(-90 " + coord(y_label_x) + " " +
         coord(y_label_y) + ")\">" + xml_escape(y_label) + (y_axis.log ? " (log)" : "") +
         "</text>\n";

  if (points.empty())
    svg += "<text x=\"" + coord(kLeft + kPlotWidth / 2) + "\" y=\"" +
           coord(kTop + kPlotHeight / 2) +
           "\" text-anchor=\"middle\" fill=\"#888888\">no data</text>\n";
  for (const PlotPoint& p : points) {
    const double x = screen_x(p.time_ms), y = screen_y(p.error);
    const bool finite = std::isfinite(p.time_ms) && std::isfinite(p.error);
    std::string label = p.label;
    if (!std::isfinite(p.time_ms)) label += " (time " + value_text(p.time_ms) + ")";
    if (!std::isfinite(p.error)) label += " (error " + value_text(p.error) + ")";
    svg += "<circle cx=\"" + coord(x) + "\" cy=\"" + coord(y) + "\" r=\"4\" fill=\"" +
           (finite ? "#1f77b4" : "#d62728") + "\"><title>" + xml_escape(label) + ": " +
           value_text(p.time_ms) + " ms, error " + value_text(p.error) + "</title></circle>\n";
    // Labels near the right edge grow leftwards so they stay inside the picture.
    const bool right_side = x > kLeft + kPlotWidth * 0.75;
    svg += "<text x=\"" + coord(right_side ? x - 7 : x + 7) + "\" y=\"" + coord(y - 7) +
           "\" text-anchor=\"" + (right_side ? "end" : "start") + "\" font-size=\"11\">" +
           xml_escape(label) + "</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}


}  // namespace fragcheck::compare
