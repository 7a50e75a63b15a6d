#include "binpick/sim/arm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "binpick/sim/cell.hpp"

namespace binpick::sim {
namespace {

int require_id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw ModelError("the model has no " + std::string(mju_type2Str(type)) + " '" + name + "'");
  return id;
}

Eigen::Isometry3d pose(const mjtNum* pos, const mjtNum* mat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    X.translation()[r] = pos[r];
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = mat[3 * r + c];
  }
  return X;
}

constexpr double kFingerStroke_m = 0.0425;  // per finger: the 85 mm opening
constexpr double kCloseOverdrive_m = 0.03;  // a closing command's target past closed (the actuator's ctrlrange allows it)
constexpr double kMinGripForce_n = 20.0;   // 2F-85 datasheet range
constexpr double kMaxGripForce_n = 235.0;

}  // namespace

robot::Joints ready_joints() {
  robot::Joints q;
  q << M_PI, -M_PI_2, M_PI_2, -M_PI_2, -M_PI_2, 0.0;
  return q;
}

Eigen::Isometry3d site_pose(const mjModel*, const mjData* data, int site) {
  return pose(data->site_xpos + 3 * site, data->site_xmat + 9 * site);
}

Eigen::Isometry3d body_pose(const mjData* data, int body) {
  return pose(data->xpos + 3 * body, data->xmat + 9 * body);
}

SimArm::SimArm(mjModel* model, mjData* data, robot::ArmModel arm) : m_(model), d_(data), arm_(std::move(arm)) {
  robot::check_matches_dh(arm_, dh_);
  static const char* kActuators[robot::kNumJoints] = {"shoulder_pan", "shoulder_lift", "elbow",
                                                      "wrist_1", "wrist_2", "wrist_3"};
  for (int i = 0; i < robot::kNumJoints; ++i) {
    const int joint = require_id(m_, mjOBJ_JOINT, arm_.joint_names()[i]);
    joint_qpos_[i] = m_->jnt_qposadr[joint];
    joint_dof_[i] = m_->jnt_dofadr[joint];
    actuator_[i] = require_id(m_, mjOBJ_ACTUATOR, kActuators[i]);
    // A PD servo: force = kp (ctrl - q) - kv qdot (gainprm kp, biasprm 0 -kp -kv).
    const double kp = m_->actuator_gainprm[mjNGAIN * actuator_[i]];
    const double kv = -m_->actuator_biasprm[mjNBIAS * actuator_[i] + 2];
    lead_s_[i] = kp > 0 ? kv / kp : 0.0;
  }
  gripper_actuator_ = require_id(m_, mjOBJ_ACTUATOR, "gripper");
  finger_qpos_[0] = m_->jnt_qposadr[require_id(m_, mjOBJ_JOINT, "finger_left")];
  finger_qpos_[1] = m_->jnt_qposadr[require_id(m_, mjOBJ_JOINT, "finger_right")];
  tcp_site_ = require_id(m_, mjOBJ_SITE, "tcp");
  tool0_body_ = require_id(m_, mjOBJ_BODY, "tool0");
  mj_kinematics(m_, d_);
  X_world_base_ = body_pose(d_, require_id(m_, mjOBJ_BODY, arm_.base_link()));
  X_tool0_tcp_ = body_pose(d_, tool0_body_).inverse() * site_pose(m_, d_, tcp_site_);
}

robot::Joints SimArm::joints() const {
  robot::Joints q;
  for (int i = 0; i < robot::kNumJoints; ++i) q[i] = d_->qpos[joint_qpos_[i]];
  return q;
}

void SimArm::set_joints(const robot::Joints& q) {
  for (int i = 0; i < robot::kNumJoints; ++i) {
    d_->qpos[joint_qpos_[i]] = q[i];
    d_->qvel[joint_dof_[i]] = 0.0;
    d_->ctrl[actuator_[i]] = q[i];
  }
  mj_forward(m_, d_);
}

void SimArm::put_joints(mjData* data, const robot::Joints& q) const {
  for (int i = 0; i < robot::kNumJoints; ++i) data->qpos[joint_qpos_[i]] = q[i];
}

void SimArm::set_target(const robot::Joints& q, const robot::Joints& qdot) {
  for (int i = 0; i < robot::kNumJoints; ++i) d_->ctrl[actuator_[i]] = q[i] + lead_s_[i] * qdot[i];
}

robot::Joints SimArm::target() const {
  robot::Joints q;
  for (int i = 0; i < robot::kNumJoints; ++i) q[i] = d_->ctrl[actuator_[i]];
  return q;
}

Eigen::Isometry3d SimArm::tcp() const { return site_pose(m_, d_, tcp_site_); }

std::vector<robot::Joints> SimArm::solutions(const Eigen::Isometry3d& X_world_tcp) const {
  const Eigen::Isometry3d X_base_tool0 = X_world_base_.inverse() * X_world_tcp * X_tool0_tcp_.inverse();
  const robot::Joints now = joints();
  // Moving the big joints costs more than moving the wrist; the shoulder
  // keeps its branch.
  robot::Joints weights;
  weights << 4.0, 4.0, 4.0, 1.0, 1.0, 1.0;
  return robot::ordered_solutions(dh_, robot::solve_ik(dh_, X_base_tool0, now[5]), now, arm_.limits(), weights);
}

std::optional<robot::Joints> SimArm::solve(const Eigen::Isometry3d& X_world_tcp) const {
  const std::vector<robot::Joints> all = solutions(X_world_tcp);
  if (all.empty()) return std::nullopt;
  return all.front();
}

void SimArm::step() {
  // The UR controller compensates gravity and Coriolis forces; so does this.
  for (int i = 0; i < robot::kNumJoints; ++i) d_->qfrc_applied[joint_dof_[i]] = d_->qfrc_bias[joint_dof_[i]];
  const BoxPrefilter::Scope scope(prefilter_);
  if (sleep_) {
    sleep_->step(d_);
  } else {
    mj_step(m_, d_);
  }
}

void SimArm::move_to(const robot::Joints& q, const ArmLimits& limits, const std::function<void()>& each_step) {
  const robot::Joints start = joints();
  const double distance = (q - start).cwiseAbs().maxCoeff();
  // Minimum jerk: peak speed 1.875 D / T, peak acceleration 5.774 D / T^2.
  const double duration = std::max({1.875 * distance / limits.max_velocity_rad_s,
                                    std::sqrt(5.774 * distance / limits.max_acceleration_rad_s2), 0.05});
  const double dt = m_->opt.timestep;
  const int steps = static_cast<int>(std::ceil(duration / dt));
  for (int k = 1; k <= steps; ++k) {
    const double s = std::min(1.0, k * dt / duration);
    const double blend = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    const double rate = s < 1.0 ? 30.0 * s * s * (1.0 - s) * (1.0 - s) / duration : 0.0;  // d blend / dt
    set_target(start + blend * (q - start), rate * (q - start));
    step();
    if (each_step) each_step();
  }
}

void SimArm::wait(double seconds, const std::function<void()>& each_step) {
  const int steps = static_cast<int>(std::ceil(seconds / m_->opt.timestep));
  for (int k = 0; k < steps; ++k) {
    step();
    if (each_step) each_step();
  }
}

void SimArm::command_gripper(double opening_m, double force_n) {
  if (!(force_n >= kMinGripForce_n && force_n <= kMaxGripForce_n)) {
    throw std::invalid_argument("grip force must be in [20, 235] N (2F-85 class), got " + std::to_string(force_n));
  }
  // Closed (opening 0) aims each finger kCloseOverdrive_m past the other's
  // pad: held by an object of any width, the position error is then large
  // enough that the servo's force is at its limit, as a 2F-85 squeezes with
  // its set force whatever it holds (at kp 20000 N/m, 0.02 m of error is
  // 400 N; without the overdrive a 50 mm box got 175 N of a 200 N setting).
  const double per_finger = opening_m <= 0.0 ? kFingerStroke_m + kCloseOverdrive_m
                                             : std::clamp(kFingerStroke_m - 0.5 * opening_m, 0.0, kFingerStroke_m);
  d_->ctrl[gripper_actuator_] = per_finger;
  // The force limit sets the grip force (MuJoCo reads it every step). The
  // drive moves both fingers (the right one through the joint equality), so
  // by virtual work a drive force F squeezes the object with F / 2 from each
  // side: the 2F-85's grip force is the squeeze, so the drive gets twice it.
  m_->actuator_forcerange[2 * gripper_actuator_] = -2.0 * force_n;
  m_->actuator_forcerange[2 * gripper_actuator_ + 1] = 2.0 * force_n;
}

double SimArm::gripper_opening() const {
  return 2.0 * kFingerStroke_m - d_->qpos[finger_qpos_[0]] - d_->qpos[finger_qpos_[1]];
}

}  // namespace binpick::sim
