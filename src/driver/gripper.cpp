#include "binpick/driver/gripper.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace binpick::driver {

void GripperConfig::validate() const {
  if (!(speed_m_s >= robotiq::kMinSpeed_m_s && speed_m_s <= robotiq::kMaxSpeed_m_s))
    throw std::invalid_argument("gripper.speed_m_s must be in [0.02, 0.15], got " + std::to_string(speed_m_s));
  if (!(open_force_n >= robotiq::kMinForce_n && open_force_n <= robotiq::kMaxForce_n))
    throw std::invalid_argument("gripper.open_force_n must be in [20, 235], got " + std::to_string(open_force_n));
  if (timeout.count() <= 0) throw std::invalid_argument("gripper.timeout must be > 0 ms");
}

Gripper::Gripper(RobotiqGripper& robotiq, const GripperConfig& config) : robotiq_(robotiq), config_(config) {
  config_.validate();
  opening_m_ = robotiq_.opening_m();
}

void Gripper::move(double opening_m, double force_n) {
  robotiq_.move(opening_m, config_.speed_m_s, force_n);
  robotiq_.wait_until_stopped(config_.timeout);
  opening_m_ = robotiq_.opening_m();
}

void Gripper::open(double opening_m) {
  if (!std::isfinite(opening_m)) throw std::invalid_argument("gripper: the opening must be finite");
  move(std::clamp(opening_m, 0.0, robotiq::kStroke_m), config_.open_force_n);
}

void Gripper::close(double force_n) {
  if (!std::isfinite(force_n)) throw std::invalid_argument("gripper: the force must be finite");
  move(0.0, std::clamp(force_n, robotiq::kMinForce_n, robotiq::kMaxForce_n));
}

}  // namespace binpick::driver
