// One pick attempt: depth frame -> plan -> grasp in the world -> checks ->
// above the grasp, down along the approach, close, lift, carry, release.
// Written once against trial/interfaces.hpp; a Referee (the simulator's
// physics, or a person at the real cell) says what happened to the objects.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "binpick/core/planner.hpp"
#include "binpick/trial/interfaces.hpp"
#include "binpick/trial/record.hpp"

namespace binpick::trial {

/// The motion of an attempt, in metres, newtons and seconds.
struct AttemptConfig {
  double approach_height_m = 0.12;   ///< pre-grasp: this far above the grasp along -approach, [0.02, 0.5]
  double lift_height_m = 0.30;       ///< lift the TCP at least to this height above the floor, [0.05, 1];
                                     ///< in a bin also until an object hanging from the fingers clears the rim
  /// The squeeze of each finger [N], [20, 235]; the 2F-85's range. 50 N: what the
  /// cell applied before its drive force was doubled to mean the squeeze
  /// (README: choices); at 100 N the light objects sink into the pads.
  double grip_force_n = 50.0;
  bool open_fully = true;            ///< open to the full stroke before the descent (else the planned opening + margin)
  double opening_margin_m = 0.02;    ///< open this much wider than the planned opening, [0, 0.1]
  double max_opening_m = 0.085;      ///< the gripper's stroke [m], (0, 1]
  /// The guarded descent stops above this contact force, (0, 1000]. Stopped
  /// on the bin or the table: a collision. Stopped on an object with the
  /// fingertips still above the palm point: a collision (the fingers landed
  /// on it); deeper, the gripper closes where it stopped.
  double descent_force_limit_n = 60;
  double floor_clearance_m = 0.008;  ///< lowest TCP height above the floor, [0, 0.1]
  double wall_clearance_m = 0.005;   ///< footprint kept this far inside the walls, [0, 0.1]
  double finger_thickness_m = 0.012; ///< finger extent along the closing direction, (0, 0.05]
  double finger_width_m = 0.022;     ///< finger extent across it, (0, 0.1]
  double tip_below_tcp_m = 0.006;    ///< the fingertips (the lower pads' edge) below the TCP, [0, 0.05]
  double min_finger_depth_m = 0.015; ///< fingertips at least this far below the palm point, [0, 0.1]
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// The objects as the referee sees them (simulation: from the physics).
struct ObjectView {
  std::string name;
  bool in_task_space = false;  ///< resting in the task-space (inside the bin or over the table area)
  bool in_drop_box = false;
  bool in_gripper = false;     ///< touching both fingers, or lifted clear of the task-space in the gripper
  bool finite = true;
  /// Its centre of mass in the world [m]; NaN where the referee cannot see it.
  Eigen::Vector3d position_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

class Referee {
 public:
  virtual ~Referee() = default;
  virtual std::vector<ObjectView> objects() const = 0;
  /// The object under a point in the world (or beside it, within 2 cm):
  /// what a grasp aimed at; "" when none.
  virtual std::string object_near(const Eigen::Vector3d& point_world) const = 0;
  /// Lets time pass with the arm still (objects settle, a released object falls).
  virtual void wait(double seconds) = 0;
  /// A simulation failure since the last call ("" when none): NaN, contact
  /// buffer overflow, a MuJoCo warning.
  virtual std::string failure() = 0;
  /// Simulated (or wall) time now [s].
  virtual double time_s() const = 0;
  /// A picked object leaves the cell for good (the drop box is emptied, as
  /// on a real cell between picks), and so does one that stayed in the
  /// opened fingers (an operator takes it out of the gripper): the
  /// simulation takes it out of the physics; a real cell's referee does
  /// nothing.
  virtual void take_out(const std::string& object) { (void)object; }
};

/// Everything the attempt drives.
struct Cell {
  DepthSource* depth = nullptr;
  Arm* arm = nullptr;
  Gripper* gripper = nullptr;
  Referee* referee = nullptr;
  GraspPlanner* planner = nullptr;  ///< nullptr: binpick::plan() on the depth frame
  Workspace workspace;
};

/// The waypoints of a grasp: TCP poses in the world, z along the approach,
/// x along the closing direction.
struct GraspMotion {
  Eigen::Isometry3d pre_grasp = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
  double opening_m = 0.0;
  double finger_depth_m = 0.0;  ///< how far the TCP goes below the palm point
};
/// Waypoints for `grasp`: the TCP goes to the palm point plus the finger depth
/// (at least min_finger_depth_m), never below floor_clearance_m; its yaw is
/// turned by half a turn when that keeps the wrist nearer `current_yaw_rad`
/// (a parallel gripper is symmetric).
GraspMotion grasp_motion(const Grasp& grasp, const AttemptConfig& config, const Workspace& workspace,
                         double current_yaw_rad);

/// Whether the fingers' footprint at the grasp (opened to opening_m) stays
/// inside the bin walls; always true without walls. `why` says which corner
/// and wall when not.
bool footprint_clear(const GraspMotion& motion, const AttemptConfig& config, const Workspace& workspace,
                     std::string* why);

/// What plan() is called with for the next attempt (the K to use, the seed).
struct AttemptPlan {
  PlanConfig config;
  std::uint64_t seed = 0;
  std::string method;  ///< the name logged as the planner; empty: to_string(config.planner)
  /// Grasps whose palm point is within avoid_radius_m (in the plane) of one
  /// of these world points are tried after all the others (a failure memory,
  /// see FailureMemory): another grasp first, the same one when none other
  /// passes the checks.
  std::vector<Eigen::Vector2d> avoid_xy_m;
  double avoid_radius_m = 0.0;
};

/// Runs one attempt. `on_plan` (optional) sees the frame and the plan result,
/// e.g. to draw the stages. Never throws for expected outcomes; a failure of
/// the simulation is reported as Outcome::kError.
AttemptRecord run_attempt(Cell& cell, const AttemptPlan& plan, const AttemptConfig& config, int attempt_number,
                          const std::function<void(const DepthFrame&, const PlanResult&)>& on_plan = {});

}  // namespace binpick::trial
