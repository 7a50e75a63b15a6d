// The robot's task-space as a box in the world, for a camera that looks into
// a tote at an angle.
//
// An image polygon suits a camera looking straight down; seen at an angle, a
// tote's walls and rims fall inside any polygon around its floor. A box in
// the world tells them apart by where each pixel's point is: a pixel is in
// the task-space when the point its depth back-projects to (through the
// camera's intrinsics and X_world_camera) lies inside the box. Give the box
// inside the tote's inner faces and below nothing but air, and the walls and
// rims are never in the region; the background plane (core/background) is
// then fitted to the floor alone.
#pragma once

#include <array>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "binpick/core/camera.hpp"
#include "binpick/core/depth_image.hpp"

namespace binpick {

/// An oriented box in the world: the frame B of its centre and axes, and its
/// half sizes along them [m].
struct TaskSpaceBox {
  Eigen::Isometry3d X_world_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Zero();  ///< each > 0

  /// tote()'s defaults: the box reaches 0.3 m above the floor (a pile above
  /// the rim is still in it), stays 1 cm inside the walls (their depth noise
  /// and the gripper's clearance) and 3 cm under the floor (its noise).
  static constexpr double kToteHeight_m = 0.3;
  static constexpr double kToteInset_m = 0.01;
  static constexpr double kToteBelow_m = 0.03;

  /// The axis-aligned box with corners `min_world` and `max_world` [m, W].
  /// Throws std::invalid_argument naming the axis when a coordinate is not
  /// finite or min is not below max.
  static TaskSpaceBox axis_aligned(const Eigen::Vector3d& min_world, const Eigen::Vector3d& max_world);

  /// A tote's inner rectangle: its four floor corners in order around it
  /// [m, W]. The box spans the rectangle shrunk by `inset_m` on every side,
  /// from `below_m` under the floor (its depth noise) to `height_m` above it
  /// (along the rectangle's normal that points to the side of `up_world`).
  /// Throws std::invalid_argument when the corners are not finite, not a
  /// rectangle (sides within 1 % of parallel and right angles, corners
  /// within 1 % of its size of one plane), or the inset leaves nothing.
  static TaskSpaceBox tote(const std::array<Eigen::Vector3d, 4>& corners_world, double height_m,
                           double inset_m, double below_m = kToteBelow_m,
                           const Eigen::Vector3d& up_world = Eigen::Vector3d::UnitZ());

  /// Whether a world point lies inside the box (faces included).
  bool contains(const Eigen::Vector3d& p_world) const;
  /// Throws std::invalid_argument when a half size is not finite and > 0 or
  /// the pose is not a rigid transform.
  void validate() const;
};

/// The box as a task-space mask of the depth image: 255 where the pixel's
/// back-projected point lies inside the box, 0 elsewhere and at invalid
/// pixels. Throws std::invalid_argument when the camera's image size differs
/// from the depth's or the box is invalid.
cv::Mat1b task_space_box_mask(const TaskSpaceBox& box, const CameraModel& camera, const DepthImage& depth);

}  // namespace binpick
