#include "binpick/plot/chart.hpp"

#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <plplot/plplot.h>

namespace binpick::plot {
namespace {

// Colour map 0: 0 background, 1 ink, 2 grid, 3.. the bar series.
constexpr int kInk = 1;
constexpr int kGrid = 2;
constexpr int kFirstSeries = 3;
constexpr std::array<std::array<int, 3>, 10> kSeriesRgb = {{{31, 119, 180},
                                                           {255, 127, 14},
                                                           {44, 160, 44},
                                                           {214, 39, 40},
                                                           {148, 103, 189},
                                                           {140, 86, 75},
                                                           {227, 119, 194},
                                                           {127, 127, 127},
                                                           {188, 189, 34},
                                                           {23, 190, 207}}};

void set_colours() {
  plscmap0n(kFirstSeries + static_cast<int>(kSeriesRgb.size()));
  plscol0(0, 255, 255, 255);
  plscol0(kInk, 0, 0, 0);
  plscol0(kGrid, 215, 215, 215);
  for (std::size_t i = 0; i < kSeriesRgb.size(); ++i) {
    plscol0(kFirstSeries + static_cast<int>(i), kSeriesRgb[i][0], kSeriesRgb[i][1], kSeriesRgb[i][2]);
  }
}

int series_colour(std::size_t i) { return kFirstSeries + static_cast<int>(i % kSeriesRgb.size()); }

bool has(double v) { return std::isfinite(v); }
double ci_of(const Series& s, std::size_t g) { return s.ci_half.empty() || !has(s.ci_half[g]) ? 0.0 : s.ci_half[g]; }

double top_of(const Chart& c) {
  if (has(c.y_max)) return c.y_max;
  double top = c.y_min;
  for (std::size_t g = 0; g < c.groups.size(); ++g) {
    double stack = 0.0;
    for (const Series& s : c.bars) {
      if (!has(s.values[g])) continue;
      if (c.layout == Layout::kStacked) {
        stack += s.values[g];
        top = std::max(top, stack);
      } else {
        top = std::max(top, s.values[g] + ci_of(s, g));
      }
    }
    for (const Series& r : c.references) {
      if (has(r.values[g])) top = std::max(top, r.values[g]);
    }
  }
  return top > c.y_min ? c.y_min + 1.08 * (top - c.y_min) : c.y_min + 1.0;
}

void box(double x0, double x1, double y0, double y1) {
  const PLFLT x[4] = {x0, x1, x1, x0};
  const PLFLT y[4] = {y0, y0, y1, y1};
  plfill(4, x, y);
}

void draw(const Chart& c) {
  const std::size_t n = c.groups.size();
  std::size_t longest = 0;
  for (const auto& g : c.groups) longest = std::max(longest, g.size());
  // Labels that would overlap side by side are written upwards.
  const bool upright = longest * n > 70;
  const double bottom = upright ? 0.09 + 0.0152 * static_cast<double>(std::min<std::size_t>(longest, 32)) : 0.15;
  pladv(0);
  plvpor(0.08, 0.74, bottom, 0.90);
  plwind(0.0, static_cast<double>(n), c.y_min, top_of(c));
  plschr(0.0, 0.85);

  plcol0(kGrid);
  plbox("", 0.0, 0, "g", 0.0, 0);
  plcol0(kInk);
  plbox("bc", 0.0, 0, "bcnstv", 0.0, 0);
  for (std::size_t g = 0; g < n; ++g) {
    const double at = (static_cast<double>(g) + 0.5) / static_cast<double>(n);
    if (upright) {
      plmtex("bv", 0.7, at, 1.0, c.groups[g].c_str());
    } else {
      plmtex("b", 1.6, at, 0.5, c.groups[g].c_str());
    }
  }
  plmtex("t", 1.6, 0.5, 0.5, c.title.c_str());
  plmtex("l", 4.2, 0.5, 0.5, c.y_label.c_str());

  const std::size_t k = c.bars.size();
  for (std::size_t g = 0; g < n; ++g) {
    double stack = 0.0;
    for (std::size_t j = 0; j < k; ++j) {
      const Series& s = c.bars[j];
      const double v = s.values[g];
      if (!has(v)) continue;
      double x0 = static_cast<double>(g) + 0.12;
      double x1 = static_cast<double>(g) + 0.88;
      double y0 = c.y_min;
      double y1 = v;
      if (c.layout == Layout::kStacked) {
        y0 = stack;
        y1 = stack + v;
        stack = y1;
      } else {
        const double w = 0.76 / static_cast<double>(k);
        x0 = static_cast<double>(g) + 0.12 + w * static_cast<double>(j);
        x1 = x0 + 0.9 * w;
      }
      plcol0(series_colour(j));
      box(x0, x1, y0, y1);
      const double ci = ci_of(s, g);
      if (ci > 0.0) {
        plcol0(kInk);
        const PLFLT xc = 0.5 * (x0 + x1);
        const PLFLT lo = v - ci;
        const PLFLT hi = v + ci;
        plerry(1, &xc, &lo, &hi);
      }
    }
    for (std::size_t r = 0; r < c.references.size(); ++r) {
      const double v = c.references[r].values[g];
      if (!has(v)) continue;
      plcol0(kInk);
      pllsty(static_cast<PLINT>(1 + r % 8));
      plwidth(2.5);
      const PLFLT x[2] = {static_cast<double>(g) + 0.04, static_cast<double>(g) + 0.96};
      const PLFLT y[2] = {v, v};
      plline(2, x, y);
      plwidth(1.0);
      pllsty(1);
    }
  }
  if (!c.note.empty()) {  // along the bottom of the page
    plvpor(0.08, 0.995, 0.005, 0.04);
    plwind(0.0, 1.0, 0.0, 1.0);
    plschr(0.0, 0.7);
    plcol0(kInk);
    plptex(0.0, 0.5, 1.0, 0.0, 0.0, c.note.c_str());
  }

  // The legend, right of the plot: one line per entry, 4.5 % of the page high.
  const std::size_t entries = k + c.references.size();
  const double legend_top = 0.90;
  const double legend_bottom = std::max(0.02, legend_top - 0.045 * static_cast<double>(entries));
  plvpor(0.755, 0.995, legend_bottom, legend_top);
  plwind(0.0, 1.0, 0.0, static_cast<double>(entries));
  plschr(0.0, 0.68);
  double y = static_cast<double>(entries) - 0.5;
  for (std::size_t j = 0; j < k; ++j, y -= 1.0) {
    plcol0(series_colour(j));
    box(0.0, 0.08, y - 0.3, y + 0.3);
    plcol0(kInk);
    plptex(0.11, y, 1.0, 0.0, 0.0, c.bars[j].name.c_str());
  }
  for (std::size_t r = 0; r < c.references.size(); ++r, y -= 1.0) {
    plcol0(kInk);
    pllsty(static_cast<PLINT>(1 + r % 8));
    plwidth(2.5);
    const PLFLT x[2] = {0.0, 0.08};
    const PLFLT yy[2] = {y, y};
    plline(2, x, yy);
    plwidth(1.0);
    pllsty(1);
    plptex(0.11, y, 1.0, 0.0, 0.0, c.references[r].name.c_str());
  }
}

// One heat-map panel in the page's viewport (x0, x1, y0, y1).
void draw_grid(const Grid& g, double x0v, double x1v, double y0v, double y1v) {
  const double nc = static_cast<double>(g.columns.size()), nr = static_cast<double>(g.rows.size());
  plvpor(x0v, x1v, y0v, y1v);
  plwind(0.0, nc, 0.0, nr);
  // Character heights (mm) that fit a cell and a label under it whatever the
  // panel's size: a share of a cell's width on the page.
  PLFLT page_x0, page_x1, page_y0, page_y1;
  plgspa(&page_x0, &page_x1, &page_y0, &page_y1);  // the page in mm
  const double cell_mm = (x1v - x0v) * (page_x1 - page_x0) / nc;
  plschr(0.22 * cell_mm, 1.0);
  for (std::size_t r = 0; r < g.rows.size(); ++r) {
    for (std::size_t c = 0; c < g.columns.size(); ++c) {
      const double v = g.values[r][c];
      const double y0 = nr - 1.0 - static_cast<double>(r), x0 = static_cast<double>(c);
      if (has(v)) {
        plcol1(v / 100.0);
      } else {
        plcol0(kGrid);
      }
      box(x0, x0 + 1.0, y0, y0 + 1.0);
      plcol0(has(v) && v > 55.0 ? 0 : kInk);  // white on dark cells
      char text[16];
      std::snprintf(text, sizeof text, "%.0f", v);
      plptex(x0 + 0.5, y0 + 0.38, 1.0, 0.0, 0.5, has(v) ? text : "-");
    }
  }
  plcol0(kInk);
  plbox("bc", 1.0, 0, "bc", 1.0, 0);
  plschr(0.17 * cell_mm, 1.0);
  for (std::size_t c = 0; c < g.columns.size(); ++c)
    plmtex("b", 1.2, (static_cast<double>(c) + 0.5) / nc, 0.5, g.columns[c].c_str());
  for (std::size_t r = 0; r < g.rows.size(); ++r)
    plmtex("lv", 0.6, (nr - static_cast<double>(r) - 0.5) / nr, 1.0, g.rows[r].c_str());
  plschr(0.25 * cell_mm, 1.0);
  plmtex("t", 1.0, 0.5, 0.5, g.title.c_str());
}

// The panels on one page, `per_row` a row, under the title and over the
// note (one line each, across the page).
void draw_grids(const std::vector<Grid>& panels, int per_row, const std::string& title, const std::string& note) {
  // Colour map 1: white to dark green.
  const PLFLT at[2] = {0.0, 1.0}, red[2] = {1.0, 0.0}, green[2] = {1.0, 0.39}, blue[2] = {1.0, 0.11};
  plscmap1l(1, 2, at, red, green, blue, nullptr);
  pladv(0);
  const int rows = static_cast<int>((panels.size() + static_cast<std::size_t>(per_row) - 1) /
                                    static_cast<std::size_t>(per_row));
  const double top = 0.90, bottom = 0.06;  // page share for the title above and the note below
  const double w = 1.0 / per_row, h = (top - bottom) / rows;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double col = static_cast<double>(static_cast<int>(i) % per_row);
    const double row = static_cast<double>(static_cast<int>(i) / per_row);
    const double y1 = top - row * h;
    draw_grid(panels[i], col * w + 0.26 * w, col * w + 0.95 * w, y1 - 0.80 * h, y1 - 0.12 * h);
  }
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, 1.0, 0.0, 1.0);
  plcol0(kInk);
  plschr(0.0, 1.1);
  plptex(0.5, 0.5 * (1.0 + top) - 0.01, 1.0, 0.0, 0.5, title.c_str());
  plschr(0.0, 0.8);
  plptex(0.5, 0.5 * bottom - 0.01, 1.0, 0.0, 0.5, note.c_str());
}

void check_grids(const std::vector<Grid>& panels, int per_row, int width, int height) {
  if (panels.empty()) throw std::invalid_argument("render_grids: no panel to draw");
  if (per_row < 1) throw std::invalid_argument("render_grids: per_row must be at least 1");
  for (const Grid& g : panels) g.validate();
  if (width < 200 || width > 4000 || height < 200 || height > 4000) {
    throw std::invalid_argument("render_grids: size must be 200..4000 px a side");
  }
}

// PLplot keeps its state in globals: one chart at a time.
std::mutex& plplot_mutex() {
  static std::mutex m;
  return m;
}

// PLplot ends the process when a driver it is asked for is missing: look
// first, and throw naming the Debian package that has it. Call with the
// mutex held.
void require_device(const std::string& name, const char* package) {
  static const std::vector<std::string> devices = [] {
    int n = 256;
    std::vector<const char*> menu(static_cast<std::size_t>(n)), names(static_cast<std::size_t>(n));
    const char** menu_p = menu.data();
    const char** names_p = names.data();
    plgDevs(&menu_p, &names_p, &n);
    return std::vector<std::string>(names.begin(), names.begin() + n);
  }();
  if (std::find(devices.begin(), devices.end(), name) == devices.end())
    throw std::runtime_error("PLplot has no '" + name + "' driver here: install Debian's " + package +
                             " (tools/install_deps.sh does)");
}

}  // namespace

void Chart::validate() const {
  if (groups.empty()) throw std::invalid_argument("chart '" + title + "': no group to draw");
  if (bars.empty() && references.empty()) throw std::invalid_argument("chart '" + title + "': no series to draw");
  const auto check = [&](const Series& s, bool bar) {
    if (s.values.size() != groups.size()) {
      throw std::invalid_argument("chart '" + title + "': series '" + s.name + "' has " +
                                  std::to_string(s.values.size()) + " values for " + std::to_string(groups.size()) +
                                  " groups");
    }
    if (!s.ci_half.empty() && s.ci_half.size() != groups.size()) {
      throw std::invalid_argument("chart '" + title + "': series '" + s.name + "' has " +
                                  std::to_string(s.ci_half.size()) + " CI half-widths for " +
                                  std::to_string(groups.size()) + " groups");
    }
    if (!s.ci_half.empty() && (!bar || layout == Layout::kStacked)) {
      throw std::invalid_argument("chart '" + title + "': series '" + s.name +
                                  "': CI bars are drawn on grouped bars only");
    }
    for (std::size_t g = 0; g < s.values.size(); ++g) {
      if (std::isinf(s.values[g]) || (!s.ci_half.empty() && (std::isinf(s.ci_half[g]) || s.ci_half[g] < 0))) {
        throw std::invalid_argument("chart '" + title + "': series '" + s.name + "' has an infinite or negative-CI value");
      }
      if (bar && layout == Layout::kStacked && s.values[g] < 0) {
        throw std::invalid_argument("chart '" + title + "': series '" + s.name + "' has a negative stacked value");
      }
    }
  };
  for (const Series& s : bars) check(s, true);
  for (const Series& s : references) check(s, false);
  if (!std::isfinite(y_min) || (!std::isnan(y_max) && !(y_max > y_min))) {
    throw std::invalid_argument("chart '" + title + "': y_max must be above y_min");
  }
}

void Grid::validate() const {
  if (rows.empty() || columns.empty()) throw std::invalid_argument("grid '" + title + "': no row or no column");
  if (values.size() != rows.size())
    throw std::invalid_argument("grid '" + title + "': " + std::to_string(values.size()) + " rows of values for " +
                                std::to_string(rows.size()) + " rows");
  for (const auto& row : values) {
    if (row.size() != columns.size())
      throw std::invalid_argument("grid '" + title + "': a row of " + std::to_string(row.size()) + " values for " +
                                  std::to_string(columns.size()) + " columns");
    for (double v : row)
      if (!std::isnan(v) && !(v >= 0.0 && v <= 100.0))
        throw std::invalid_argument("grid '" + title + "': a value outside [0, 100]");
  }
}

namespace {

// The drawing `paint` does, as an 8-bit BGR image through PLplot's memcairo
// driver, or as SVG text through its svg driver: one drawing at a time.
cv::Mat3b png_of(int width, int height, const std::function<void()>& paint) {
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 255);
  {
    std::lock_guard<std::mutex> lock(plplot_mutex());
    require_device("memcairo", "plplot-driver-cairo");
    plsdev("memcairo");
    plsmem(width, height, rgb.data());
    set_colours();
    plssub(1, 1);
    plinit();
    paint();
    plend();
  }
  const cv::Mat wrapped(height, width, CV_8UC3, rgb.data());
  cv::Mat3b bgr;
  cv::cvtColor(wrapped, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

std::string svg_of(int width, int height, const std::function<void()>& paint) {
  char* data = nullptr;
  std::size_t size = 0;
  std::lock_guard<std::mutex> lock(plplot_mutex());
  require_device("svg", "libplplot17");
  FILE* memory = open_memstream(&data, &size);
  if (memory == nullptr) throw std::runtime_error("render_svg: open_memstream failed");
  plsdev("svg");
  plsfile(memory);
  plspage(0.0, 0.0, width, height, 0, 0);
  set_colours();
  plssub(1, 1);
  plinit();
  paint();
  plend();  // closes `memory`
  std::string svg(data, size);
  std::free(data);
  return svg;
}

}  // namespace

cv::Mat3b render_grids_image(const std::vector<Grid>& panels, int per_row, const std::string& title,
                             const std::string& note, int width, int height) {
  check_grids(panels, per_row, width, height);
  return png_of(width, height, [&] { draw_grids(panels, per_row, title, note); });
}

std::string render_grids_svg(const std::vector<Grid>& panels, int per_row, const std::string& title,
                             const std::string& note, int width, int height) {
  check_grids(panels, per_row, width, height);
  return svg_of(width, height, [&] { draw_grids(panels, per_row, title, note); });
}

cv::Mat3b render_image(const Chart& chart, int width, int height) {
  chart.validate();
  if (width < 200 || width > 4000 || height < 200 || height > 4000) {
    throw std::invalid_argument("render_image: size must be 200..4000 px a side");
  }
  return png_of(width, height, [&] { draw(chart); });
}

std::string render_svg(const Chart& chart) {
  chart.validate();
  return svg_of(1100, 620, [&] { draw(chart); });
}

}  // namespace binpick::plot
