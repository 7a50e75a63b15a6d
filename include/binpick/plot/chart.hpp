// Bar charts of results, drawn by PLplot (Debian's libplplot, in-process:
// its cairo driver into memory for PNG, its SVG driver for SVG). Depends on
// nothing else of binpick's: what to draw comes in a Chart.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace binpick::plot {

/// One value per group; NaN where the series has none. `ci_half`, when not
/// empty, holds a 95 % CI half-width per group (NaN or 0: no bar).
struct Series {
  std::string name;
  std::vector<double> values;
  std::vector<double> ci_half;
};

enum class Layout {
  kGrouped,  ///< the bar series side by side in each group
  kStacked,  ///< the bar series stacked into one bar per group
};

struct Chart {
  std::string title;
  std::string y_label;
  std::string note;                 ///< one line under the plot (what the bars are), may be empty
  std::vector<std::string> groups;  ///< the x axis' categories
  std::vector<Series> bars;
  /// Drawn as a black tick across each group (one style per series, in the
  /// legend): reference values such as the paper's.
  std::vector<Series> references;
  Layout layout = Layout::kGrouped;
  double y_min = 0.0;
  double y_max = std::numeric_limits<double>::quiet_NaN();  ///< NaN: from the data, with headroom
  /// Throws std::invalid_argument naming what is wrong: no group, a series of
  /// another length, a CI on a stacked chart, a negative stacked value, an
  /// infinite value, y_max not above y_min.
  void validate() const;
};

/// The chart as an 8-bit BGR image, `width` x `height` px (200..4000).
/// Same chart, same pixels. Throws std::runtime_error naming the package
/// where PLplot's cairo driver is missing (PLplot itself would end the
/// process), std::invalid_argument for a chart that fails validate().
cv::Mat3b render_image(const Chart& chart, int width = 1100, int height = 620);
/// The chart as SVG text. Same chart, same bytes. Throws as render_image
/// (for PLplot's svg driver).
std::string render_svg(const Chart& chart);

}  // namespace binpick::plot
