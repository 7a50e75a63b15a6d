// Closed-form UR5 IK against the URDF forward kinematics: round trips over random poses, the
// wrist singularity, the workspace boundary, unreachable poses and the choice of the solution
// nearest the current configuration within the joint limits.
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "binpick/robot/kinematics.hpp"
#include "binpick/robot/ur_ik.hpp"

using binpick::robot::ArmModel;
using binpick::robot::IkResult;
using binpick::robot::IkStatus;
using binpick::robot::Joints;
using binpick::robot::JointLimits;
using binpick::robot::UrDh;

namespace {

constexpr double kPi = 3.14159265358979323846;
using Limits = std::array<JointLimits, 6>;

ArmModel load_ur5() { return ArmModel::from_urdf_file(BINPICK_UR5_URDF); }

double rotation_error(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rb) {
  return Eigen::AngleAxisd(Ra.transpose() * Rb).angle();
}

// Largest per-joint difference modulo 2 pi.
double joint_distance(const Joints& a, const Joints& b) {
  double worst = 0.0;
  for (int i = 0; i < 6; ++i) {
    worst = std::max(worst, std::abs(binpick::robot::wrap_angle(a[i] - b[i])));
  }
  return worst;
}

Joints random_within(std::mt19937_64& rng, const Limits& limits) {
  Joints q;
  for (int i = 0; i < 6; ++i) {
    q[i] = std::uniform_real_distribution<double>(limits[i].lower, limits[i].upper)(rng);
  }
  return q;
}

bool all_finite(const IkResult& r) {
  for (const Joints& q : r.solutions) {
    if (!q.allFinite()) return false;
  }
  return true;
}

// Every solution reproduces X to 1e-6 m / 1e-6 rad.
void expect_reproduces(const ArmModel& ur5, const IkResult& r, const Eigen::Isometry3d& X) {
  for (const Joints& s : r.solutions) {
    const Eigen::Isometry3d Y = ur5.forward(s);
    EXPECT_LT((Y.translation() - X.translation()).norm(), 1e-6) << s.transpose();
    EXPECT_LT(rotation_error(Y.linear(), X.linear()), 1e-6) << s.transpose();
  }
}

}  // namespace

TEST(UrIk, StatusNames) {
  EXPECT_EQ(binpick::robot::to_string(IkStatus::kOk), "ok");
  EXPECT_EQ(binpick::robot::to_string(IkStatus::kUnreachable), "unreachable");
  EXPECT_EQ(binpick::robot::to_string(IkStatus::kOutsideLimits), "outside_limits");
}

TEST(UrIk, WrapAngle) {
  EXPECT_DOUBLE_EQ(binpick::robot::wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(binpick::robot::wrap_angle(-kPi), kPi);
  EXPECT_NEAR(binpick::robot::wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(binpick::robot::wrap_angle(-7.0), -7.0 + 2 * kPi, 1e-15);
  EXPECT_DOUBLE_EQ(binpick::robot::wrap_angle(0.25), 0.25);
}

TEST(UrIk, ForwardOfInverseOverRandomPoses) {
  const ArmModel ur5 = load_ur5();
  const UrDh dh;
  binpick::robot::check_matches_dh(ur5, dh);  // the IK below assumes the URDF is this arm
  std::mt19937_64 rng(123456789);
  double max_pos = 0.0, max_rot = 0.0;
  int checked_membership = 0;
  std::size_t total_solutions = 0;
  for (int n = 0; n < 10000; ++n) {
    const Joints q = random_within(rng, ur5.limits());
    const Eigen::Isometry3d X = ur5.forward(q);
    const IkResult r = binpick::robot::solve_ik(dh, X, q[5]);
    ASSERT_EQ(r.status, IkStatus::kOk) << q.transpose();
    ASSERT_FALSE(r.solutions.empty());
    ASSERT_LE(r.solutions.size(), 8U);
    total_solutions += r.solutions.size();
    for (const Joints& s : r.solutions) {
      ASSERT_TRUE(s.allFinite());
      for (int i = 0; i < 6; ++i) {
        ASSERT_GT(s[i], -kPi);
        ASSERT_LE(s[i], kPi);
      }
      const Eigen::Isometry3d Y = ur5.forward(s);
      max_pos = std::max(max_pos, (Y.translation() - X.translation()).norm());
      max_rot = std::max(max_rot, rotation_error(Y.linear(), X.linear()));
    }
    // Away from the wrist singularity the generating configuration is one of the solutions.
    if (std::abs(std::sin(q[4])) > std::sin(1e-3)) {
      ++checked_membership;
      double best = std::numeric_limits<double>::infinity();
      for (const Joints& s : r.solutions) best = std::min(best, joint_distance(s, q));
      EXPECT_LT(best, 1e-6) << "generating q " << q.transpose();
    }
  }
  EXPECT_LT(max_pos, 1e-6);
  EXPECT_LT(max_rot, 1e-6);
  EXPECT_GT(checked_membership, 9900);
  std::cout << "IK round trip over 10000 poses (" << total_solutions
            << " solutions): max position error " << max_pos << " m, max rotation error "
            << max_rot << " rad\n";
  RecordProperty("max_position_error_m", std::to_string(max_pos));
  RecordProperty("max_rotation_error_rad", std::to_string(max_rot));
}

TEST(UrIk, GenericPoseHasEightSolutions) {
  const ArmModel ur5 = load_ur5();
  const Joints q = (Joints() << 0.3, -1.2, 1.4, -0.9, 1.1, 0.4).finished();
  const IkResult r = binpick::robot::solve_ik(UrDh{}, ur5.forward(q), 0.0);
  ASSERT_EQ(r.status, IkStatus::kOk);
  EXPECT_EQ(r.solutions.size(), 8U);
  expect_reproduces(ur5, r, ur5.forward(q));
}

TEST(UrIk, WristSingularityUsesTheHint) {
  const ArmModel ur5 = load_ur5();
  std::mt19937_64 rng(99);
  int singular_with_other_hint = 0;
  for (int n = 0; n < 200; ++n) {
    Joints q = random_within(rng, ur5.limits());
    q[4] = n % 2 == 0 ? 0.0 : kPi;  // wrist axes 4 and 6 aligned (both singular values of q5)
    const Eigen::Isometry3d X = ur5.forward(q);

    // With the generating q6 as the hint, the generating configuration comes back.
    const IkResult same = binpick::robot::solve_ik(UrDh{}, X, q[5]);
    ASSERT_EQ(same.status, IkStatus::kOk);
    ASSERT_TRUE(all_finite(same));
    expect_reproduces(ur5, same, X);
    double best = std::numeric_limits<double>::infinity();
    for (const Joints& s : same.solutions) best = std::min(best, joint_distance(s, q));
    EXPECT_LT(best, 1e-6) << q.transpose();

    // Any other hint also reproduces the pose; the singular solutions take q6 = hint. (q6 moves
    // the joint-4 centre on a circle of radius d5 around the wrist centre, so near full reach a
    // hint may leave only the other shoulder branch, which is not singular.)
    const double hint = -2.5;
    const IkResult other = binpick::robot::solve_ik(UrDh{}, X, hint);
    ASSERT_TRUE(all_finite(other));
    expect_reproduces(ur5, other, X);
    for (const Joints& s : other.solutions) {
      if (std::abs(std::sin(s[4])) < 1e-6) {
        ++singular_with_other_hint;
        EXPECT_NEAR(s[5], hint, 1e-12);
      }
    }
  }
  EXPECT_GT(singular_with_other_hint, 200);
}

TEST(UrIk, WorkspaceBoundaryIsReachable) {
  const ArmModel ur5 = load_ur5();
  // Elbow straight (q3 = 0): the reach limit, where acos sees rounding around 1.
  const Joints q = (Joints() << 0.4, -0.7, 0.0, 0.3, 0.9, -0.2).finished();
  const Eigen::Isometry3d X = ur5.forward(q);
  const IkResult r = binpick::robot::solve_ik(UrDh{}, X, q[5]);
  ASSERT_EQ(r.status, IkStatus::kOk);
  ASSERT_TRUE(all_finite(r));
  expect_reproduces(ur5, r, X);
  double best = std::numeric_limits<double>::infinity();
  for (const Joints& s : r.solutions) best = std::min(best, joint_distance(s, q));
  EXPECT_LT(best, 1e-6);
}

TEST(UrIk, DegenerateConfigurationsStayFinite) {
  // Singular and boundary configurations, alone and combined: near the wrist singularity, elbow
  // straight or folded, wrist centre on the shoulder's vertical (the two q1 branches meet).
  const ArmModel ur5 = load_ur5();
  const double h = kPi / 2;
  const Joints cases[] = {
      Joints::Zero(),
      (Joints() << 0.3, -1.0, 0.5, 0.2, 1e-4, 0.6).finished(),
      (Joints() << 0.3, -1.0, 0.5, 0.2, 1e-7, 0.6).finished(),
      (Joints() << 0.3, -1.0, 0.5, 0.2, 1e-10, 0.6).finished(),
      (Joints() << 0.3, -1.0, 0.5, 0.2, kPi - 1e-8, 0.6).finished(),
      (Joints() << 0.3, -1.0, 1e-9, 0.2, 0.8, 0.6).finished(),
      (Joints() << 0.3, -1.0, 1e-6, 0.2, 0.8, 0.6).finished(),
      (Joints() << 0.3, -1.0, kPi, 0.2, 0.8, 0.6).finished(),
      (Joints() << 0.3, -1.0, -kPi + 1e-9, 0.2, 0.8, 0.6).finished(),
      (Joints() << 0.3, -h, 0.0, h, 0.7, 0.2).finished(),
      (Joints() << 0.3, -h, 0.0, h, 0.0, 0.2).finished(),
      (Joints() << -2.0, -h, 0.0, -h, kPi, -1.0).finished(),
  };
  for (const Joints& q : cases) {
    const Eigen::Isometry3d X = ur5.forward(q);
    const IkResult r = binpick::robot::solve_ik(UrDh{}, X, q[5]);
    ASSERT_EQ(r.status, IkStatus::kOk) << q.transpose();
    ASSERT_TRUE(all_finite(r)) << q.transpose();
    expect_reproduces(ur5, r, X);
    double best = std::numeric_limits<double>::infinity();
    for (const Joints& s : r.solutions) best = std::min(best, joint_distance(s, q));
    EXPECT_LT(best, 1e-6) << q.transpose();
  }
}

TEST(UrIk, UnreachablePoses) {
  const ArmModel ur5 = load_ur5();
  const UrDh dh;
  // 2 m away, several orientations.
  const std::array<Eigen::Vector3d, 3> axes = {
      Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d(1, 1, 1).normalized()};
  for (const Eigen::Vector3d& axis : axes) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.rotate(Eigen::AngleAxisd(1.0, axis));
    X.translation() = Eigen::Vector3d(2.0, 0.3, 0.5);
    const IkResult r = binpick::robot::solve_ik(dh, X, 0.0);
    EXPECT_EQ(r.status, IkStatus::kUnreachable);
    EXPECT_TRUE(r.solutions.empty());
  }
  // The wrist centre on the base axis, and 5 cm from it: closer than d4 (10.9 cm), never
  // reachable since joints 2-4 keep the wrist d4 off the arm plane.
  for (const double r_xy : {0.0, 0.05}) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(r_xy, 0.0, 0.4 + dh.d6);  // tool z up: wrist below it
    const IkResult r = binpick::robot::solve_ik(dh, X, 0.0);
    EXPECT_EQ(r.status, IkStatus::kUnreachable) << r_xy;
    EXPECT_TRUE(r.solutions.empty());
  }
  // Non-finite input.
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(binpick::robot::solve_ik(dh, bad, 0.0).status, IkStatus::kUnreachable);
  // A NaN hint is harmless.
  const Joints q = (Joints() << 0.3, -1.2, 1.4, -0.9, 1.1, 0.4).finished();
  const IkResult r = binpick::robot::solve_ik(dh, ur5.forward(q),
                                              std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(r.status, IkStatus::kOk);
  EXPECT_TRUE(all_finite(r));
}

TEST(UrIk, UnwrapIntoLimits) {
  const ArmModel ur5 = load_ur5();
  const Limits& limits = ur5.limits();
  Joints q = Joints::Constant(-3.1);
  const Joints ref = Joints::Constant(3.0);
  const auto u = binpick::robot::unwrap_into_limits(q, ref, limits);
  ASSERT_TRUE(u.has_value());
  for (int i = 0; i < 6; ++i) {
    // +-2pi joints take the turn nearer 3.0; the elbow (+-pi) cannot and stays at -3.1.
    EXPECT_NEAR((*u)[i], i == 2 ? -3.1 : -3.1 + 2 * kPi, 1e-12) << i;
  }
  // Exactly on a limit is inside.
  q = Joints::Zero();
  q[0] = 2 * kPi;
  const auto on_limit = binpick::robot::unwrap_into_limits(q, Joints::Constant(7.0), limits);
  ASSERT_TRUE(on_limit.has_value());
  EXPECT_NEAR((*on_limit)[0], 2 * kPi, 1e-12);
  // No representative inside a narrow window.
  Limits narrow = limits;
  narrow[0].lower = 1.0;
  narrow[0].upper = 1.1;
  q[0] = 0.5;
  EXPECT_FALSE(binpick::robot::unwrap_into_limits(q, Joints::Zero(), narrow).has_value());
}

TEST(UrIk, NearestSolutionIsTheCurrentBranch) {
  const ArmModel ur5 = load_ur5();
  // Small moves from a configuration come back to it (it is the nearest solution), also when
  // its angles lie outside (-pi, pi] and must be unwrapped into the limits.
  const Limits& limits = ur5.limits();
  std::mt19937_64 rng(4242);
  std::normal_distribution<double> noise(0.0, 0.02);
  int checked = 0;
  for (int n = 0; n < 500; ++n) {
    const Joints q = random_within(rng, limits);
    if (std::abs(std::sin(q[4])) < 0.05) continue;  // q6 is ill-defined near the singularity
    Joints current = q;
    for (int i = 0; i < 6; ++i) current[i] += noise(rng);
    const IkResult r = binpick::robot::solve_ik(UrDh{}, ur5.forward(q), current[5]);
    // Only where the other branches are well apart from q (elbow or shoulder nearly straight
    // brings two branches together, and then either may be nearer `current`).
    double gap = std::numeric_limits<double>::infinity();
    for (const Joints& s : r.solutions) {
      if (joint_distance(s, q) > 1e-6) gap = std::min(gap, joint_distance(s, q));
    }
    if (gap < 0.3) continue;
    ++checked;
    const auto best = binpick::robot::nearest_solution(r, current, limits);
    ASSERT_TRUE(best.has_value());
    EXPECT_LT(((*best) - q).cwiseAbs().maxCoeff(), 1e-6) << q.transpose();
  }
  EXPECT_GT(checked, 400);
}

TEST(UrIk, NearestSolutionMatchesBruteForce) {
  const ArmModel ur5 = load_ur5();
  // Against every solution and every 2 pi turn of every joint that fits the limits.
  const Limits& limits = ur5.limits();
  std::mt19937_64 rng(31337);
  const Joints weights = (Joints() << 3.0, 3.0, 2.0, 1.0, 1.0, 1.0).finished();
  for (int n = 0; n < 300; ++n) {
    const Joints target = random_within(rng, limits);
    const Joints current = random_within(rng, limits);
    const IkResult r = binpick::robot::solve_ik(UrDh{}, ur5.forward(target), current[5]);
    const auto best = binpick::robot::nearest_solution(r, current, limits, weights);
    ASSERT_TRUE(best.has_value());
    for (int i = 0; i < 6; ++i) {
      EXPECT_GE((*best)[i], limits[i].lower);
      EXPECT_LE((*best)[i], limits[i].upper);
    }
    EXPECT_LE(std::abs((*best)[2]), kPi);  // elbow
    const auto cost = [&](const Joints& s) {
      return (weights.array() * (s - current).array().square()).sum();
    };
    double brute = std::numeric_limits<double>::infinity();
    for (const Joints& s : r.solutions) {
      double total = 0.0;
      for (int i = 0; i < 6; ++i) {
        double joint_best = std::numeric_limits<double>::infinity();
        for (int k = -3; k <= 3; ++k) {
          const double v = s[i] + 2 * kPi * k;
          if (v < limits[i].lower || v > limits[i].upper) continue;
          joint_best = std::min(joint_best, weights[i] * (v - current[i]) * (v - current[i]));
        }
        total += joint_best;
      }
      brute = std::min(brute, total);
    }
    EXPECT_NEAR(cost(*best), brute, 1e-9);
    EXPECT_TRUE(ur5.forward(*best).isApprox(ur5.forward(target), 1e-9));
  }
}

TEST(UrIk, OutsideLimits) {
  const ArmModel ur5 = load_ur5();
  const Joints q = (Joints() << 0.3, -1.2, 1.4, -0.9, 1.1, 0.4).finished();
  const IkResult r = binpick::robot::solve_ik(UrDh{}, ur5.forward(q), q[5]);
  ASSERT_EQ(r.status, IkStatus::kOk);
  // A shoulder-pan window that holds none of the solutions' q1 (modulo 2 pi).
  Limits limits = ur5.limits();
  limits[0].lower = q[0] + 0.1;
  limits[0].upper = q[0] + 0.2;
  for (const Joints& s : r.solutions) {
    ASSERT_GT(std::abs(binpick::robot::wrap_angle(s[0] - (q[0] + 0.15))), 0.05);
  }
  const IkResult fitting = binpick::robot::within_limits(r, q, limits);
  EXPECT_EQ(fitting.status, IkStatus::kOutsideLimits);
  EXPECT_TRUE(fitting.solutions.empty());
  EXPECT_FALSE(binpick::robot::nearest_solution(r, q, limits).has_value());
  // Unreachable stays unreachable.
  IkResult none;
  EXPECT_EQ(binpick::robot::within_limits(none, q, limits).status, IkStatus::kUnreachable);
  EXPECT_FALSE(binpick::robot::nearest_solution(none, q, ur5.limits()).has_value());
}

// Near the base the other shoulder branch can be the nearest solution by
// joint distance even with the big joints weighted: from the cell's ready
// pose to 0.30 m above the bin's corner nearest the base, the nearest swings
// the shoulder round (q2 -3.01 rad: the upper arm down through the bin's
// near wall, seen in the simulated cell). ordered_solutions keeps the
// branch and the pose; on random targets it agrees with nearest_solution
// whenever the nearest is in the current branch.
TEST(UrIk, OrderedSolutionsKeepTheShouldersBranch) {
  const ArmModel ur5 = load_ur5();
  const Limits& limits = ur5.limits();
  const UrDh dh;
  const Joints weights = (Joints() << 4.0, 4.0, 4.0, 1.0, 1.0, 1.0).finished();
  const Joints ready = (Joints() << 4.309296, -1.193975, 1.352807, -1.729641, -1.570790, 1.167702).finished();
  const Joints swung = (Joints() << 5.906519, -3.014082, 1.316379, 0.126906, -1.570796, 2.014130).finished();
  ASSERT_NE(binpick::robot::shoulder_branch(dh, ready), 0);
  ASSERT_EQ(binpick::robot::shoulder_branch(dh, swung), -binpick::robot::shoulder_branch(dh, ready));
  const Eigen::Isometry3d X = binpick::robot::ur_forward(dh, swung);
  const IkResult r = binpick::robot::solve_ik(dh, X, ready[5]);
  const auto nearest = binpick::robot::nearest_solution(r, ready, limits, weights);
  ASSERT_TRUE(nearest.has_value());
  EXPECT_LT((*nearest - swung).cwiseAbs().maxCoeff(), 1e-6);  // the nearest is the swung one
  const std::vector<Joints> ordered = binpick::robot::ordered_solutions(dh, r, ready, limits, weights);
  ASSERT_FALSE(ordered.empty());
  EXPECT_EQ(binpick::robot::shoulder_branch(dh, ordered.front()), binpick::robot::shoulder_branch(dh, ready));
  EXPECT_LT((binpick::robot::ur_forward(dh, ordered.front()).matrix() - X.matrix()).cwiseAbs().maxCoeff(), 1e-9);

  std::mt19937_64 rng(4242);
  int same = 0;
  for (int n = 0; n < 300; ++n) {
    const Joints current = random_within(rng, limits);
    const IkResult t = binpick::robot::solve_ik(dh, ur5.forward(random_within(rng, limits)), current[5]);
    const auto best = binpick::robot::nearest_solution(t, current, limits, weights);
    const std::vector<Joints> all = binpick::robot::ordered_solutions(dh, t, current, limits, weights);
    ASSERT_EQ(best.has_value(), !all.empty());
    if (!best || binpick::robot::shoulder_branch(dh, *best) * binpick::robot::shoulder_branch(dh, current) < 0) continue;
    ++same;
    EXPECT_LT((*best - all.front()).cwiseAbs().maxCoeff(), 1e-12);
  }
  EXPECT_GT(same, 100);
}
