// Stage 5: the Grasp Decide Index (the paper's equation 2).
//
// Each cluster becomes a gripper rectangle centred on its centroid with the
// closing direction theta = phi + 90 deg (the fingers close across the major
// axis). Pixels are sampled on a regular grid in the two finger regions, the
// strips just beyond each finger. With Z_c the depth at the palm and Z_i the
// depth at sample i (depth grows away from the camera, so Z_i - Z_c > 0 means
// free space below the palm's level for a finger):
//
//   max_deviation (paper, eq. 2 as printed): GDI = max_i (Z_i - Z_c)  [m]
//   free_fraction (the paper's text, the default): GDI = share of samples
//                                 with Z_i - Z_c > insertion_depth_m  [0, 1]
//
// Samples without valid depth are skipped (on a Kinect they are mostly
// projector shadows beside edges). Z_c is the median of the valid depths in a
// 5 x 5 window at the palm.
#pragma once

#include <vector>

#include <opencv2/core/types.hpp>

#include "binpick/core/camera.hpp"
#include "binpick/core/depth_image.hpp"
#include "binpick/core/gripper.hpp"

namespace binpick {

enum class GdiScore { kMaxDeviation, kFreeFraction };
const char* to_string(GdiScore score);

struct GdiConfig {
  /// The default reads equation 2 as the text describes it: in binpick's
  /// trials (results/gap.md, 10 repeats) it picked 68 % in clutter and 65 %
  /// separated where the printed maximum picked 31 % and 48 % on the same
  /// scenes (README: The method).
  GdiScore score = GdiScore::kFreeFraction;
  int samples_along = 4;             ///< grid points per finger region along the closing axis, [1, 64]
  int samples_across = 8;            ///< grid points per finger region across it, [1, 64]
  double insertion_depth_m = 0.015;  ///< free_fraction: deviation that counts as free [m], [0, 0.5]
  /// Throws std::invalid_argument naming the offending field.
  void validate() const;
};

/// The GDI of one gripper rectangle, with what went into it.
struct GdiEvaluation {
  GripperRect rect;
  bool valid = false;             ///< false when Z_c or every finger sample is invalid
  double score = 0.0;             ///< by GdiConfig::score; -inf when invalid
  double z_centre_m = 0.0;        ///< Z_c
  double max_deviation_m = 0.0;   ///< max_i (Z_i - Z_c)
  double free_fraction = 0.0;     ///< share of valid samples deeper than the insertion depth
  /// How far each finger can go below the palm: the median deviation of its
  /// region's samples [m] (NaN when none valid).
  double finger_free_depth_m[2] = {0.0, 0.0};
  int valid_samples = 0;
  std::vector<cv::Point2d> samples;  ///< the sampled pixels, both fingers
};

/// The gripper rectangle at `centre` closing along `theta`: opening l_v from
/// the config, clearance and finger width converted to pixels at `depth_m`.
GripperRect gripper_rect(const GripperConfig& gripper, const Intrinsics& K,
                         const cv::Point2d& centre, double theta_rad, double depth_m);

/// Palm depth Z_c: median of the valid depths in the 5 x 5 window at `centre`;
/// NaN when none is valid.
double palm_depth(const DepthImage& depth, const cv::Point2d& centre);

/// Evaluates the GDI of the rectangle at `centre` closing along `theta`.
GdiEvaluation evaluate_gdi(const GdiConfig& config, const GripperConfig& gripper,
                           const Intrinsics& K, const DepthImage& depth,
                           const cv::Point2d& centre, double theta_rad);

}  // namespace binpick
