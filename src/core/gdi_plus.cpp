#include "binpick/core/gdi_plus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "binpick/core/filtering.hpp"
#include "validate.hpp"

namespace binpick {

void GdiPlusConfig::validate() const {
  detail::check_range("gdi_plus.finger_thickness_m", finger_thickness_m, 0.0, 0.05, true);
  detail::check_range("gdi_plus.opening_margin_m", opening_margin_m, 0.0, 0.1);
  detail::check_range("gdi_plus.min_insertion_m", min_insertion_m, 0.0, 0.1, true);
  detail::check_range("gdi_plus.insertion_depth_m", insertion_depth_m, min_insertion_m, 0.1);
  detail::check_range("gdi_plus.side_clearance_m", side_clearance_m, 0.0, 0.1, true);
  detail::check_range("gdi_plus.edge_slack_m", edge_slack_m, 0.0, 0.05);
  detail::check_range("gdi_plus.floor_noise_m", floor_noise_m, 0.0, 0.05);
  detail::check_range("gdi_plus.palm_length_m", palm_length_m, 0.0, 0.5);
  detail::check_range("gdi_plus.palm_width_m", palm_width_m, 0.0, 0.5);
  detail::check_range("gdi_plus.palm_height_m", palm_height_m, 0.0, 0.5);
}

const char* to_string(GdiPlusReject reason) {
  switch (reason) {
    case GdiPlusReject::kNone: return "none";
    case GdiPlusReject::kNoPalmDepth: return "no depth at the palm";
    case GdiPlusReject::kTooWide: return "wider than the stroke";
    case GdiPlusReject::kShallow: return "a finger cannot go down";
    case GdiPlusReject::kPalmHits: return "the palm hits something";
  }
  return "?";
}

GdiEvaluation GdiPlusEvaluation::as_gdi() const {
  GdiEvaluation e;
  e.valid = valid();
  e.score = score;
  e.z_centre_m = z_centre_m;
  e.rect = rect;
  e.finger_free_depth_m[0] = e.finger_free_depth_m[1] = finger_depth_m;
  return e;
}

double footprint_free_depth(const Intrinsics& K, const DepthImage& depth, double z_palm_m, const cv::Point2d& centre,
                            const cv::Point2d& axis, double from_m, double to_m, double half_width_m, double share) {
  const cv::Point2d normal(-axis.y, axis.x);
  const double px_per_m = metres_to_pixels(K, 1.0, z_palm_m);
  const int along = std::max(1, static_cast<int>(std::ceil((to_m - from_m) * px_per_m)));
  const int across = std::max(1, static_cast<int>(std::ceil(2.0 * half_width_m * px_per_m)));
  thread_local std::vector<float> seen;
  seen.clear();
  for (int i = 0; i < along; ++i) {
    const double t = from_m + (i + 0.5) / along * (to_m - from_m);
    for (int j = 0; j < across; ++j) {
      const double s = ((j + 0.5) / across - 0.5) * 2.0 * half_width_m;
      const float z = depth_at(depth, centre + (axis * t + normal * s) * px_per_m);
      if (!std::isnan(z)) seen.push_back(z);
    }
  }
  if (seen.empty()) return std::numeric_limits<double>::infinity();
  const auto k = seen.begin() + static_cast<std::ptrdiff_t>(share * static_cast<double>(seen.size() - 1));
  std::nth_element(seen.begin(), k, seen.end());
  return double(*k) - z_palm_m;
}

GdiPlusEvaluation evaluate_gdi_plus(const GdiPlusConfig& config, const GripperConfig& gripper, const Intrinsics& K,
                                    const DepthImage& depth, const cv::Point2d& centre, double theta_rad,
                                    double height_m) {
  GdiPlusEvaluation e;
  e.score = -std::numeric_limits<double>::infinity();
  e.theta_rad = wrap_half_turn(theta_rad);
  e.centre = centre;
  e.rect.centre = centre;
  e.rect.theta_rad = e.theta_rad;
  e.z_centre_m = palm_depth(depth, centre);
  if (std::isnan(e.z_centre_m)) return e;  // kNoPalmDepth
  const double z = e.z_centre_m;
  const double step_m = 1.0 / metres_to_pixels(K, 1.0, z);  // a pixel at the palm depth
  const double half_width = 0.5 * gripper.finger_width_m;
  const double thick = config.finger_thickness_m;
  const cv::Point2d axis(std::cos(e.theta_rad), std::sin(e.theta_rad));

  // Each edge: walking out from the palm, the first footprint a finger could
  // go the wanted depth down into, or, beside an object lower than that,
  // down to near the floor (the palm's height above the background less the
  // depth's noise, at least min_insertion_m).
  const double edge_depth = std::isnan(height_m) ? config.insertion_depth_m
                                                 : std::clamp(height_m - config.floor_noise_m, config.min_insertion_m,
                                                              config.insertion_depth_m);
  const double reach = 0.5 * gripper.max_opening_m - config.edge_slack_m;  // a pad at full opening, past the edge
  for (int side = 0; side < 2; ++side) {
    const cv::Point2d a = side == 0 ? -axis : axis;
    double t = 0.0;
    for (; t <= reach; t += step_m) {
      if (footprint_free_depth(K, depth, z, centre, a, t, t + thick, half_width) >= edge_depth) break;
    }
    if (t > reach) {
      e.reject = GdiPlusReject::kTooWide;
      return e;
    }
    e.edge_m[side] = t;
  }
  e.span_m = e.edge_m[0] + e.edge_m[1];
  if (e.span_m + 2.0 * config.edge_slack_m > gripper.max_opening_m) {
    e.reject = GdiPlusReject::kTooWide;
    return e;
  }

  // The palm in the middle; the gripper opened to the span and the margin, at
  // most its stroke (as the attempt opens it). The depth both open fingers
  // can go, at most the depth wanted.
  e.centre = centre + axis * (0.5 * (e.edge_m[1] - e.edge_m[0]) / step_m);
  const double inner = 0.5 * std::min(e.span_m + config.opening_margin_m, gripper.max_opening_m);
  const double outer = inner + thick;
  e.finger_depth_m = std::min(config.insertion_depth_m, gripper.max_finger_depth_m);
  for (int side = 0; side < 2; ++side) {
    const cv::Point2d a = side == 0 ? -axis : axis;
    e.finger_depth_m =
        std::min(e.finger_depth_m, footprint_free_depth(K, depth, z, e.centre, a, inner, outer, half_width));
  }
  if (e.finger_depth_m < config.min_insertion_m) {
    e.reject = GdiPlusReject::kShallow;
    return e;
  }

  // Room beyond each open finger: up to the first pixel-wide strip with
  // something above the fingertips' level.
  e.room_m = config.side_clearance_m;
  for (int side = 0; side < 2; ++side) {
    const cv::Point2d a = side == 0 ? -axis : axis;
    for (double t = outer; t < outer + e.room_m; t += step_m) {
      if (footprint_free_depth(K, depth, z, e.centre, a, t, t + step_m, half_width) < e.finger_depth_m) {
        e.room_m = t - outer;
        break;
      }
    }
  }

  // The palm's underside, palm_height_m above the fingertips, over the
  // highest point under it.
  const double underside = e.finger_depth_m - config.palm_height_m;  // below the palm point (negative: above)
  const double highest = footprint_free_depth(K, depth, z, e.centre, axis, -0.5 * config.palm_length_m,
                                              0.5 * config.palm_length_m, 0.5 * config.palm_width_m, 0.0);
  e.palm_margin_m = highest - underside;
  if (!(e.palm_margin_m > 0.0)) {
    e.reject = GdiPlusReject::kPalmHits;
    return e;
  }
  const double px_per_m = 1.0 / step_m;
  e.rect.centre = e.centre;
  e.rect.opening_px = e.span_m * px_per_m;
  e.rect.clearance_px = (0.5 * config.opening_margin_m + thick) * px_per_m;
  e.rect.width_px = gripper.finger_width_m * px_per_m;
  e.reject = GdiPlusReject::kNone;
  e.score = std::min(e.finger_depth_m / config.insertion_depth_m, e.room_m / config.side_clearance_m);
  return e;
}

GdiPlusEvaluation evaluate_gdi_plus_best(const GdiPlusConfig& config, const GripperConfig& gripper,
                                         const Intrinsics& K, const DepthImage& depth, const cv::Point2d& centre,
                                         double phi_rad, double height_m) {
  GdiPlusEvaluation across = evaluate_gdi_plus(config, gripper, K, depth, centre, phi_rad + 0.5 * M_PI, height_m);
  GdiPlusEvaluation along = evaluate_gdi_plus(config, gripper, K, depth, centre, phi_rad, height_m);
  if (along.valid() && (!across.valid() || along.score > across.score)) return along;
  return across;
}

}  // namespace binpick
