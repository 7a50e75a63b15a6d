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

/// A heat-map panel: one value per cell of a rows x columns grid (row 0 on
/// top), each cell coloured from white (0) to dark green (100) and labelled
/// with its value; NaN: no value (grey, "—").
struct Grid {
  std::string title;
  std::vector<std::string> columns;  ///< left to right
  std::vector<std::string> rows;     ///< top to bottom
  std::vector<std::vector<double>> values;  ///< [row][column], in [0, 100] or NaN
  /// Throws std::invalid_argument naming what is wrong: no row or column, a
  /// row of another length, a value outside [0, 100].
  void validate() const;
};

/// Grid panels side by side, `per_row` a row (the last row may be short),
/// under one title and over one note, as an 8-bit BGR image of `width` x
/// `height` px (200..4000). Same grids, same pixels. Throws as render_image.
cv::Mat3b render_grids_image(const std::vector<Grid>& panels, int per_row, const std::string& title,
                             const std::string& note, int width, int height);
/// The same as SVG text.
std::string render_grids_svg(const std::vector<Grid>& panels, int per_row, const std::string& title,
                             const std::string& note, int width, int height);

/// The chart as an 8-bit BGR image, `width` x `height` px (200..4000).
/// Same chart, same pixels. Throws std::runtime_error naming the package
/// where PLplot's cairo driver is missing (PLplot itself would end the
/// process), std::invalid_argument for a chart that fails validate().
cv::Mat3b render_image(const Chart& chart, int width = 1100, int height = 620);
/// The chart as SVG text. Same chart, same bytes. Throws as render_image
/// (for PLplot's svg driver).
std::string render_svg(const Chart& chart);

}  // namespace binpick::plot
