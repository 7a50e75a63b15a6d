#include "binpick/core/task_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "validate.hpp"

namespace binpick {
namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

TaskSpaceBox TaskSpaceBox::axis_aligned(const Eigen::Vector3d& min_world, const Eigen::Vector3d& max_world) {
  static const char* const kAxis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(min_world[i]) || !std::isfinite(max_world[i])) {
      throw std::invalid_argument(std::string("task-space box: ") + kAxis[i] + " is not finite");
    }
    if (!(min_world[i] < max_world[i])) {
      throw std::invalid_argument(std::string("task-space box: min ") + kAxis[i] + " (" +
                                  detail::format_number(min_world[i]) + ") must be below max " + kAxis[i] +
                                  " (" + detail::format_number(max_world[i]) + ")");
    }
  }
  TaskSpaceBox box;
  box.X_world_box.translation() = 0.5 * (min_world + max_world);
  box.half_size_m = 0.5 * (max_world - min_world);
  return box;
}

TaskSpaceBox TaskSpaceBox::tote(const std::array<Eigen::Vector3d, 4>& corners_world, double height_m, double inset_m,
                                double below_m, const Eigen::Vector3d& up_world) {
  for (const auto& c : corners_world) {
    if (!finite(c)) throw std::invalid_argument("tote: a corner is not finite");
  }
  detail::check_range("tote height_m", height_m, 0.0, 10.0, true);
  detail::check_range("tote inset_m", inset_m, 0.0, 10.0);
  detail::check_range("tote below_m", below_m, 0.0, 10.0);
  const Eigen::Vector3d u = corners_world[1] - corners_world[0];
  const Eigen::Vector3d v = corners_world[3] - corners_world[0];
  const double lu = u.norm();
  const double lv = v.norm();
  const double size = std::max(lu, lv);
  // Corners in order around a rectangle: the fourth where the parallelogram
  // puts it, the sides at right angles.
  if (!(std::min(lu, lv) > 1e-9) ||
      (corners_world[2] - (corners_world[0] + u + v)).norm() > 0.01 * size ||
      std::abs(u.dot(v)) > 0.01 * lu * lv) {
    throw std::invalid_argument(
        "tote: the corners are not a rectangle given in order around it (corner 2 must be corner 1 + corner 3 - "
        "corner 0, the sides at right angles, within 1 %)");
  }
  if (!(2.0 * inset_m < std::min(lu, lv))) {
    throw std::invalid_argument("tote: an inset of " + detail::format_number(inset_m) +
                                " m leaves nothing of a " + detail::format_number(lu) + " x " +
                                detail::format_number(lv) + " m rectangle");
  }
  Eigen::Vector3d z = u.cross(v).normalized();
  if (z.dot(up_world) < 0.0) z = -z;
  const Eigen::Vector3d x = u / lu;
  const Eigen::Vector3d y = z.cross(x);
  const Eigen::Vector3d centre = 0.25 * (corners_world[0] + corners_world[1] + corners_world[2] + corners_world[3]);
  TaskSpaceBox box;
  box.X_world_box.linear() << x, y, z;
  box.X_world_box.translation() = centre + z * (0.5 * (height_m - below_m));
  box.half_size_m = Eigen::Vector3d(0.5 * lu - inset_m, 0.5 * lv - inset_m, 0.5 * (height_m + below_m));
  return box;
}

bool TaskSpaceBox::contains(const Eigen::Vector3d& p_world) const {
  const Eigen::Vector3d p = X_world_box.inverse(Eigen::Isometry) * p_world;
  return (p.array().abs() <= half_size_m.array()).all();
}

void TaskSpaceBox::validate() const {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(half_size_m[i]) || !(half_size_m[i] > 0.0)) {
      throw std::invalid_argument("task-space box: half size " + std::to_string(i) + " must be finite and > 0, got " +
                                  detail::format_number(half_size_m[i]));
    }
  }
  const Eigen::Matrix3d R = X_world_box.linear();
  if (!X_world_box.matrix().allFinite() || !(R.transpose() * R).isIdentity(1e-6) || R.determinant() < 0.0) {
    throw std::invalid_argument("task-space box: X_world_box is not a rigid transform");
  }
}

cv::Mat1b task_space_box_mask(const TaskSpaceBox& box, const CameraModel& camera, const DepthImage& depth) {
  box.validate();
  const Intrinsics& K = camera.intrinsics;
  if (K.width != depth.cols || K.height != depth.rows) {
    throw std::invalid_argument("task-space box: the camera's image is " + std::to_string(K.width) + " x " +
                                std::to_string(K.height) + " px, the depth image " + std::to_string(depth.cols) +
                                " x " + std::to_string(depth.rows));
  }
  // Camera frame straight into the box's: one transform per pixel.
  const Eigen::Isometry3d X_box_camera = box.X_world_box.inverse(Eigen::Isometry) * camera.X_world_camera;
  cv::Mat1b mask(depth.rows, depth.cols, uchar{0});
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      const float z = depth(r, c);
      if (!is_valid_depth(z)) continue;
      const Eigen::Vector3d p = X_box_camera * deproject(K, c, r, z);
      if ((p.array().abs() <= box.half_size_m.array()).all()) mask(r, c) = 255;
    }
  }
  return mask;
}

}  // namespace binpick
