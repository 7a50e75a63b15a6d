#pragma once
// Closed-form inverse kinematics of the Universal Robots arms (UR5 numbers by default), after
// K. P. Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10 Arms" (2013).
// Frames follow UR's standard DH convention: the base frame is base_link of models/ur5/ur5.urdf
// and frame 6 is its tool0 (the flange). Units: m, rad.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "binpick/robot/kinematics.hpp"

namespace binpick::robot {

/// The non-zero standard DH parameters of a UR arm (m): a1 = a4 = a5 = a6 = 0, d2 = d3 = 0,
/// alpha = (pi/2, 0, 0, pi/2, -pi/2, 0), no joint offsets. Defaults: UR5 (CB3).
struct UrDh {
  double d1 = 0.089159;
  double a2 = -0.425;
  double a3 = -0.39225;
  double d4 = 0.10915;
  double d5 = 0.09465;
  double d6 = 0.0823;
};

/// X_base_tool0 from the DH parameters: prod_i Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
Eigen::Isometry3d ur_forward(const UrDh& dh, const Joints& q);

/// Throws std::runtime_error ("SOURCE: ...", naming the first disagreeing joint) unless `model`
/// has the same kinematics as `dh` to `tol` (m and rad): the same tool pose at q = 0 and the
/// same six joint screw axes (direction and line) at q = 0, which by the product of exponentials
/// makes the two forward kinematics equal at every q. Call it after loading the URDF so the URDF
/// and the closed-form IK cannot drift apart silently.
void check_matches_dh(const ArmModel& model, const UrDh& dh, double tol = 1e-9);

/// Outcome of an IK query.
enum class IkStatus {
  kOk,             ///< at least one solution
  kUnreachable,    ///< the pose is out of the workspace (too far, too close to the base axis)
  kOutsideLimits,  ///< reachable, but no solution fits the joint limits
};

/// "ok", "unreachable", "outside_limits".
std::string to_string(IkStatus status);

/// IK solutions of one pose.
struct IkResult {
  IkStatus status = IkStatus::kUnreachable;
  std::vector<Joints> solutions;  ///< empty unless status is kOk
};

/// All closed-form solutions (up to 8: shoulder left/right x wrist up/down x elbow up/down) for
/// X_base_tool0, each angle wrapped to (-pi, pi], duplicates merged, all finite. At the wrist
/// singularity (|sin q5| < 1e-9) q6 is not determined and is set to `q6_hint` (wrapped; use the
/// current or desired q6; a non-finite hint counts as 0), q4 absorbing the rest. A pose with a
/// non-finite entry, or out of reach, gives kUnreachable. acos/asin arguments within 1e-9 beyond
/// +-1 are clamped (boundary of the workspace); further out the branch is unreachable.
/// The rotation part of X_base_tool0 must be orthonormal.
IkResult solve_ik(const UrDh& dh, const Eigen::Isometry3d& X_base_tool0, double q6_hint);

/// Wraps an angle to (-pi, pi] (rad).
double wrap_angle(double angle);

/// Per joint, the representative q_i + 2 pi k inside [lower, upper] nearest `reference`_i;
/// nullopt if some joint has none. (With +-2pi limits each angle has two representatives.)
std::optional<Joints> unwrap_into_limits(const Joints& q, const Joints& reference,
                                         const std::array<JointLimits, kNumJoints>& limits);

/// The solutions of `result` unwrapped into `limits` (nearest `reference`), in order; status
/// kOutsideLimits if `result` had solutions but none fits, result's status otherwise.
IkResult within_limits(const IkResult& result, const Joints& reference,
                       const std::array<JointLimits, kNumJoints>& limits);

/// The solution nearest `current` after unwrapping into `limits`, by the weighted joint-space
/// distance sum_i w_i (q_i - current_i)^2 (weights default to 1; e.g. weight the big joints more
/// to prefer wrist motion). nullopt if there is no solution or none fits the limits.
std::optional<Joints> nearest_solution(const IkResult& result, const Joints& current,
                                       const std::array<JointLimits, kNumJoints>& limits,
                                       const Joints& weights = Joints::Ones());

/// The shoulder's branch in q (Hawkins's two solutions for q1): +1 when the wrist centre (frame
/// 5's origin) lies along +x of frame 1 (cos q1, sin q1, 0) from the base axis, -1 when along -x,
/// 0 when within 1 mm of the base's vertical through joint 2 (either branch).
int shoulder_branch(const UrDh& dh, const Joints& q);

/// The solutions of `result` unwrapped into `limits` (nearest `current`), those in `current`'s
/// shoulder branch first, each group by the weighted distance of nearest_solution. Weighting
/// the big joints alone does not keep the branch: near the base the other branch can be nearer,
/// with the upper arm swung down through what is beside the robot.
std::vector<Joints> ordered_solutions(const UrDh& dh, const IkResult& result, const Joints& current,
                                      const std::array<JointLimits, kNumJoints>& limits,
                                      const Joints& weights = Joints::Ones());

}  // namespace binpick::robot
