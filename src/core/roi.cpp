#include "binpick/core/roi.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace binpick {

RegionOfInterest RegionOfInterest::rectangle(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

void RegionOfInterest::validate(int width, int height) const {
  if (is_whole_image()) return;
  validate_mask(make_roi_mask(*this, width, height));
}

void RegionOfInterest::validate_mask(const cv::Mat1b& region) const {
  if (is_whole_image()) return;
  if (!polygon.empty() && polygon.size() < 3) {
    throw std::invalid_argument("roi polygon needs at least 3 points, got " +
                                std::to_string(polygon.size()));
  }
  for (const auto& p : polygon) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("roi polygon has a non-finite coordinate");
    }
  }
  if (cv::countNonZero(region) == 0) {
    throw std::invalid_argument("roi covers no pixel of the " + std::to_string(region.cols) + " x " +
                                std::to_string(region.rows) + " image");
  }
}

cv::Mat1b make_roi_mask(const RegionOfInterest& roi, int width, int height) {
  if (!roi.mask.empty() && (roi.mask.cols != width || roi.mask.rows != height)) {
    throw std::invalid_argument("roi mask is " + std::to_string(roi.mask.cols) + " x " +
                                std::to_string(roi.mask.rows) + " px, the image " + std::to_string(width) +
                                " x " + std::to_string(height));
  }
  cv::Mat1b inside;
  if (!roi.mask.empty()) cv::compare(roi.mask, 0, inside, cv::CMP_NE);  // any non-zero -> 255
  if (roi.polygon.empty()) return inside.empty() ? cv::Mat1b(height, width, uchar{255}) : inside;
  cv::Mat1b mask(height, width, uchar{0});
  // fillPoly takes integer vertices; 8 fractional bits keep sub-pixel corners.
  constexpr int kShift = 8;
  std::vector<cv::Point> vertices;
  vertices.reserve(roi.polygon.size());
  for (const auto& p : roi.polygon) {
    const double x = std::clamp(p.x, -1e6, 1e6);
    const double y = std::clamp(p.y, -1e6, 1e6);
    vertices.emplace_back(cvRound(x * (1 << kShift)), cvRound(y * (1 << kShift)));
  }
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{vertices}, cv::Scalar(255), cv::LINE_8,
               kShift);
  if (!inside.empty()) cv::bitwise_and(mask, inside, mask);
  return mask;
}

}  // namespace binpick
