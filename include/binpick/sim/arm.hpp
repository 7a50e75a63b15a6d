// The simulated UR5 and its gripper: joint-space moves on the PD servos,
// with gravity compensated as the real controller does, and the gripper's
// position / force drive.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "binpick/robot/kinematics.hpp"
#include "binpick/robot/ur_ik.hpp"
#include "binpick/sim/box_prefilter.hpp"
#include "binpick/sim/sleep.hpp"

namespace binpick::sim {

/// Motion limits of the simulated arm, per joint.
struct ArmLimits {
  double max_velocity_rad_s = 3.14;       ///< UR5: 180 deg/s, (0, 3.15]
  double max_acceleration_rad_s2 = 5.0;   ///< about 3 m/s^2 at the TCP at full reach, (0, 40]
};

/// The arm's ready pose over the task-space: UR's home turned half a turn
/// about the base (which faces +x in the cell), the tool pointing down, the
/// elbow up. Moves start from it so IK keeps to that branch.
robot::Joints ready_joints();

/// Drives one arm in one simulation. Needs the joints, actuators and sites of
/// models/ur5 and models/gripper (names as there); throws ModelError
/// otherwise.
class SimArm {
 public:
  /// `model` stays owned by the caller; the gripper's force limit is set in it.
  SimArm(mjModel* model, mjData* data, robot::ArmModel arm);

  /// The arm's joint angles now.
  robot::Joints joints() const;
  /// Puts the arm at q at rest and aims the servos there (no physics).
  void set_joints(const robot::Joints& q);
  /// Writes q into another mjData's joint positions (of the same model).
  void put_joints(mjData* data, const robot::Joints& q) const;
  /// The TCP (between the pads, z along the approach) in the world.
  Eigen::Isometry3d tcp() const;
  /// The arm's base (base_link) in the world.
  const Eigen::Isometry3d& world_to_base() const { return X_world_base_; }
  /// X_tool0_tcp, fixed by the gripper's geometry.
  const Eigen::Isometry3d& tool0_to_tcp() const { return X_tool0_tcp_; }
  /// The joint angles that put the TCP at X_world_tcp within the limits:
  /// solutions().front(); nullopt when unreachable.
  std::optional<robot::Joints> solve(const Eigen::Isometry3d& X_world_tcp) const;
  /// Every joint solution for X_world_tcp within the limits, those in the
  /// shoulder's current branch first, each group nearest the current joints
  /// first (robot::ordered_solutions, the big joints weighted 4x); empty
  /// when unreachable.
  std::vector<robot::Joints> solutions(const Eigen::Isometry3d& X_world_tcp) const;

  /// Moves to q along a minimum-jerk path timed by `limits`, stepping the
  /// physics; `each_step` runs after every step.
  void move_to(const robot::Joints& q, const ArmLimits& limits, const std::function<void()>& each_step = {});
  /// Aims the servos at q moving at qdot (no stepping): for motions driven
  /// step by step. The velocity is fed forward (the target leads by
  /// kv / kp x qdot), so the servos' damping does not make the arm lag the
  /// path, as a UR's controller does not.
  void set_target(const robot::Joints& q, const robot::Joints& qdot = robot::Joints::Zero());
  /// Where the servos aim now [rad] (the velocity lead included).
  robot::Joints target() const;
  /// Aims the servos where the joints are now (stops a motion).
  void hold() { set_target(joints()); }
  /// Steps the physics for `seconds` with the servos held.
  void wait(double seconds, const std::function<void()>& each_step = {});
  /// Commands the gripper: opening between the pads [m] (clamped to
  /// [0, 0.085]), grip force limit [N] in [20, 235] (throws
  /// std::invalid_argument otherwise).
  void command_gripper(double opening_m, double force_n);
  /// The pads' current opening [m].
  double gripper_opening() const;
  /// One physics step with gravity compensation on the arm.
  void step();
  /// Steps through `sleep` (objects at rest leave the physics) instead of
  /// mj_step; nullptr: plain mj_step. Not owned.
  void set_sleep(Sleep* sleep) { sleep_ = sleep; }
  /// Steps with `filter` in front of MuJoCo's convex collision tests (the
  /// same contacts, fewer tests); nullptr: none. Not owned.
  void set_prefilter(const BoxPrefilter* filter) { prefilter_ = filter; }

  const robot::ArmModel& arm() const { return arm_; }

 private:
  mjModel* m_;
  mjData* d_;
  Sleep* sleep_ = nullptr;
  const BoxPrefilter* prefilter_ = nullptr;
  robot::ArmModel arm_;
  robot::UrDh dh_;
  int joint_qpos_[robot::kNumJoints];
  int joint_dof_[robot::kNumJoints];
  int actuator_[robot::kNumJoints];
  double lead_s_[robot::kNumJoints];  ///< kv / kp of each servo
  int gripper_actuator_;
  int finger_qpos_[2];
  int tcp_site_;
  int tool0_body_;
  Eigen::Isometry3d X_world_base_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_tool0_tcp_ = Eigen::Isometry3d::Identity();
};

/// Pose of site `site` in the world.
Eigen::Isometry3d site_pose(const mjModel* model, const mjData* data, int site);
/// Pose of body `body` in the world.
Eigen::Isometry3d body_pose(const mjData* data, int body);

}  // namespace binpick::sim
