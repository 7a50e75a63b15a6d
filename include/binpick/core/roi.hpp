// The robot's task-space as a region of interest in the image.
#pragma once

#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace binpick {

/// A polygon in image pixels and/or a mask; both empty means the whole
/// image. A rectangle is stored as its four corners. With both, the region is
/// where they overlap.
struct RegionOfInterest {
  RegionOfInterest() = default;
  // Not explicit: a polygon's corners in braces are a region, as before masks.
  RegionOfInterest(std::vector<cv::Point2d> polygon_px, cv::Mat1b mask_image = {})  // NOLINT
      : polygon(std::move(polygon_px)), mask(std::move(mask_image)) {}

  std::vector<cv::Point2d> polygon;
  /// Optional, the image's size: non-zero pixels are inside (a user's mask
  /// or segmentation image).
  cv::Mat1b mask;

  static RegionOfInterest whole_image() { return {}; }
  /// Axis-aligned rectangle with corners (x0, y0) and (x1, y1) [px].
  static RegionOfInterest rectangle(double x0, double y0, double x1, double y1);
  bool is_whole_image() const { return polygon.empty() && mask.empty(); }

  /// Throws std::invalid_argument when the polygon has fewer than three
  /// points or a non-finite coordinate, the mask is not width x height, or
  /// the region covers no pixel of the image.
  void validate(int width, int height) const;
  /// The same checks given the region's mask (make_roi_mask), which saves
  /// drawing it twice.
  void validate_mask(const cv::Mat1b& region) const;
};

/// A width x height mask, 255 inside the region and 0 outside. Throws
/// std::invalid_argument when the region's mask is another size.
cv::Mat1b make_roi_mask(const RegionOfInterest& roi, int width, int height);

}  // namespace binpick
