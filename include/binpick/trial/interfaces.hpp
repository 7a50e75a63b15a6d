// The small interfaces one pick attempt is written against. The simulated
// cell implements them (binpick::sim), and so does the real cell's driver: the
// same attempt runs on both.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "binpick/core/camera.hpp"
#include "binpick/core/depth_image.hpp"
#include "binpick/core/planner.hpp"
#include "binpick/core/roi.hpp"

namespace binpick::trial {

/// One depth frame with what the planner needs to use it.
struct DepthFrame {
  DepthImage depth;                                          ///< metres; 0 invalid
  CameraModel camera;                                        ///< intrinsics and X_world_camera
  RegionOfInterest roi;                                      ///< the task-space in the image
};

class DepthSource {
 public:
  virtual ~DepthSource() = default;
  /// A fresh frame of the task-space (the arm out of view). Throws
  /// std::runtime_error when the sensor fails.
  virtual DepthFrame capture() = 0;
};

/// What chooses the grasps of an attempt. The attempt plans with
/// binpick::plan() on the depth frame unless the cell has another planner:
/// the simulation's oracle (sim/oracle.hpp), which reads the true scene.
class GraspPlanner {
 public:
  virtual ~GraspPlanner() = default;
  /// Ranked grasps for the scene seen in `frame`, as binpick::plan() returns
  /// them (best first, at most config.top_n).
  virtual PlanResult plan(const PlanConfig& config, const DepthFrame& frame, std::uint64_t seed) = 0;
};

/// How a motion ended.
enum class MotionStatus {
  kDone,
  kUnreachable,  ///< no joint solution for the target: nothing moved
  kContact,      ///< a guarded move stopped on contact (the force limit was exceeded)
};

/// What stopped a guarded move.
struct ContactReport {
  bool with_environment = false;  ///< the bin, the table or the ground (not an object)
  double force_n = 0.0;
  std::string what;               ///< readable: the bodies in contact
};

class Arm {
 public:
  virtual ~Arm() = default;
  /// Whether X_world_tcp has a joint solution near the current joints.
  virtual bool reachable(const Eigen::Isometry3d& X_world_tcp) const = 0;
  /// Empty when some joint solution for X_world_tcp keeps the arm and the
  /// gripper's body out of the cell's fixed geometry (the bin, the table,
  /// the stand: what a real cell's collision model holds, never the
  /// objects; the fingers are the attempt's footprint check's),
  /// or when the cell has no such model; otherwise what of the nearest
  /// solution would be in what ("upper_arm_link_1 in bin_wall_near, 12 mm").
  /// move_to() takes the nearest clear solution.
  virtual std::string meets_cell(const Eigen::Isometry3d& X_world_tcp) const {
    (void)X_world_tcp;
    return {};
  }
  /// Joint-space move to X_world_tcp (free motion through the air).
  virtual MotionStatus move_to(const Eigen::Isometry3d& X_world_tcp) = 0;
  /// Straight-line TCP move to X_world_tcp that stops when the contact force
  /// on the gripper exceeds `force_limit_n`; `contact` says what it touched.
  virtual MotionStatus move_linear(const Eigen::Isometry3d& X_world_tcp, double force_limit_n,
                                   ContactReport* contact) = 0;
  /// Moves to the pose where the arm is out of the camera's view (over the
  /// drop box).
  virtual MotionStatus move_home() = 0;
  /// The TCP's pose at home, world.
  virtual Eigen::Isometry3d home_tcp() const = 0;
  virtual Eigen::Isometry3d tcp() const = 0;
};

class Gripper {
 public:
  virtual ~Gripper() = default;
  /// Opens to `opening_m` (clamped to the stroke) and waits until there.
  virtual void open(double opening_m) = 0;
  /// Closes with the force limit and waits until the fingers stop.
  virtual void close(double force_n) = 0;
  /// The opening between the pads now [m].
  virtual double opening() const = 0;
  /// Whether the fingers stopped on something (the 2F-85's object-detection
  /// status): closed but not fully.
  virtual bool holding() const = 0;
  virtual double max_opening() const = 0;
};

/// Where the cell's fixed obstacles are, for the checks before a move.
struct Workspace {
  Eigen::Vector3d task_centre_m = Eigen::Vector3d(0.45, 0, 0);  ///< centre of the task-space floor, world
  Eigen::Vector2d task_half_extent_m = Eigen::Vector2d(0.2, 0.3);  ///< x, y
  bool walls = true;              ///< a bin: walls around the task-space
  double wall_height_m = 0.15;    ///< rim above the floor
  double floor_z_m = 0.0;         ///< the surface objects rest on
};

}  // namespace binpick::trial
