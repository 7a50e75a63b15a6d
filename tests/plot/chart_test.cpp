// binpick::plot: what it refuses, and that what it draws is where the numbers
// say (a bar's pixels in its colour), the same every time.
#include "binpick/plot/chart.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace binpick::plot {
namespace {

/// One group, one bar of `value` on a 0..100 axis.
Chart one_bar(double value) {
  Chart c;
  c.title = "one bar";
  c.y_label = "alpha [%]";
  c.groups = {"gdi"};
  c.bars = {{"binpick", {value}, {}}};
  c.y_max = 100.0;
  return c;
}

/// Rows of the image's centre column whose pixel is the first series' blue (31, 119, 180).
std::vector<int> blue_rows(const cv::Mat3b& image, int column) {
  std::vector<int> rows;
  for (int r = 0; r < image.rows; ++r) {
    const cv::Vec3b p = image(r, column);  // BGR
    if (std::abs(p[0] - 180) < 8 && std::abs(p[1] - 119) < 8 && std::abs(p[2] - 31) < 8) rows.push_back(r);
  }
  return rows;
}

TEST(Chart, ABarIsAsTallAsItsValue) {
  // The plot's box spans 0.90 - 0.15 of the height; its x centre is at (0.08 + 0.74) / 2 of the width.
  const int w = 1100, h = 620, column = static_cast<int>(0.41 * w);
  const std::vector<int> half = blue_rows(render_image(one_bar(50.0), w, h), column);
  const std::vector<int> quarter = blue_rows(render_image(one_bar(25.0), w, h), column);
  ASSERT_FALSE(half.empty());
  ASSERT_FALSE(quarter.empty());
  const double axis_px = (0.90 - 0.15) * h;
  EXPECT_NEAR(static_cast<double>(half.size()), 0.50 * axis_px, 4.0);
  EXPECT_NEAR(static_cast<double>(quarter.size()), 0.25 * axis_px, 4.0);
  // Both stand on the axis.
  EXPECT_NEAR(half.back(), quarter.back(), 1.0);
}

TEST(Chart, SameChartSamePixelsAndBytes) {
  Chart c = one_bar(40.0);
  c.groups = {"Clutter(Red)", "Clutter(Wood)"};
  c.bars = {{"gdi", {40.0, 45.0}, {5.0, std::nan("")}}, {"oracle", {90.0, std::nan("")}, {2.0, 0.0}}};
  c.references = {{"paper", {88.18, 87.0}, {}}};
  c.note = "whiskers: 95% CI";
  const cv::Mat3b a = render_image(c), b = render_image(c);
  ASSERT_EQ(a.size(), cv::Size(1100, 620));
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  const std::string svg = render_svg(c);
  EXPECT_EQ(svg, render_svg(c));
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(Chart, StackedBarsAddUp) {
  Chart c = one_bar(30.0);
  c.layout = Layout::kStacked;
  c.bars.push_back({"second", {20.0}, {}});
  const int w = 1100, h = 620, column = static_cast<int>(0.41 * w);
  const std::vector<int> first = blue_rows(render_image(c, w, h), column);
  EXPECT_NEAR(static_cast<double>(first.size()), 0.30 * (0.90 - 0.15) * h, 4.0);  // the first series at the bottom
}

TEST(Chart, BadChartsAreRefusedSayingWhat) {
  const auto refused = [](const Chart& c, const std::string& what) {
    try {
      (void)render_image(c);
      ADD_FAILURE() << "no exception; expected '" << what << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  Chart none = one_bar(1.0);
  none.groups.clear();
  refused(none, "no group");
  Chart short_series = one_bar(1.0);
  short_series.groups.push_back("two");
  refused(short_series, "has 1 values for 2 groups");
  Chart infinite = one_bar(INFINITY);
  refused(infinite, "infinite");
  Chart stacked_ci = one_bar(1.0);
  stacked_ci.layout = Layout::kStacked;
  stacked_ci.bars[0].ci_half = {1.0};
  refused(stacked_ci, "CI bars are drawn on grouped bars only");
  Chart negative = one_bar(-1.0);
  negative.layout = Layout::kStacked;
  refused(negative, "negative stacked value");
  Chart flat = one_bar(1.0);
  flat.y_max = 0.0;
  refused(flat, "y_max must be above y_min");
  EXPECT_THROW((void)render_image(one_bar(1.0), 100, 620), std::invalid_argument);
}


/// A 2 x 2 panel: 0 and 100 on top, none and 50 below.
Grid two_by_two() {
  Grid g;
  g.title = "planner";
  g.columns = {"a", "b"};
  g.rows = {"top", "bottom"};
  g.values = {{0.0, 100.0}, {std::nan(""), 50.0}};
  return g;
}

TEST(Grid, EachCellIsColouredByItsValue) {
  const int w = 400, h = 400;
  const cv::Mat3b image = render_grids_image({two_by_two()}, 1, "title", "note", w, h);
  // One panel: its cells span x 0.26-0.95 and y 0.228-0.799 of the page
  // (from the bottom); sampled in each cell's upper part, above its number.
  const auto at = [&](double x, double y) { return image(static_cast<int>((1.0 - y) * h), static_cast<int>(x * w)); };
  const cv::Vec3b zero = at(0.4325, 0.742), full = at(0.7775, 0.742), none = at(0.4325, 0.4565),
                  half = at(0.7775, 0.4565);
  EXPECT_EQ(zero, cv::Vec3b(255, 255, 255));
  // 100: dark green (0, 100, 28 RGB), BGR in the image.
  EXPECT_NEAR(full[2], 0, 3);
  EXPECT_NEAR(full[1], 100, 3);
  EXPECT_NEAR(full[0], 28, 3);
  EXPECT_EQ(none, cv::Vec3b(215, 215, 215));  // no value: the grid's grey
  // 50: halfway between white and the green.
  EXPECT_NEAR(half[2], 128, 4);
  EXPECT_NEAR(half[1], 177, 4);
  EXPECT_NEAR(half[0], 142, 4);
  // The same grids, the same pixels and bytes.
  EXPECT_EQ(cv::countNonZero(cv::Mat(image != render_grids_image({two_by_two()}, 1, "title", "note", w, h)).reshape(1)),
            0);
  EXPECT_EQ(render_grids_svg({two_by_two()}, 1, "title", "note", w, h),
            render_grids_svg({two_by_two()}, 1, "title", "note", w, h));
}

TEST(Grid, BadGridsAreRefusedSayingWhat) {
  Grid g = two_by_two();
  g.values[0][1] = 120.0;
  EXPECT_THROW(render_grids_image({g}, 1, "", "", 400, 400), std::invalid_argument);
  g = two_by_two();
  g.values.pop_back();
  try {
    render_grids_image({g}, 1, "", "", 400, 400);
    FAIL() << "a grid with a row of values missing was drawn";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grid 'planner': 1 rows of values for 2 rows"), std::string::npos) << e.what();
  }
  EXPECT_THROW(render_grids_image({}, 1, "", "", 400, 400), std::invalid_argument);
  EXPECT_THROW(render_grids_image({two_by_two()}, 0, "", "", 400, 400), std::invalid_argument);
  EXPECT_THROW(render_grids_image({two_by_two()}, 1, "", "", 100, 400), std::invalid_argument);
}

}  // namespace
}  // namespace binpick::plot
