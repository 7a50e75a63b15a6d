#include "binpick/driver/real_cell.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <thread>

#include "binpick/driver/robotiq.hpp"
#include "binpick/robot/ur_ik.hpp"

namespace binpick::driver {
namespace {

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return text;
}

std::string metres(const Eigen::Vector3d& p) {
  char text[80];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f) m", p.x(), p.y(), p.z());
  return text;
}

}  // namespace

RegionOfInterest task_space_roi(const CameraModel& camera, const trial::Workspace& ws) {
  const Eigen::Isometry3d X_camera_world = camera.X_world_camera.inverse();
  RegionOfInterest roi;
  for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const Eigen::Vector3d corner(ws.task_centre_m.x() + sx * ws.task_half_extent_m.x(),
                                 ws.task_centre_m.y() + sy * ws.task_half_extent_m.y(), ws.floor_z_m);
    roi.polygon.push_back(project(camera.intrinsics, X_camera_world * corner));
  }
  return roi;
}

// --- CommandLog ---

void CommandLog::add(const std::string& kind, const std::string& text) {
  std::string body = text;
  while (!body.empty() && body.back() == '\n') body.pop_back();
  std::string indented;
  for (std::size_t at = 0; at <= body.size();) {
    const std::size_t end = body.find('\n', at);
    const std::string line = body.substr(at, end == std::string::npos ? std::string::npos : end - at);
    indented += indented.empty() ? line : "\n    " + line;
    if (end == std::string::npos) break;
    at = end + 1;
  }
  const std::string entry = utc_now() + " " + kind + ": " + indented + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.emplace_back(kind, text);
  text_ += entry;
  if (mirror_) *mirror_ << entry << std::flush;
}

std::string CommandLog::text() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return text_;
}

std::vector<std::string> CommandLog::of_kind(const std::string& kind) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [k, t] : entries_)
    if (k == kind) out.push_back(t);
  return out;
}

// --- FaultLatch ---

bool FaultLatch::raise(const std::string& why) {
  if (!reason_.empty()) return false;
  reason_ = why.empty() ? "a fault" : why;
  return true;
}

// --- TargetBox ---

std::string TargetBox::refuses(const Eigen::Vector3d& p) const {
  if (!p.allFinite()) return "a non-finite target";
  const Eigen::Vector2d d = (p.head<2>() - workspace.task_centre_m.head<2>()).cwiseAbs();
  const double lo = workspace.floor_z_m - margin_m, hi = workspace.floor_z_m + height_m + margin_m;
  const bool inside = d.x() <= workspace.task_half_extent_m.x() + margin_m &&
                      d.y() <= workspace.task_half_extent_m.y() + margin_m && p.z() >= lo && p.z() <= hi;
  if (inside) return "";
  const bool over_home = (p.head<2>() - home_m.head<2>()).norm() <= margin_m && p.z() >= home_m.z() - margin_m &&
                         p.z() <= std::max(hi, home_m.z() + margin_m);
  if (over_home) return "";
  return "the target " + metres(p) + " is outside the task-space box and off the way to home";
}

// --- SafeArm ---

SafeArm::SafeArm(trial::Arm& inner, TargetBox box, FaultLatch& faults, CommandLog& log, std::function<void()> on_fault)
    : inner_(inner), box_(std::move(box)), faults_(faults), log_(log), on_fault_(std::move(on_fault)) {
  home_ = inner_.home_tcp();
  box_.home_m = home_.translation();
  try {
    last_tcp_ = inner_.tcp();
  } catch (const std::exception& e) {
    last_tcp_ = home_;
    fault(std::string("arm: ") + e.what());
  }
}

void SafeArm::fault(const std::string& why) const {
  if (!faults_.raise(why)) return;
  log_.add("fault", why + "; nothing more is sent");
  if (on_fault_) {
    try {
      on_fault_();
    } catch (const std::exception& e) {
      log_.add("fault", std::string("the stop after the fault failed too: ") + e.what());
    }
  }
}

template <class Call>
trial::MotionStatus SafeArm::guarded(const char* what, Call call) {
  if (faults_.raised()) return trial::MotionStatus::kUnreachable;
  try {
    const trial::MotionStatus s = call();
    last_tcp_ = inner_.tcp();
    return s;
  } catch (const std::exception& e) {
    // driver::Arm's own errors say "arm: <motion>: ..."; a connection's name its endpoint.
    const std::string message = e.what();
    fault(message.rfind("arm: ", 0) == 0 ? message : std::string(what) + ": " + message);
    return trial::MotionStatus::kUnreachable;
  }
}

bool SafeArm::reachable(const Eigen::Isometry3d& X) const {
  if (faults_.raised() || !box_.refuses(X.translation()).empty()) return false;
  try {
    return inner_.reachable(X);
  } catch (const std::exception& e) {
    fault(std::string("arm: ") + e.what());
    return false;
  }
}

trial::MotionStatus SafeArm::move_to(const Eigen::Isometry3d& X) {
  if (faults_.raised()) return trial::MotionStatus::kUnreachable;
  if (const std::string why = box_.refuses(X.translation()); !why.empty()) {
    // Not sent. The attempt has checked its grasp with reachable(), so a
    // refusal here is a waypoint of its own (a lift, the carry): the arm
    // may be down in the bin, and what the attempt does next is not safe.
    fault("arm: move_to refused: " + why);
    return trial::MotionStatus::kUnreachable;
  }
  return guarded("arm: move_to", [&] { return inner_.move_to(X); });
}

trial::MotionStatus SafeArm::move_linear(const Eigen::Isometry3d& X, double force_limit_n,
                                         trial::ContactReport* contact) {
  if (faults_.raised()) return trial::MotionStatus::kUnreachable;
  if (const std::string why = box_.refuses(X.translation()); !why.empty()) {
    fault("arm: move_linear refused: " + why);
    return trial::MotionStatus::kUnreachable;
  }
  return guarded("arm: move_linear", [&] { return inner_.move_linear(X, force_limit_n, contact); });
}

trial::MotionStatus SafeArm::move_home() {
  return guarded("arm: move_home", [&] { return inner_.move_home(); });
}

Eigen::Isometry3d SafeArm::tcp() const {
  if (faults_.raised()) return last_tcp_;
  try {
    last_tcp_ = inner_.tcp();
  } catch (const std::exception& e) {
    fault(std::string("arm: ") + e.what());
  }
  return last_tcp_;
}

// --- SafeGripper ---

SafeGripper::SafeGripper(trial::Gripper& inner, const SafeArm& arm, FaultLatch& faults,
                         std::function<std::string()> check)
    : inner_(inner), arm_(arm), faults_(faults), check_(std::move(check)) {}

template <class Call>
void SafeGripper::guarded(const char* what, Call call) {
  if (faults_.raised()) return;
  try {
    call();
    if (check_) {
      const std::string why = check_();
      if (!why.empty()) arm_.fault(std::string(what) + ": " + why);
    }
  } catch (const std::exception& e) {
    std::string why = std::string(what) + ": " + e.what();
    if (check_) {
      try {
        const std::string status = check_();
        if (!status.empty()) why += " (" + status + ")";
      } catch (const std::exception&) {
        // the status cannot be read either: the message above says enough
      }
    }
    arm_.fault(why);
  }
}

void SafeGripper::open(double opening_m) {
  guarded("gripper: open", [&] { inner_.open(opening_m); });
}

void SafeGripper::close(double force_n) {
  guarded("gripper: close", [&] { inner_.close(force_n); });
}

double SafeGripper::opening() const { return inner_.opening(); }

bool SafeGripper::holding() const {
  if (faults_.raised()) return false;
  try {
    return inner_.holding();
  } catch (const std::exception& e) {
    arm_.fault(std::string("gripper: ") + e.what());
    return false;
  }
}

// --- RealReferee ---

const char* to_string(RealReferee::Where where) {
  switch (where) {
    case RealReferee::Where::kDropBox: return "drop box";
    case RealReferee::Where::kTaskSpace: return "task-space";
    case RealReferee::Where::kOutside: return "outside";
  }
  return "?";
}

RealReferee::RealReferee(std::vector<std::string> objects, const trial::Gripper& gripper, const trial::Arm& arm,
                         const FaultLatch& faults, CommandLog& log, Ask ask, std::function<double()> clock)
    : gripper_(gripper), arm_(arm), faults_(faults), log_(log), ask_(std::move(ask)), clock_(std::move(clock)),
      in_task_space_(std::move(objects)) {}

void RealReferee::update() const {
  if (faults_.raised()) return;
  const bool holding = gripper_.holding();
  if (holding && held_.empty() && !in_task_space_.empty()) {
    // The gripper cannot say which object it holds: the first in the list.
    held_ = in_task_space_.front();
    in_task_space_.erase(in_task_space_.begin());
    log_.add("referee", "the gripper holds an object (GET OBJ 2): counted as " + held_);
  } else if (!holding && !held_.empty()) {
    const double from_home = (arm_.tcp().translation() - arm_.home_tcp().translation()).norm();
    const Where suggested = from_home < 0.03 ? Where::kDropBox : Where::kTaskSpace;
    const Where where = ask_ ? ask_(held_, suggested) : suggested;
    log_.add("referee", held_ + " is no longer held" + (from_home < 0.03 ? " (at home)" : " (away from home)") +
                            ": it went to the " + to_string(where) + (ask_ ? " (the operator)" : " (unattended)"));
    if (where == Where::kTaskSpace)
      in_task_space_.push_back(held_);
    else
      gone_.emplace_back(held_, where);
    held_.clear();
  }
}

std::vector<trial::ObjectView> RealReferee::objects() const {
  update();
  std::vector<trial::ObjectView> out;
  for (const auto& name : in_task_space_) {
    trial::ObjectView v;
    v.name = name;
    v.in_task_space = true;
    out.push_back(v);
  }
  if (!held_.empty()) {
    trial::ObjectView v;
    v.name = held_;
    v.in_gripper = true;
    out.push_back(v);
  }
  for (const auto& [name, where] : gone_) {
    trial::ObjectView v;
    v.name = name;
    v.in_drop_box = where == Where::kDropBox;
    out.push_back(v);
  }
  return out;
}

void RealReferee::wait(double seconds) {
  if (seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

RealReferee::Ask terminal_prompt(std::istream& in, std::ostream& out) {
  return [&in, &out](const std::string& object, RealReferee::Where suggested) {
    for (int tries = 0; tries < 3; ++tries) {
      out << "Where did " << object << " go? [d]rop box, [t]ask-space, [o]utside (Enter: " << to_string(suggested)
          << "): " << std::flush;
      std::string line;
      if (!std::getline(in, line)) break;
      const auto b = line.find_first_not_of(" \t\r");
      if (b == std::string::npos) return suggested;
      switch (line[b]) {
        case 'd': case 'D': return RealReferee::Where::kDropBox;
        case 't': case 'T': return RealReferee::Where::kTaskSpace;
        case 'o': case 'O': return RealReferee::Where::kOutside;
        default: out << "  (answer d, t or o)\n";
      }
    }
    out << "  (no answer: " << to_string(suggested) << ")\n";
    return suggested;
  };
}

// --- DryArm ---

DryArm::DryArm(const robot::ArmModel& model, const ArmConfig& config, const robot::Joints& start, CommandLog& log)
    : model_(model), config_(config), q_(start), log_(log) {
  config_.validate();
}

Eigen::Isometry3d DryArm::forward(const robot::Joints& q) const {
  static const robot::UrDh dh{};
  return config_.X_world_base * robot::ur_forward(dh, q) * config_.X_tool0_tcp;
}

bool DryArm::reachable(const Eigen::Isometry3d& X) const {
  return nearest_solution(model_, config_, X, q_).has_value();
}

trial::MotionStatus DryArm::move_to(const Eigen::Isometry3d& X) {
  const auto q = nearest_solution(model_, config_, X, q_);
  if (!q) return trial::MotionStatus::kUnreachable;
  programs_.push_back(movej_program(config_, *q));
  log_.add("urscript (dry run, not sent)", programs_.back());
  q_ = *q;
  return trial::MotionStatus::kDone;
}

trial::MotionStatus DryArm::move_linear(const Eigen::Isometry3d& X, double force_limit_n, trial::ContactReport*) {
  const Eigen::Isometry3d now = forward(q_);
  Eigen::Isometry3d target = now;  // the orientation kept, as the real arm's descent and movel do
  target.translation() = X.translation();
  const auto q = nearest_solution(model_, config_, target, q_);
  if (!q) return trial::MotionStatus::kUnreachable;
  const Eigen::Isometry3d X_base_world = config_.X_world_base.inverse();
  programs_.push_back(linear_program(config_, X_base_world * X.translation(),
                                     (X_base_world * now).linear(), force_limit_n));
  log_.add("urscript (dry run, not sent)", programs_.back());
  q_ = *q;
  return trial::MotionStatus::kDone;
}

trial::MotionStatus DryArm::move_home() {
  programs_.push_back(movej_program(config_, config_.home_joints));
  log_.add("urscript (dry run, not sent)", programs_.back());
  q_ = config_.home_joints;
  return trial::MotionStatus::kDone;
}

Eigen::Isometry3d DryArm::home_tcp() const { return forward(config_.home_joints); }
Eigen::Isometry3d DryArm::tcp() const { return forward(q_); }

// --- DryGripper ---

double DryGripper::max_opening() const { return robotiq::kStroke_m; }

void DryGripper::open(double opening_m) {
  opening_m_ = std::clamp(opening_m, 0.0, robotiq::kStroke_m);
  log_.add("gripper (dry run, not sent)", "SET POS " + std::to_string(robotiq::opening_to_counts(opening_m_)) + " SPE " +
                                              std::to_string(robotiq::speed_to_counts(speed_m_s_)) + " FOR " +
                                              std::to_string(robotiq::force_to_counts(robotiq::kMinForce_n)) + " GTO 1");
  holding_ = false;
}

void DryGripper::close(double force_n) {
  log_.add("gripper (dry run, not sent)", "SET POS 255 SPE " + std::to_string(robotiq::speed_to_counts(speed_m_s_)) +
                                              " FOR " + std::to_string(robotiq::force_to_counts(force_n)) + " GTO 1");
  holding_ = true;  // assumed, so that the whole pick is printed
}

}  // namespace binpick::driver
