#include "binpick/driver/ur_modes.hpp"

#include <array>
#include <utility>

namespace binpick::driver {
namespace {

constexpr std::array<std::pair<RobotMode, const char*>, 10> kRobotModes{{
    {RobotMode::kNoController, "NO_CONTROLLER"},
    {RobotMode::kDisconnected, "DISCONNECTED"},
    {RobotMode::kConfirmSafety, "CONFIRM_SAFETY"},
    {RobotMode::kBooting, "BOOTING"},
    {RobotMode::kPowerOff, "POWER_OFF"},
    {RobotMode::kPowerOn, "POWER_ON"},
    {RobotMode::kIdle, "IDLE"},
    {RobotMode::kBackdrive, "BACKDRIVE"},
    {RobotMode::kRunning, "RUNNING"},
    {RobotMode::kUpdatingFirmware, "UPDATING_FIRMWARE"},
}};

constexpr std::array<std::pair<SafetyMode, const char*>, 9> kSafetyModes{{
    {SafetyMode::kNormal, "NORMAL"},
    {SafetyMode::kReduced, "REDUCED"},
    {SafetyMode::kProtectiveStop, "PROTECTIVE_STOP"},
    {SafetyMode::kRecovery, "RECOVERY"},
    {SafetyMode::kSafeguardStop, "SAFEGUARD_STOP"},
    {SafetyMode::kSystemEmergencyStop, "SYSTEM_EMERGENCY_STOP"},
    {SafetyMode::kRobotEmergencyStop, "ROBOT_EMERGENCY_STOP"},
    {SafetyMode::kViolation, "VIOLATION"},
    {SafetyMode::kFault, "FAULT"},
}};

template <typename Table, typename Mode>
const char* name_of(const Table& table, Mode mode) {
  for (const auto& [m, name] : table)
    if (m == mode) return name;
  return "?";
}

template <typename Mode, typename Table>
std::optional<Mode> mode_named(const Table& table, std::string_view name) {
  for (const auto& [m, n] : table)
    if (name == n) return m;
  return std::nullopt;
}

}  // namespace

const char* to_string(RobotMode mode) { return name_of(kRobotModes, mode); }
const char* to_string(SafetyMode mode) { return name_of(kSafetyModes, mode); }
std::optional<RobotMode> parse_robot_mode(std::string_view name) { return mode_named<RobotMode>(kRobotModes, name); }
std::optional<SafetyMode> parse_safety_mode(std::string_view name) {
  return mode_named<SafetyMode>(kSafetyModes, name);
}

}  // namespace binpick::driver
