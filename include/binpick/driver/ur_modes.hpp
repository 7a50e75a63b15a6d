// The UR controller's robot and safety modes: numbered as RTDE's robot_mode
// and safety_mode outputs give them, named as the dashboard server writes
// them. One table for both clients.
#pragma once

#include <optional>
#include <string_view>

namespace binpick::driver {

/// The arm's power and brake state.
enum class RobotMode {
  kNoController = -1,
  kDisconnected = 0,
  kConfirmSafety = 1,
  kBooting = 2,
  kPowerOff = 3,
  kPowerOn = 4,
  kIdle = 5,       ///< powered, brakes engaged
  kBackdrive = 6,
  kRunning = 7,    ///< powered, brakes released: programs can move the arm
  kUpdatingFirmware = 8,
};

enum class SafetyMode {
  kNormal = 1,
  kReduced = 2,          ///< reduced limits: the arm still moves
  kProtectiveStop = 3,   ///< DashboardClient::unlock_protective_stop() (allowed 5 s after it happened)
  kRecovery = 4,
  kSafeguardStop = 5,
  kSystemEmergencyStop = 6,
  kRobotEmergencyStop = 7,
  kViolation = 8,
  kFault = 9,
};

/// The controller's names ("RUNNING", "PROTECTIVE_STOP"); "?" for a value
/// outside the enumeration.
const char* to_string(RobotMode mode);
const char* to_string(SafetyMode mode);
/// The mode a controller name stands for; nullopt for an unknown name.
std::optional<RobotMode> parse_robot_mode(std::string_view name);
std::optional<SafetyMode> parse_safety_mode(std::string_view name);

}  // namespace binpick::driver
