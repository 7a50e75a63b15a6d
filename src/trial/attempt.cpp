#include "binpick/trial/attempt.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

#include "core/validate.hpp"

namespace binpick::trial {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double yaw_of(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d x = X.linear().col(0);
  return std::atan2(x.y(), x.x());
}

double wrap_pi(double a) { return std::remainder(a, 2.0 * M_PI); }

std::set<std::string> in_task_space(const std::vector<ObjectView>& views) {
  std::set<std::string> names;
  for (const auto& v : views)
    if (v.in_task_space) names.insert(v.name);
  return names;
}

std::string held_object(const std::vector<ObjectView>& views) {
  for (const auto& v : views)
    if (v.in_gripper) return v.name;
  return {};
}

std::string format_m(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return s.str();
}

}  // namespace

void AttemptConfig::validate() const {
  using detail::check_range;
  check_range("attempt.approach_height_m", approach_height_m, 0.02, 0.5);
  check_range("attempt.lift_height_m", lift_height_m, 0.05, 1.0);
  check_range("attempt.grip_force_n", grip_force_n, 20.0, 235.0);
  check_range("attempt.opening_margin_m", opening_margin_m, 0.0, 0.1);
  check_range("attempt.max_opening_m", max_opening_m, 0.0, 1.0, true);
  check_range("attempt.descent_force_limit_n", descent_force_limit_n, 0.0, 1000.0, true);
  check_range("attempt.floor_clearance_m", floor_clearance_m, 0.0, 0.1);
  check_range("attempt.wall_clearance_m", wall_clearance_m, 0.0, 0.1);
  check_range("attempt.finger_thickness_m", finger_thickness_m, 0.0, 0.05, true);
  check_range("attempt.finger_width_m", finger_width_m, 0.0, 0.1, true);
  check_range("attempt.tip_below_tcp_m", tip_below_tcp_m, 0.0, 0.05);
  check_range("attempt.min_finger_depth_m", min_finger_depth_m, 0.0, 0.1);
}

GraspMotion grasp_motion(const Grasp& grasp, const AttemptConfig& config, const Workspace& workspace,
                         double current_yaw_rad) {
  GraspMotion m;
  Eigen::Matrix3d R;
  Eigen::Vector3d z = grasp.approach_world.normalized();
  Eigen::Vector3d x = (grasp.closing_world - grasp.closing_world.dot(z) * z).normalized();
  // A parallel gripper closes the same way turned by half a turn: take the
  // turn that keeps the wrist nearer where it is.
  if (std::abs(wrap_pi(std::atan2(x.y(), x.x()) - current_yaw_rad)) > M_PI_2) x = -x;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  const double depth = std::max(grasp.finger_depth_m, config.min_finger_depth_m);
  Eigen::Vector3d p = grasp.centre_world_m + depth * z;
  p.z() = std::max(p.z(), workspace.floor_z_m + config.floor_clearance_m);
  m.grasp.linear() = R;
  m.grasp.translation() = p;
  m.finger_depth_m = grasp.centre_world_m.z() - p.z();
  m.pre_grasp = m.grasp;
  m.pre_grasp.translation() -= config.approach_height_m * z;
  m.pre_grasp.translation().z() =
      std::max(m.pre_grasp.translation().z(), workspace.floor_z_m + config.lift_height_m);
  // Lift high enough that the object, hanging below the fingers by up to its
  // height above the floor (the palm point's), clears the bin's rim on the
  // way to the drop box.
  m.lift = m.pre_grasp;
  if (workspace.walls) {
    const double hanging = grasp.centre_world_m.z() - workspace.floor_z_m;
    m.lift.translation().z() = std::max(m.lift.translation().z(),
                                        workspace.floor_z_m + workspace.wall_height_m + hanging + 0.05);
  }
  m.opening_m = config.open_fully ? config.max_opening_m
                                 : std::min(grasp.opening_m + config.opening_margin_m, config.max_opening_m);
  return m;
}

bool footprint_clear(const GraspMotion& motion, const AttemptConfig& config, const Workspace& workspace,
                     std::string* why) {
  if (!workspace.walls) return true;
  // The fingers' outer faces at the opening, across their width, at the
  // grasp: four corners in the plane.
  const Eigen::Vector3d c = motion.grasp.translation();
  // Above the rim: the fingertips, not the TCP, at least the clearance over it.
  if (c.z() - config.tip_below_tcp_m > workspace.floor_z_m + workspace.wall_height_m + config.wall_clearance_m)
    return true;
  const Eigen::Vector3d x = motion.grasp.linear().col(0);
  const Eigen::Vector3d y = motion.grasp.linear().col(1);
  const double half_span = 0.5 * motion.opening_m + config.finger_thickness_m;
  const double half_width = 0.5 * config.finger_width_m;
  const Eigen::Vector2d lo = workspace.task_centre_m.head<2>() - workspace.task_half_extent_m +
                             Eigen::Vector2d::Constant(config.wall_clearance_m);
  const Eigen::Vector2d hi = workspace.task_centre_m.head<2>() + workspace.task_half_extent_m -
                             Eigen::Vector2d::Constant(config.wall_clearance_m);
  for (int sx = -1; sx <= 1; sx += 2) {
    for (int sy = -1; sy <= 1; sy += 2) {
      const Eigen::Vector3d corner = c + sx * half_span * x + sy * half_width * y;
      for (int k = 0; k < 2; ++k) {
        if (corner[k] < lo[k] || corner[k] > hi[k]) {
          if (why) {
            std::ostringstream s;
            s.setf(std::ios::fixed);
            s.precision(3);
            s << "finger corner at " << (k == 0 ? "x" : "y") << " = " << corner[k] << " m is outside the walls' ["
              << lo[k] << ", " << hi[k] << "] m";
            *why = s.str();
          }
          return false;
        }
      }
    }
  }
  return true;
}

AttemptRecord run_attempt(Cell& cell, const AttemptPlan& attempt_plan, const AttemptConfig& config,
                          int attempt_number, const std::function<void(const DepthFrame&, const PlanResult&)>& on_plan) {
  const auto t_start = Clock::now();
  const double sim_start = cell.referee->time_s();
  AttemptRecord r;
  r.attempt = attempt_number;
  r.seed = attempt_plan.seed;
  r.planner = attempt_plan.method.empty() ? to_string(attempt_plan.config.planner) : attempt_plan.method;
  const std::vector<ObjectView> start = cell.referee->objects();
  const std::set<std::string> before = in_task_space(start);

  bool moved = false;    // to go home and open at the end
  r.executed = false;    // until the arm moves to the grasp
  auto finish = [&](Outcome outcome, std::string reason) {
    r.outcome = outcome;
    r.reason = std::move(reason);
    if (outcome != Outcome::kError && moved) {
      cell.gripper->open(cell.gripper->max_opening());
      cell.arm->move_home();
    }
    if (outcome != Outcome::kError) {
      const std::string failure = cell.referee->failure();
      if (!failure.empty()) {
        r.outcome = Outcome::kError;
        r.reason = failure;
      }
    }
    const std::vector<ObjectView> after = cell.referee->objects();
    double moved_m = 0.0;  // NaN (and stays so) where a position is unknown
    for (const auto& v : after) {
      if (!v.finite && r.outcome != Outcome::kError) {
        r.outcome = Outcome::kError;
        r.reason = "object " + v.name + " has a non-finite state";
      }
      if (v.in_task_space) ++r.remaining;
      if (!before.count(v.name)) continue;
      if (!v.in_task_space) {
        if (v.name != r.object && !v.in_drop_box && !v.in_gripper) ++r.knocked_out;
        continue;
      }
      for (const auto& w : start)
        if (w.name == v.name) {
          const double d = (v.position_m - w.position_m).norm();
          moved_m = std::isfinite(d) ? std::max(moved_m, d) : std::numeric_limits<double>::quiet_NaN();
        }
    }
    r.moved_m = moved_m;
    r.sim_time_s = cell.referee->time_s() - sim_start;
    r.attempt_ms = ms_since(t_start);
    return r;
  };
  auto sim_failed = [&]() -> std::string { return cell.referee->failure(); };

  // Look and plan.
  auto t0 = Clock::now();
  const DepthFrame frame = cell.depth->capture();
  r.render_ms = ms_since(t0);
  t0 = Clock::now();
  const PlanResult result =
      cell.planner ? cell.planner->plan(attempt_plan.config, frame, attempt_plan.seed)
                   : plan(attempt_plan.config, PlanInput{frame.depth, frame.camera, frame.roi}, attempt_plan.seed);
  r.plan_ms = ms_since(t0);
  if (on_plan) on_plan(frame, result);
  if (!result.ok()) return finish(Outcome::kNoGrasp, result.reason);

  // The best-ranked grasp that passes the checks before moving (the walls,
  // the arm's reach); when none does, the first one's reason.
  const double yaw_now = yaw_of(cell.arm->tcp());
  const Grasp* chosen = nullptr;
  GraspMotion motion;
  Outcome rejected = Outcome::kNoGrasp;
  std::string why;
  // Grasps near one that failed (AttemptPlan::avoid_xy_m) go after the others.
  std::vector<const Grasp*> order;
  for (const bool remembered : {false, true})
    for (const Grasp& g : result.grasps)
      if (remembered == std::any_of(attempt_plan.avoid_xy_m.begin(), attempt_plan.avoid_xy_m.end(),
                                    [&](const Eigen::Vector2d& p) {
                                      return (g.centre_world_m.head<2>() - p).norm() < attempt_plan.avoid_radius_m;
                                    }))
        order.push_back(&g);
  for (const Grasp* ranked : order) {
    const Grasp& candidate = *ranked;
    const GraspMotion m = grasp_motion(candidate, config, cell.workspace, yaw_now);
    std::string reason;
    Outcome o = Outcome::kSuccess;
    if (!footprint_clear(m, config, cell.workspace, &reason)) {
      o = Outcome::kWallCollision;
    } else if (!cell.arm->reachable(m.pre_grasp)) {
      o = Outcome::kUnreachable;
      reason = "no joint solution above the grasp at " + format_m(m.pre_grasp.translation());
    } else if (!cell.arm->reachable(m.grasp)) {
      o = Outcome::kUnreachable;
      reason = "no joint solution at the grasp " + format_m(m.grasp.translation());
    } else if (const std::string hit = cell.arm->meets_cell(m.pre_grasp); !hit.empty()) {
      o = Outcome::kUnreachable;
      reason = "every joint solution above the grasp puts the arm in the cell: " + hit;
    } else if (const std::string hit_low = cell.arm->meets_cell(m.grasp); !hit_low.empty()) {
      o = Outcome::kUnreachable;
      reason = "every joint solution at the grasp puts the arm in the cell: " + hit_low;
    }
    if (o == Outcome::kSuccess) {
      chosen = &candidate;
      motion = m;
      break;
    }
    if (rejected == Outcome::kNoGrasp) {
      rejected = o;
      why = "rank " + std::to_string(candidate.rank) + ": " + reason;
      r.score = candidate.score;
      r.grasp_position_m = candidate.centre_world_m;
      r.opening_m = candidate.opening_m;
      r.grasp_yaw_rad = yaw_of(m.grasp);
      r.target = cell.referee->object_near(candidate.centre_world_m);
    }
  }
  if (!chosen) {
    char count[64];
    std::snprintf(count, sizeof count, " (all %zu ranked grasps fail the checks)", result.grasps.size());
    return finish(rejected, why + count);
  }
  r.rank = chosen->rank;
  r.push = chosen->push;
  r.target = cell.referee->object_near(chosen->centre_world_m);
  r.score = chosen->score;
  r.grasp_position_m = chosen->centre_world_m;
  r.opening_m = chosen->opening_m;
  r.grasp_yaw_rad = yaw_of(motion.grasp);

  // Above the grasp, opened.
  moved = true;
  r.executed = true;
  cell.gripper->open(motion.opening_m);
  if (cell.arm->move_to(motion.pre_grasp) != MotionStatus::kDone)
    return finish(Outcome::kUnreachable, "the move above the grasp failed");
  if (auto f = sim_failed(); !f.empty()) return finish(Outcome::kError, f);

  // Down along the approach, guarded.
  ContactReport contact;
  const MotionStatus down = cell.arm->move_linear(motion.grasp, config.descent_force_limit_n, &contact);
  if (down == MotionStatus::kUnreachable)
    return finish(Outcome::kUnreachable, "the straight descent leaves the arm's reach");
  if (down == MotionStatus::kContact) {
    const double short_m = cell.arm->tcp().translation().z() - motion.grasp.translation().z();
    // Stopped on the bin or the table, or on an object before the fingertips
    // passed the palm point: the fingers cannot reach around anything.
    if (contact.with_environment || short_m >= motion.finger_depth_m) {
      std::ostringstream s;
      s.setf(std::ios::fixed);
      s.precision(3);
      s << "stopped " << short_m << " m above the grasp depth: " << contact.what << ", " << contact.force_n << " N";
      cell.arm->move_linear(motion.pre_grasp, std::numeric_limits<double>::infinity(), nullptr);
      return finish(Outcome::kCollision, s.str());
    }
  }
  if (auto f = sim_failed(); !f.empty()) return finish(Outcome::kError, f);

  // Close, lift, carry, release.
  cell.gripper->close(config.grip_force_n);
  if (!cell.gripper->holding()) {
    cell.arm->move_linear(motion.lift, std::numeric_limits<double>::infinity(), nullptr);
    char text[64];
    std::snprintf(text, sizeof text, "the fingers closed to %.1f mm", 1000.0 * cell.gripper->opening());
    return finish(Outcome::kClosedOnNothing, text);
  }
  cell.arm->move_linear(motion.lift, std::numeric_limits<double>::infinity(), nullptr);
  r.object = held_object(cell.referee->objects());
  if (r.object.empty() || !cell.gripper->holding()) return finish(Outcome::kSlipped, "lost while lifting");
  // Carry at the lift's height to over home, then down to it: a joint move
  // from the lift straight home descends on the way and drags what hangs
  // below the fingers over the bin's rim (a standing water bottle, gripped
  // 40 mm below its cap, hangs 17 cm below them). Where the arm cannot reach
  // over home at that height, nothing moves and it goes straight home.
  Eigen::Isometry3d over_home = cell.arm->home_tcp();
  over_home.translation().z() = std::max(over_home.translation().z(), motion.lift.translation().z());
  cell.arm->move_to(over_home);
  cell.arm->move_home();
  const std::string carried = held_object(cell.referee->objects());
  if (carried.empty() || !cell.gripper->holding()) return finish(Outcome::kSlipped, "lost while carrying");
  r.object = carried;
  cell.gripper->open(cell.gripper->max_opening());
  cell.referee->wait(0.6);
  moved = false;  // already home and open
  // Carried out of the task-space and let go over the drop box: picked, and
  // taken out of the cell (the box is emptied between picks). Where it lands
  // is the drop box's business, not the grasp's (one that bounces off the
  // box's rim onto the ground is out of play too), and the reason says so.
  // Not picked: one that falls back into the task-space, or stays in the
  // opened fingers. Whatever stays (the object, or another carried along) is
  // what an operator sees in the gripper at home (a real cell: the object
  // detection, or the camera): the operator takes it out of the fingers and
  // out of the cell, and no attempt is made with it attached.
  const std::vector<ObjectView> released = cell.referee->objects();
  bool stayed = false;
  for (const auto& v : released)
    if (v.in_gripper) {
      cell.referee->take_out(v.name);
      stayed = stayed || v.name == r.object;
    }
  for (const auto& v : released) {
    if (v.name != r.object) continue;
    if (v.in_task_space) return finish(Outcome::kDroppedOutside, "let go over the drop box, it fell back into the task-space");
    if (stayed)
      return finish(Outcome::kDroppedOutside,
                    "let go over the drop box, it stayed in the opened fingers (taken out of the cell by hand)");
    const bool in_box = v.in_drop_box;
    cell.referee->take_out(r.object);
    return finish(Outcome::kSuccess, in_box ? "" : std::string(kLandedOutside));
  }
  return finish(Outcome::kDroppedOutside, "the object is gone");
}

}  // namespace binpick::trial
