// The error-against-time SVG: well-formed, every label escaped, one dot per point, and the
// per-axis choice between linear and log scales.
#include "base/text_file.h"
#include "compare/plot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace fragcheck {
namespace {

using compare::choose_plot_axis;
using compare::error_time_svg;
using compare::PlotAxis;
using compare::PlotPoint;

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
    ++n;
  return n;
}

/// Enough of an XML check for generated text: tags nest and close, and every '&' starts one of
/// the five predefined entities. Returns the first problem, or "" when there is none.
std::string xml_problem(const std::string& xml) {
  std::vector<std::string> open;
  for (size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] == '&') {
      bool known = false;
      for (const char* entity : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
        known = known || xml.compare(i, std::string(entity).size(), entity) == 0;
      if (!known) return "bare '&' at " + std::to_string(i);
      continue;
    }
    if (xml[i] != '<') continue;
    const size_t end = xml.find('>', i);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(i);
    std::string tag = xml.substr(i + 1, end - i - 1);
    if (tag.find('<') != std::string::npos) return "'<' inside a tag at " + std::to_string(i);
    i = end;
    if (!tag.empty() && tag.back() == '/') continue;
    const bool closing = !tag.empty() && tag[0] == '/';
    const std::string name =
        tag.substr(closing ? 1 : 0, tag.find_first_of(" \t\n/", 1) - (closing ? 1 : 0));
    if (!closing) {
      open.push_back(name);
    } else if (open.empty() || open.back() != name) {
      return "</" + name + "> closes " +
             (open.empty() ? std::string("nothing") : "<" + open.back() + ">");
    } else {
      open.pop_back();
    }
  }
  return open.empty() ? "" : "<" + open.back() + "> never closed";
}

TEST(PlotTest, SvgHasOneEscapedLabelledDotPerPoint) {
  std::vector<PlotPoint> points = {{"interp <fast>", 12.0, 0.004},
                                   {"oracle & friends", 250.0, 0.0},
                                   {"gpu \"mesa\" 'llvmpipe'", 3.5, 0.02}};
  const std::string svg =
      error_time_svg(points, "Error vs time: a<b", "time [ms]", "max abs error");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "<circle"), 3u);
  EXPECT_NE(svg.find("interp &lt;fast&gt;"), std::string::npos);
  EXPECT_NE(svg.find("oracle &amp; friends"), std::string::npos);
  EXPECT_NE(svg.find("gpu &quot;mesa&quot; &apos;llvmpipe&apos;"), std::string::npos);
  EXPECT_NE(svg.find("Error vs time: a&lt;b"), std::string::npos);
  EXPECT_NE(svg.find("time [ms]"), std::string::npos);
  EXPECT_EQ(svg.find("<fast>"), std::string::npos);
  // Self-contained: nothing fetched.
  EXPECT_EQ(svg.find("href"), std::string::npos);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("@import"), std::string::npos);
}

TEST(PlotTest, ControlCharactersInLabelsDoNotBreakTheXml) {
  const std::string svg = error_time_svg({{std::string("bell\x07", 5), 1.0, 0.5}}, "t", "x", "y");
  EXPECT_EQ(svg.find('\x07'), std::string::npos);
  EXPECT_NE(svg.find("bell?"), std::string::npos);
  EXPECT_EQ(xml_problem(svg), "");
}

TEST(PlotTest, LogAxisOnlyWhenDataSpansMoreThanADecade) {
  PlotAxis narrow = choose_plot_axis({2.0, 5.0, 9.0});
  EXPECT_FALSE(narrow.log);
  EXPECT_EQ(narrow.low, 0.0);  // linear axes include 0
  EXPECT_GE(narrow.high, 9.0);

  EXPECT_FALSE(choose_plot_axis({1.0, 10.0}).log);  // exactly one decade is not more than one

  PlotAxis wide = choose_plot_axis({1.0, 100.0});
  EXPECT_TRUE(wide.log);
  EXPECT_DOUBLE_EQ(wide.low, 1.0);
  EXPECT_DOUBLE_EQ(wide.high, 100.0);
  EXPECT_FALSE(wide.zero_floor);

  PlotAxis decades = choose_plot_axis({0.003, 0.5, 20.0});
  EXPECT_TRUE(decades.log);
  EXPECT_DOUBLE_EQ(decades.low, 1e-3);
  EXPECT_DOUBLE_EQ(decades.high, 100.0);

  // Exact powers of ten stay on their own decade.
  PlotAxis powers = choose_plot_axis({1e-3, 1e3});
  EXPECT_DOUBLE_EQ(powers.low, 1e-3);
  EXPECT_DOUBLE_EQ(powers.high, 1e3);
}

TEST(PlotTest, ZeroOnALogAxisSitsOneDecadeBelowTheSmallestValue) {
  PlotAxis axis = choose_plot_axis({0.0, 2e-4, 0.5});
  EXPECT_TRUE(axis.log);
  EXPECT_TRUE(axis.zero_floor);
  EXPECT_DOUBLE_EQ(axis.low, 1e-5);
  EXPECT_DOUBLE_EQ(axis.high, 1.0);

  // Zeros do not make a narrow span logarithmic.
  PlotAxis linear = choose_plot_axis({0.0, 0.5, 0.6});
  EXPECT_FALSE(linear.log);
  EXPECT_FALSE(linear.zero_floor);
  EXPECT_EQ(linear.low, 0.0);

  // Drawn: the zero-error dot on the bottom edge of the plot area, a tick there reading "0".
  const std::string svg = error_time_svg(
      {{"exact", 100.0, 0.0}, {"a", 10.0, 2e-4}, {"b", 1.0, 0.5}}, "t", "time", "error");
  EXPECT_NE(svg.find("data-y-scale=\"log\""), std::string::npos);
  EXPECT_NE(svg.find("data-x-scale=\"log\""), std::string::npos);
  EXPECT_NE(svg.find(">0</text>"), std::string::npos);
  EXPECT_NE(svg.find("cy=\"430.0\""), std::string::npos);  // top margin 50 + plot height 380
  EXPECT_EQ(svg.find(">1e-5</text>"), std::string::npos)
      << "the floor decade's own label gives way to 0";
  EXPECT_NE(svg.find(">1e-4</text>"), std::string::npos);
  EXPECT_NE(svg.find(">0.001</text>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);  // the 0 line is drawn apart
  EXPECT_EQ(xml_problem(svg), "");
}

TEST(PlotTest, LinearAxesGetTickLabels) {
  const std::string svg = error_time_svg({{"a", 2.0, 0.1}, {"b", 4.0, 0.3}}, "t", "time", "error");
  EXPECT_NE(svg.find("data-x-scale=\"linear\""), std::string::npos);
  EXPECT_NE(svg.find("data-y-scale=\"linear\""), std::string::npos);
  EXPECT_NE(svg.find(">0</text>"), std::string::npos);
  EXPECT_NE(svg.find(">4</text>"), std::string::npos);
  EXPECT_NE(svg.find(">0.3</text>"), std::string::npos);
}

TEST(PlotTest, NonFiniteValuesArePinnedAndNamed) {
  const double inf = std::numeric_limits<double>::infinity(),
               nan = std::numeric_limits<double>::quiet_NaN();
  PlotAxis axis = choose_plot_axis({inf, nan, 1.0, 2.0});
  EXPECT_FALSE(axis.log);
  EXPECT_TRUE(axis.infinity_ceiling);
  EXPECT_GT(axis.high, 2.0 + axis.step * 0.5)
      << "one step of headroom above the data for the inf line";
  PlotAxis log_axis = choose_plot_axis({inf, 0.001, 0.5});
  EXPECT_TRUE(log_axis.log);
  EXPECT_DOUBLE_EQ(log_axis.high, 10.0);  // a decade above 1
  EXPECT_FALSE(choose_plot_axis({1.0, 2.0}).infinity_ceiling);

  const std::string svg = error_time_svg(
      {{"nan engine", 5.0, inf}, {"ok", 1.0, 0.01}, {"odd", nan, 0.02}}, "t", "x", "y");
  EXPECT_EQ(count(svg, "<circle"), 3u);
  EXPECT_NE(svg.find("nan engine (error inf)"), std::string::npos);
  EXPECT_NE(svg.find("odd (time nan)"), std::string::npos);
  EXPECT_NE(svg.find("cy=\"50.0\""), std::string::npos);  // on the inf line, the top edge
  EXPECT_NE(svg.find(">inf</text>"), std::string::npos);
  EXPECT_EQ(xml_problem(svg), "");
}

TEST(PlotTest, EmptyPlotIsStillAValidSvg) {
  const std::string svg = error_time_svg({}, "nothing ran", "time", "error");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(count(svg, "<circle"), 0u);
  EXPECT_NE(svg.find("no data"), std::string::npos);
  EXPECT_EQ(xml_problem(svg), "");
}

TEST(PlotTest, WriteTextFileReplacesContentOrReportsFailure) {
  const std::string path =
      (std::filesystem::path(::testing::TempDir()) / "fragcheck_plot_test.svg").string();
  std::string error;
  ASSERT_TRUE(fragcheck::write_text_file(path, "first, longer content", &error)) << error;
  ASSERT_TRUE(fragcheck::write_text_file(path, "<svg/>", &error)) << error;
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "<svg/>");
  std::filesystem::remove(path);

  EXPECT_FALSE(fragcheck::write_text_file("/nonexistent-dir/x/plot.svg", "x", &error));
  EXPECT_NE(error.find("/nonexistent-dir/x/plot.svg"), std::string::npos) << error;
}

}  // namespace
}  // namespace fragcheck
