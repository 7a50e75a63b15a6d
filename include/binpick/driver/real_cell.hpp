// What the pick loop (trial::run_clear) needs on a real cell beyond the
// clients: a referee that asks the gripper and the operator what happened,
// guards that check every target before anything is sent and turn a fault
// into a safe stop, a dry run that moves nothing, and a log of every command.
//
// The guards: SafeArm and SafeGripper sit between the attempt and the
// driver's Arm and Gripper. A target outside the task-space box (or off the
// way to home) never reaches a socket: reachable() says no (the attempt then
// tries another grasp), and a motion to it is refused as a fault (a lift or
// a carry of the attempt's own: the run stops rather than go on from there).
// The first fault (an exception from the arm or the gripper: a protective or
// emergency stop, an unexpected safety or robot mode, a lost or stale RTDE
// stream, a gripper fault) is latched: its on_fault action runs once (stopj
// on the controller), and from then on nothing is sent: every motion returns
// kUnreachable at once, so the attempt ends, the referee's failure() names
// the fault, the attempt is recorded as `error` and run_clear ends the run.
#pragma once

#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "binpick/core/camera.hpp"
#include "binpick/core/roi.hpp"
#include "binpick/driver/arm.hpp"
#include "binpick/robot/kinematics.hpp"
#include "binpick/trial/attempt.hpp"

namespace binpick::driver {

/// The task-space's floor rectangle seen by `camera`: the region the
/// planner works in (as the simulated cell's, which marks the floor).
RegionOfInterest task_space_roi(const CameraModel& camera, const trial::Workspace& workspace);

/// A timestamped log of every command sent and every state change: the
/// results folder's driver.log. Each entry is "<UTC time> <kind>: <text>",
/// a text of several lines indented under it. Thread-safe.
class CommandLog {
 public:
  /// `mirror` (optional) gets each entry as it is added (the terminal).
  explicit CommandLog(std::ostream* mirror = nullptr) : mirror_(mirror) {}
  void add(const std::string& kind, const std::string& text);
  std::string text() const;
  /// The entries of one kind ("urscript", "gripper", "fault", ...), texts only.
  std::vector<std::string> of_kind(const std::string& kind) const;

 private:
  mutable std::mutex mutex_;
  std::ostream* mirror_;
  std::vector<std::pair<std::string, std::string>> entries_;  ///< kind, line
  std::string text_;
};

/// The first fault of a run.
class FaultLatch {
 public:
  /// Records `why` if nothing was recorded before; returns whether it was
  /// the first.
  bool raise(const std::string& why);
  bool raised() const { return !reason_.empty(); }
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

/// Where targets may be: the task-space box (its floor area, from its floor
/// to `height_m` above it), and the way down to home over the drop box (the
/// home TCP's position, or straight above it up to the box's top).
struct TargetBox {
  trial::Workspace workspace;
  double height_m = 0.5;  ///< above workspace.floor_z_m
  Eigen::Vector3d home_m = Eigen::Vector3d::Zero();  ///< the home TCP, world
  double margin_m = 0.01;
  /// Empty when `p` (world) may be a target, else why not.
  std::string refuses(const Eigen::Vector3d& p) const;
};

class SafeArm final : public trial::Arm {
 public:
  /// All referenced objects must outlive it. `on_fault` runs once, after the
  /// first fault is latched (errors it throws are logged and swallowed).
  SafeArm(trial::Arm& inner, TargetBox box, FaultLatch& faults, CommandLog& log, std::function<void()> on_fault = {});
  bool reachable(const Eigen::Isometry3d& X_world_tcp) const override;
  trial::MotionStatus move_to(const Eigen::Isometry3d& X_world_tcp) override;
  trial::MotionStatus move_linear(const Eigen::Isometry3d& X_world_tcp, double force_limit_n,
                                  trial::ContactReport* contact) override;
  trial::MotionStatus move_home() override;
  Eigen::Isometry3d home_tcp() const override { return home_; }
  Eigen::Isometry3d tcp() const override;
  /// Latches `why` as the fault and stops (on_fault), once.
  void fault(const std::string& why) const;

 private:
  template <class Call>
  trial::MotionStatus guarded(const char* what, Call call);
  trial::Arm& inner_;
  TargetBox box_;
  FaultLatch& faults_;
  CommandLog& log_;
  std::function<void()> on_fault_;
  Eigen::Isometry3d home_;
  mutable Eigen::Isometry3d last_tcp_;
};

class SafeGripper final : public trial::Gripper {
 public:
  /// `check` (optional) runs after each motion: a non-empty text is a fault
  /// (e.g. the 2F-85 out of activation, or a fault code). On a fault,
  /// `arm.fault()` stops the arm too and writes the fault to the arm's log.
  SafeGripper(trial::Gripper& inner, const SafeArm& arm, FaultLatch& faults,
              std::function<std::string()> check = {});
  void open(double opening_m) override;
  void close(double force_n) override;
  double opening() const override;
  bool holding() const override;
  double max_opening() const override { return inner_.max_opening(); }

 private:
  template <class Call>
  void guarded(const char* what, Call call);
  trial::Gripper& inner_;
  const SafeArm& arm_;
  FaultLatch& faults_;
  std::function<std::string()> check_;
};

/// The referee of a real cell, which cannot see the objects: it knows how
/// many the operator put in the task-space (named as the operator likes),
/// believes the gripper's object detection (GET OBJ) for what is held, and
/// when a held object is let go asks where it went: the drop box (the
/// default when the arm is at home), back in the task-space (the default
/// anywhere else), or outside the cell.
class RealReferee final : public trial::Referee {
 public:
  enum class Where { kDropBox, kTaskSpace, kOutside };
  /// Asked with the object and the default; empty: unattended, the default
  /// is taken (the gripper's word alone).
  using Ask = std::function<Where(const std::string& object, Where suggested)>;
  /// `clock` gives the cell's time [s] (the controller's timestamp).
  RealReferee(std::vector<std::string> objects, const trial::Gripper& gripper, const trial::Arm& arm,
              const FaultLatch& faults, CommandLog& log, Ask ask, std::function<double()> clock);

  std::vector<trial::ObjectView> objects() const override;
  std::string object_near(const Eigen::Vector3d&) const override { return ""; }
  void wait(double seconds) override;
  std::string failure() override { return faults_.reason(); }
  double time_s() const override { return clock_(); }
  /// Objects in the task-space, as objects() has them now.
  int remaining() const {
    update();
    return static_cast<int>(in_task_space_.size());
  }

 private:
  void update() const;
  const trial::Gripper& gripper_;
  const trial::Arm& arm_;
  const FaultLatch& faults_;
  CommandLog& log_;
  Ask ask_;
  std::function<double()> clock_;
  mutable std::vector<std::string> in_task_space_;
  mutable std::string held_;
  mutable std::vector<std::pair<std::string, Where>> gone_;
};

/// "drop box", "task-space", "outside".
const char* to_string(RealReferee::Where where);
/// Asks at a terminal: "Where did <object> go? [d]rop box, [t]ask-space,
/// [o]utside (Enter: drop box): ", reading a line from `in` (an end of
/// input or an unknown answer: asked again up to 3 times, then the default).
RealReferee::Ask terminal_prompt(std::istream& in, std::ostream& out);

/// A dry run's arm: solves and writes every program the real arm would send
/// (movej_program, linear_program) to the log, and "arrives" at once without
/// sending anything; it starts at `start`.
class DryArm final : public trial::Arm {
 public:
  DryArm(const robot::ArmModel& model, const ArmConfig& config, const robot::Joints& start, CommandLog& log);
  bool reachable(const Eigen::Isometry3d& X_world_tcp) const override;
  trial::MotionStatus move_to(const Eigen::Isometry3d& X_world_tcp) override;
  trial::MotionStatus move_linear(const Eigen::Isometry3d& X_world_tcp, double force_limit_n,
                                  trial::ContactReport* contact) override;
  trial::MotionStatus move_home() override;
  Eigen::Isometry3d home_tcp() const override;
  Eigen::Isometry3d tcp() const override;
  /// The programs it would have sent, in order.
  const std::vector<std::string>& programs() const { return programs_; }

 private:
  Eigen::Isometry3d forward(const robot::Joints& q) const;
  const robot::ArmModel& model_;
  ArmConfig config_;
  robot::Joints q_;
  CommandLog& log_;
  std::vector<std::string> programs_;
};

/// A dry run's gripper: logs the URCap lines it would send, and holds after
/// every close (so that the dry run prints the whole pick's programs).
class DryGripper final : public trial::Gripper {
 public:
  DryGripper(double speed_m_s, CommandLog& log) : speed_m_s_(speed_m_s), log_(log) {}
  void open(double opening_m) override;
  void close(double force_n) override;
  double opening() const override { return opening_m_; }
  bool holding() const override { return holding_; }
  double max_opening() const override;

 private:
  double speed_m_s_;
  CommandLog& log_;
  double opening_m_ = 0.085;
  bool holding_ = false;
};

}  // namespace binpick::driver
