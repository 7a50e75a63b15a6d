#include "binpick/robot/ur_ik.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace binpick::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr std::array<double, kNumJoints> kAlpha = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};

// acos/asin arguments this far beyond +-1 are rounding at the workspace boundary, not a miss.
constexpr double kClampTol = 1e-9;
// Below this |sin q5| the wrist axes 4 and 6 are aligned and q6 is free.
constexpr double kWristSingular = 1e-9;
// Solutions closer than this (rad, every joint) are the same solution found twice.
constexpr double kDuplicateTol = 1e-9;

std::array<double, kNumJoints> a_of(const UrDh& dh) { return {0.0, dh.a2, dh.a3, 0.0, 0.0, 0.0}; }
std::array<double, kNumJoints> d_of(const UrDh& dh) {
  return {dh.d1, 0.0, 0.0, dh.d4, dh.d5, dh.d6};
}

// One standard DH step: X_{i-1}_i = Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d dh_step(double theta, double d, double a, double alpha) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(a, 0.0, d));  // Tz(d) Tx(a) commute
  X.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return X;
}

double angle_between(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rb) {
  return Eigen::AngleAxisd(Ra.transpose() * Rb).angle();
}

double angular_distance(double a, double b) { return std::abs(wrap_angle(a - b)); }

bool same_solution(const Joints& a, const Joints& b) {
  for (int i = 0; i < kNumJoints; ++i) {
    if (angular_distance(a[i], b[i]) > kDuplicateTol) return false;
  }
  return true;
}

}  // namespace

Eigen::Isometry3d ur_forward(const UrDh& dh, const Joints& q) {
  const auto a = a_of(dh);
  const auto d = d_of(dh);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kNumJoints; ++i) X = X * dh_step(q[i], d[i], a[i], kAlpha[i]);
  return X;
}

void check_matches_dh(const ArmModel& model, const UrDh& dh, double tol) {
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error(model.source() + ": " + what +
                             " does not match the UR DH parameters (tolerance " +
                             std::to_string(tol) + ")");
  };
  const Joints zero = Joints::Zero();
  const Eigen::Isometry3d M_model = model.forward(zero);
  const Eigen::Isometry3d M_dh = ur_forward(dh, zero);
  if ((M_model.translation() - M_dh.translation()).norm() > tol ||
      angle_between(M_model.linear(), M_dh.linear()) > tol) {
    fail("the " + model.tip_link() + " pose at q = 0");
  }
  // Product of exponentials: FK(q) = exp([S1] q1) ... exp([S6] q6) M. Equal M and equal screw
  // axes S_i (axis direction and line, both at q = 0) give equal FK at every q.
  const std::array<Eigen::Isometry3d, kNumJoints> frames = model.link_frames(zero);
  const auto a = a_of(dh);
  const auto d = d_of(dh);
  Eigen::Isometry3d X_0_prev = Eigen::Isometry3d::Identity();  // DH frame i-1 at q = 0
  for (int i = 0; i < kNumJoints; ++i) {
    const Eigen::Vector3d w_model = frames[i].linear() * model.joint_axis(i);
    const Eigen::Vector3d m_model = frames[i].translation().cross(w_model);
    const Eigen::Vector3d w_dh = X_0_prev.linear().col(2);
    const Eigen::Vector3d m_dh = X_0_prev.translation().cross(w_dh);
    if ((w_model - w_dh).norm() > tol || (m_model - m_dh).norm() > tol) {
      fail("joint " + std::to_string(i + 1) + " (" + model.joint_names()[i] + ")");
    }
    X_0_prev = X_0_prev * dh_step(0.0, d[i], a[i], kAlpha[i]);
  }
}

std::string to_string(IkStatus status) {
  switch (status) {
    case IkStatus::kOk: return "ok";
    case IkStatus::kUnreachable: return "unreachable";
    case IkStatus::kOutsideLimits: return "outside_limits";
  }
  return "unknown";
}

double wrap_angle(double angle) {
  // std::remainder gives [-pi, pi]; move -pi to +pi for a half-open range.
  double y = std::remainder(angle, kTwoPi);
  if (y <= -kPi) y += kTwoPi;
  return y;
}

IkResult solve_ik(const UrDh& dh, const Eigen::Isometry3d& X_base_tool0, double q6_hint) {
  IkResult result;
  result.status = IkStatus::kUnreachable;
  if (!X_base_tool0.matrix().allFinite()) return result;
  if (!std::isfinite(q6_hint)) q6_hint = 0.0;
  q6_hint = wrap_angle(q6_hint);

  const Eigen::Matrix3d R = X_base_tool0.linear();
  const Eigen::Vector3d p = X_base_tool0.translation();

  // q1: the wrist centre (origin of DH frame 5) lies d4 off the arm plane, whose normal z1 =
  // (sin q1, -cos q1, 0) is the common axis of joints 2-4: p05 . z1 = d4.
  const Eigen::Vector3d p05 = p - dh.d6 * R.col(2);
  const double r_xy = std::hypot(p05.x(), p05.y());
  if (!(r_xy > 0.0)) return result;  // on the base axis: never reachable with d4 != 0
  double s = dh.d4 / r_xy;
  if (std::abs(s) > 1.0 + kClampTol) return result;  // closer to the base axis than d4
  s = std::clamp(s, -1.0, 1.0);
  const double psi = std::atan2(p05.y(), p05.x());
  const double asin_s = std::asin(s);
  const std::array<double, 2> q1_branches = {psi + asin_s, psi + kPi - asin_s};

  for (const double q1 : q1_branches) {
    const Eigen::Vector3d z1(std::sin(q1), -std::cos(q1), 0.0);
    // z1 in tool coordinates is (s5 c6, -s5 s6, c5). Taking q5 = atan2(s5, c5) with s5 from
    // the two other components keeps q5 accurate near 0 and pi, where acos(c5) would not.
    const Eigen::Vector3d v = R.transpose() * z1;
    const double s5_abs = std::hypot(v.x(), v.y());
    const double c5 = v.z();
    const Eigen::Isometry3d A1_inv = dh_step(q1, dh.d1, 0.0, kAlpha[0]).inverse();
    for (const double wrist : {1.0, -1.0}) {
      const double q5 = std::atan2(wrist * s5_abs, c5);
      const double q6 = s5_abs < kWristSingular ? q6_hint
                                                : std::atan2(-wrist * v.y(), wrist * v.x());
      // X_1_4 = A2 A3 A4: a planar 3R problem in the plane of joints 2-4.
      const Eigen::Isometry3d X_1_4 = A1_inv * X_base_tool0 *
                                      dh_step(q6, dh.d6, 0.0, kAlpha[5]).inverse() *
                                      dh_step(q5, dh.d5, 0.0, kAlpha[4]).inverse();
      const double px = X_1_4.translation().x();
      const double py = X_1_4.translation().y();
      double c3 = (px * px + py * py - dh.a2 * dh.a2 - dh.a3 * dh.a3) / (2.0 * dh.a2 * dh.a3);
      if (!std::isfinite(c3) || std::abs(c3) > 1.0 + kClampTol) continue;  // too far / too near
      c3 = std::clamp(c3, -1.0, 1.0);
      const double s3_abs = std::sqrt(1.0 - c3 * c3);
      const double q234 = std::atan2(X_1_4.linear()(1, 0), X_1_4.linear()(0, 0));
      for (const double elbow : {1.0, -1.0}) {
        const double q3 = std::atan2(elbow * s3_abs, c3);
        const double q2 =
            std::atan2(py, px) - std::atan2(dh.a3 * std::sin(q3), dh.a2 + dh.a3 * std::cos(q3));
        const double q4 = q234 - q2 - q3;
        Joints q;
        q << q1, q2, q3, q4, q5, q6;
        for (int i = 0; i < kNumJoints; ++i) q[i] = wrap_angle(q[i]);
        if (!q.allFinite()) continue;
        const bool duplicate =
            std::any_of(result.solutions.begin(), result.solutions.end(),
                        [&](const Joints& other) { return same_solution(q, other); });
        if (!duplicate) result.solutions.push_back(q);
      }
    }
  }
  if (!result.solutions.empty()) result.status = IkStatus::kOk;
  return result;
}

std::optional<Joints> unwrap_into_limits(const Joints& q, const Joints& reference,
                                         const std::array<JointLimits, kNumJoints>& limits) {
  // Rounding slack so that an angle sitting exactly on a limit is not lost.
  constexpr double kSlack = 1e-12;
  Joints out;
  for (int i = 0; i < kNumJoints; ++i) {
    const double lo = limits[i].lower;
    const double hi = limits[i].upper;
    if (!std::isfinite(q[i]) || !(lo <= hi)) return std::nullopt;
    const double ref = std::isfinite(reference[i]) ? reference[i] : 0.0;
    // Feasible turns k: lo <= q + 2 pi k <= hi. The distance to ref is convex in k, so the
    // nearest feasible k is the unconstrained nearest one clamped into the feasible range.
    const double k_min = std::ceil((lo - kSlack - q[i]) / kTwoPi);
    const double k_max = std::floor((hi + kSlack - q[i]) / kTwoPi);
    if (!(k_min <= k_max)) return std::nullopt;
    const double k = std::clamp(std::round((ref - q[i]) / kTwoPi), k_min, k_max);
    out[i] = std::clamp(q[i] + kTwoPi * k, lo, hi);
  }
  return out;
}

IkResult within_limits(const IkResult& result, const Joints& reference,
                       const std::array<JointLimits, kNumJoints>& limits) {
  IkResult out;
  out.status = result.status;
  if (result.status != IkStatus::kOk) return out;
  for (const Joints& q : result.solutions) {
    if (auto u = unwrap_into_limits(q, reference, limits)) out.solutions.push_back(*u);
  }
  if (out.solutions.empty()) out.status = IkStatus::kOutsideLimits;
  return out;
}

std::optional<Joints> nearest_solution(const IkResult& result, const Joints& current,
                                       const std::array<JointLimits, kNumJoints>& limits,
                                       const Joints& weights) {
  // Per-joint unwrapping towards `current` minimises each term of the (separable) weighted
  // distance, so unwrap first, then compare the candidates.
  const IkResult fitting = within_limits(result, current, limits);
  std::optional<Joints> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Joints& q : fitting.solutions) {
    const double distance = (weights.array() * (q - current).array().square()).sum();
    if (!best || distance < best_distance) {
      best = q;
      best_distance = distance;
    }
  }
  return best;
}

int shoulder_branch(const UrDh& dh, const Joints& q) {
  const Eigen::Isometry3d X = ur_forward(dh, q);
  const Eigen::Vector3d wrist = X.translation() - dh.d6 * X.linear().col(2);
  const double reach = std::cos(q[0]) * wrist.x() + std::sin(q[0]) * wrist.y();
  return reach > 1e-3 ? 1 : reach < -1e-3 ? -1 : 0;
}

std::vector<Joints> ordered_solutions(const UrDh& dh, const IkResult& result, const Joints& current,
                                      const std::array<JointLimits, kNumJoints>& limits,
                                      const Joints& weights) {
  std::vector<Joints> out = within_limits(result, current, limits).solutions;
  const int branch = shoulder_branch(dh, current);
  auto other_branch = [&](const Joints& q) { return branch * shoulder_branch(dh, q) < 0; };
  auto distance = [&](const Joints& q) { return (weights.array() * (q - current).array().square()).sum(); };
  std::stable_sort(out.begin(), out.end(), [&](const Joints& a, const Joints& b) {
    const bool oa = other_branch(a), ob = other_branch(b);
    return oa != ob ? ob : distance(a) < distance(b);
  });
  return out;
}

}  // namespace binpick::robot
