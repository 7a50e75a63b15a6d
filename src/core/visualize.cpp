#include "binpick/core/visualize.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace binpick {
namespace {

// BGR colours.
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGreen(60, 220, 60);
const cv::Scalar kRed(40, 40, 230);
const cv::Scalar kYellow(0, 230, 255);
const cv::Scalar kGrey(150, 150, 150);

cv::Scalar cluster_colour(int k) {
  static const cv::Scalar palette[] = {
      {230, 25, 75},  {60, 180, 75},  {25, 225, 255}, {200, 130, 0},  {48, 130, 245},
      {180, 30, 145}, {240, 240, 70}, {230, 50, 240}, {60, 245, 210}, {212, 190, 250},
      {128, 128, 0},  {255, 190, 220}};
  return palette[k % 12];
}

// The part of the image a picture shows (the task-space with a margin),
// scaled up so that drawings stay crisp. Drawing maps image coordinates
// through it; the depth itself is scaled with nearest-neighbour, so every
// depth pixel stays visible as it was measured.
struct View {
  cv::Rect crop;
  double scale = 1.0;
  cv::Point map(const cv::Point2d& p) const {
    return {cvRound((p.x - crop.x + 0.5) * scale - 0.5), cvRound((p.y - crop.y + 0.5) * scale - 0.5)};
  }
  cv::Size size() const { return {cvRound(crop.width * scale), cvRound(crop.height * scale)}; }
};

View make_view(const PlanInput& input) {
  const cv::Rect image(0, 0, input.depth.cols, input.depth.rows);
  cv::Rect crop = image;
  if (!input.roi.is_whole_image()) {
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    for (const auto& p : input.roi.polygon) {
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
    if (input.roi.polygon.empty()) {  // a mask alone: its non-zero pixels' box
      const cv::Rect box = cv::boundingRect(input.roi.mask);
      x0 = box.x;
      y0 = box.y;
      x1 = box.x + box.width - 1;
      y1 = box.y + box.height - 1;
    }
    const double margin = 0.12 * std::max(x1 - x0, y1 - y0);
    crop = cv::Rect(cv::Point(cvFloor(x0 - margin), cvFloor(y0 - margin)),
                    cv::Point(cvCeil(x1 + margin), cvCeil(y1 + margin))) & image;
    if (crop.area() == 0) crop = image;
  }
  View view;
  view.crop = crop;
  view.scale = std::clamp(std::floor(720.0 / crop.width), 1.0, 4.0);
  return view;
}

// Pictures draw at most this many poses: the first ones, which cover the
// region evenly (a prefix of the stratified sequence does; a stride through
// it would not).
constexpr std::size_t kMaxDrawnLines = 4000;

void draw_polygon(cv::Mat3b& img, const View& v, const std::array<cv::Point2d, 4>& corners,
                  const cv::Scalar& colour, int thickness) {
  std::vector<cv::Point> pts;
  for (const auto& c : corners) pts.push_back(v.map(c));
  cv::polylines(img, pts, true, colour, thickness, cv::LINE_AA);
}

void draw_label(cv::Mat3b& img, const std::string& text, cv::Point at, const cv::Scalar& colour,
                double scale = 0.5) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kBlack, 3, cv::LINE_AA);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

// The colour-mapped depth in the view, dimmed so that drawings stand out.
cv::Mat3b base_image(const cv::Mat3b& depth_colour, const View& v, double keep = 0.55) {
  cv::Mat3b scaled, out;
  cv::resize(depth_colour(v.crop), scaled, v.size(), 0, 0, cv::INTER_NEAREST);
  scaled.convertTo(out, -1, keep, 0);
  return out;
}

void draw_roi(cv::Mat3b& img, const View& v, const PlanInput& input) {
  if (!input.roi.polygon.empty()) {
    std::vector<cv::Point> pts;
    for (const auto& p : input.roi.polygon) pts.push_back(v.map(p));
    cv::polylines(img, pts, true, kWhite, 1, cv::LINE_AA);
  }
  if (!input.roi.mask.empty()) {  // the mask's outlines, dotted apart from the polygon
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(input.roi.mask.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    for (const auto& contour : contours) {
      for (std::size_t i = 0; i < contour.size(); i += 3) cv::circle(img, v.map(contour[i]), 0, kWhite, -1);
    }
  }
}

void draw_line(cv::Mat3b& img, const View& v, const GripperLine& line, const cv::Scalar& colour) {
  const auto e = line.end_points();
  cv::line(img, v.map(e[0]), v.map(e[1]), colour, 1, cv::LINE_AA);
}

void draw_rect(cv::Mat3b& img, const View& v, const GripperRect& rect, const cv::Scalar& colour,
               int thickness) {
  draw_polygon(img, v, rect.corners(), colour, thickness);
  draw_polygon(img, v, rect.finger_region(0), colour, 1);
  draw_polygon(img, v, rect.finger_region(1), colour, 1);
  const cv::Point2d half = rect.axis() * (0.5 * rect.opening_px);
  cv::line(img, v.map(rect.centre - half), v.map(rect.centre + half), colour, 1, cv::LINE_AA);
  cv::circle(img, v.map(rect.centre), 3, colour, cv::FILLED, cv::LINE_AA);
}

void draw_ranked(cv::Mat3b& img, const View& v, const PlanResult& result) {
  // The top 5, as the paper shows them (a plan may rank every cluster);
  // lowest rank first, so rank 1 is on top.
  for (auto it = result.grasps.rbegin(); it != result.grasps.rend(); ++it) {
    if (it->rank > 5) continue;
    const cv::Scalar colour = it->rank == 1 ? kGreen : kYellow;
    draw_rect(img, v, it->gdi.rect, colour, it->rank == 1 ? 3 : 2);
    const auto corners = it->gdi.rect.corners();
    const cv::Point2d top = *std::min_element(corners.begin(), corners.end(),
                                              [](const auto& a, const auto& b) { return a.y < b.y; });
    draw_label(img, std::to_string(it->rank), v.map(top) + cv::Point(-6, -6), colour, 0.7);
  }
}

cv::Mat3b titled(const cv::Mat3b& img, const std::string& title) {
  constexpr int kBar = 28;
  cv::Mat3b out(img.rows + kBar, img.cols, cv::Vec3b(30, 30, 30));
  img.copyTo(out(cv::Rect(0, kBar, img.cols, img.rows)));
  cv::putText(out, title, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6, kWhite, 1, cv::LINE_AA);
  return out;
}

cv::Mat3b tile(const std::vector<std::pair<std::string, cv::Mat3b>>& panels,
               const std::vector<std::string>& titles) {
  const int columns = panels.size() > 4 ? 3 : 2;
  std::vector<cv::Mat3b> framed;
  for (std::size_t i = 0; i < panels.size(); ++i) framed.push_back(titled(panels[i].second, titles[i]));
  const int rows = static_cast<int>((framed.size() + columns - 1) / columns);
  const int w = framed[0].cols;
  const int h = framed[0].rows;
  cv::Mat3b out(rows * h, columns * w, cv::Vec3b(30, 30, 30));
  for (std::size_t i = 0; i < framed.size(); ++i) {
    const int r = static_cast<int>(i) / columns;
    const int c = static_cast<int>(i) % columns;
    framed[i].copyTo(out(cv::Rect(c * w, r * h, w, h)));
  }
  return out;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

cv::Mat3b colorize_depth(const DepthImage& depth, double near_m, double far_m) {
  if (near_m >= far_m) {
    const DepthRange range = valid_depth_range(depth);
    near_m = range.min_m;
    far_m = range.max_m > range.min_m ? range.max_m : range.min_m + 1.0;
  }
  cv::Mat1b scaled(depth.size(), uchar{0});
  cv::Mat1b valid(depth.size(), uchar{0});
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      const float z = depth(r, c);
      if (!is_valid_depth(z)) continue;
      const double t = std::clamp((far_m - z) / (far_m - near_m), 0.0, 1.0);
      scaled(r, c) = cv::saturate_cast<uchar>(20.0 + 235.0 * t);  // near = warm
      valid(r, c) = 255;
    }
  }
  cv::Mat3b colour;
  cv::applyColorMap(scaled, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Vec3b(0, 0, 0), ~valid);
  return colour;
}

StagePictures draw_stages(const PlanConfig& config, const PlanInput& input, const PlanResult& result) {
  const StageData& st = result.stages;
  const StageCounts& n = result.counts;
  // Colours span the depths inside the task-space, so that a far floor
  // outside it (a table seen against the room) does not wash them out.
  double near_m = 0.0, far_m = 0.0;
  if (!st.roi_mask.empty()) {
    const cv::Mat valid = st.roi_mask & (input.depth > 0.0f) & (input.depth < 1e9f);
    if (cv::countNonZero(valid) > 0) cv::minMaxLoc(input.depth, &near_m, &far_m, nullptr, nullptr, valid);
  }
  const cv::Mat3b depth_colour = colorize_depth(input.depth, near_m, far_m);
  const View v = make_view(input);
  StagePictures pictures;
  std::vector<std::string> titles;
  auto add = [&](const std::string& stem, const std::string& title, cv::Mat3b img) {
    draw_roi(img, v, input);
    pictures.panels.emplace_back(stem, img);
    titles.push_back(title);
  };
  auto shown = [](std::size_t drawn, std::size_t total) {
    return drawn < total ? " (" + std::to_string(drawn) + " drawn)" : std::string();
  };

  add("0_depth", "depth (near = warm)", base_image(depth_colour, v, 1.0));

  if (uses_stages(config.planner)) {
    // Stage 1: the samples, thin, so that their density shows.
    cv::Mat3b s1 = base_image(depth_colour, v);
    const std::size_t drawn1 = std::min(st.samples.size(), kMaxDrawnLines / 2);
    for (std::size_t i = 0; i < drawn1; ++i) draw_line(s1, v, st.samples[i], kWhite);
    add("1_sampling", "1 sampling: " + std::to_string(n.sampled) + " line poses" +
                          shown(drawn1, st.samples.size()),
        s1);

    // Stage 2: level-2 rejects in red, survivors in green (level-1 rejects
    // are simply gone).
    cv::Mat3b s2 = base_image(depth_colour, v);
    const std::size_t drawn2 = std::min(st.filter.verdicts.size(), 3 * kMaxDrawnLines);
    for (std::size_t i = 0; i < drawn2; ++i) {
      if (filter_level(st.filter.verdicts[i]) == 2) draw_line(s2, v, st.samples[i], kRed);
    }
    for (std::size_t i = 0; i < drawn2; ++i) {
      if (st.filter.verdicts[i] == PoseVerdict::kKept) draw_line(s2, v, st.samples[i], kGreen);
    }
    add("2_filtering", "2 filtering: -" + std::to_string(n.removed_level1) + " L1, -" +
                           std::to_string(n.removed_level2) + " L2 (red), " +
                           std::to_string(n.survivors) + " kept" +
                           shown(drawn2, st.filter.verdicts.size()),
        s2);

    // Stage 3: survivors' centres by cluster, centroids as ringed dots.
    cv::Mat3b s3 = base_image(depth_colour, v, 0.4);
    for (std::size_t i = 0; i < st.filter.survivors.size() && i < st.clustering.labels.size(); ++i) {
      cv::circle(s3, v.map(st.samples[st.filter.survivors[i]].centre), 1,
                 cluster_colour(st.clustering.labels[i]), cv::FILLED);
    }
    for (int k = 0; k < st.clustering.clusters(); ++k) {
      cv::circle(s3, v.map(st.clustering.centroids[k]), 6, kBlack, cv::FILLED, cv::LINE_AA);
      cv::circle(s3, v.map(st.clustering.centroids[k]), 6, kWhite, 1, cv::LINE_AA);
    }
    add("3_clusters", "3 k-means on the survivors' centres: K = " + std::to_string(n.clusters), s3);

    // Stage 4: each point family (the end points) and its major axis.
    cv::Mat3b s4 = base_image(depth_colour, v, 0.4);
    for (std::size_t i = 0; i < st.filter.survivors.size() && i < st.clustering.labels.size(); ++i) {
      for (const auto& p : st.samples[st.filter.survivors[i]].end_points()) {
        cv::circle(s4, v.map(p), 1, cluster_colour(st.clustering.labels[i]), cv::FILLED);
      }
    }
    for (const ClusterAxis& axis : st.axes) {
      if (axis.points == 0) continue;
      // Half-length: two standard deviations along the major axis.
      const double var = 0.5 * (axis.mu20 + axis.mu02) +
                         std::sqrt(0.25 * (axis.mu20 - axis.mu02) * (axis.mu20 - axis.mu02) +
                                   axis.mu11 * axis.mu11);
      const double half = 2.0 * std::sqrt(std::max(var, 0.0) / axis.points);
      const cv::Point2d d(std::cos(axis.phi_rad) * half, std::sin(axis.phi_rad) * half);
      cv::line(s4, v.map(axis.centroid - d), v.map(axis.centroid + d), kWhite, 2, cv::LINE_AA);
      cv::circle(s4, v.map(axis.centroid), 4, kBlack, cv::FILLED, cv::LINE_AA);
    }
    add("4_axes", std::string("4 major axes of the point families (") + to_string(config.axis.formula) + ")",
        s4);

    // Stage 5: every candidate rectangle in grey, the top ranks numbered.
    cv::Mat3b s5 = base_image(depth_colour, v);
    for (const GdiEvaluation& e : st.candidates) draw_rect(s5, v, e.rect, kGrey, 1);
    draw_ranked(s5, v, result);
    const bool plus = config.planner == PlannerKind::kGdiPlus;
    const bool metres = !plus && config.gdi.score == GdiScore::kMaxDeviation;
    std::string title = plus ? "5 GDI+ (the metric gripper's margins)"
                             : "5 GDI (" + std::string(to_string(config.gdi.score)) + ")";
    if (!result.grasps.empty())
      title += ": rank 1 = " + fixed(result.grasps.front().score, metres ? 3 : 2) + (metres ? " m" : "");
    add("5_gdi", title, s5);
  } else {
    cv::Mat3b region = base_image(depth_colour, v);
    if (!st.object_mask.empty()) {
      cv::Mat1b mask;
      cv::resize(st.object_mask(v.crop), mask, v.size(), 0, 0, cv::INTER_NEAREST);
      region.setTo(cv::Vec3b(200, 200, 200), mask);
    }
    add("1_object_region", "object region (above the background by the margin)", region);
    cv::Mat3b ranked = base_image(depth_colour, v);
    draw_ranked(ranked, v, result);
    add("2_grasps", std::string(to_string(config.planner)) + ": ranked grasps", ranked);
  }
  if (!result.ok()) {
    for (auto& [stem, img] : pictures.panels) {
      (void)stem;
      draw_label(img, std::string("no grasp: ") + to_string(result.status), {8, img.rows - 12}, kRed, 0.55);
    }
  }
  pictures.overview = tile(pictures.panels, titles);
  return pictures;
}

}  // namespace binpick
