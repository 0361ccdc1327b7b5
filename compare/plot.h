// An SVG scatter plot of each engine's error against its run time, for reports: which engines
// buy accuracy with time. Self-contained (no fonts, scripts or stylesheets fetched) so that it
// opens the same from a CI artifact, a mail or a browser tab.
#pragma once

#include <string>
#include <vector>

namespace fragcheck::compare {

struct PlotPoint {
  std::string label;   // shown next to the dot; any text, escaped on output
  double time_ms = 0;  // x
  double error = 0;    // y, e.g. max abs or RMSE
};

/// How one axis maps values, chosen from that axis's data alone.
struct PlotAxis {
  /// Logarithmic when the positive values span more than one decade (max / min > 10): errors
  /// and times of different engines often lie orders of magnitude apart, and a linear axis
  /// would squash all but the largest into one corner.
  bool log = false;
  double low = 0, high = 1;  // the drawn range; powers of ten on a log axis
  /// Log axis with values <= 0 (an exact result has zero error): they are drawn on the bottom
  /// decade's line, one decade below the smallest positive value, and that line's tick reads
  /// "0" instead of its power of ten. No real value can fall there, so it is unambiguous.
  bool zero_floor = false;
  /// Some values are not finite (a NaN in an image makes max_abs inf): the axis gains one more
  /// decade or tick step on top, whose line reads "inf", and they are drawn on it. Pinning them
  /// to the last real tick instead would make them look like that value.
  bool infinity_ceiling = false;
  double step = 0;  // linear axis: tick spacing (1, 2 or 5 times a power of ten)
};

/// Linear axes always include 0. Non-finite values (NaN, inf) take no part in choosing the
/// scale, only in adding the ceiling.
PlotAxis choose_plot_axis(const std::vector<double>& values);

/// The whole SVG document, starting with "<svg". One <circle> per point with its label beside
/// it; a point whose value is not finite sits on that axis's "inf" line and its label says
/// which value it had (inf, -inf or nan).
std::string error_time_svg(const std::vector<PlotPoint>& points, const std::string& title,
                           const std::string& x_label, const std::string& y_label);

}  // namespace fragcheck::compare
