// libFuzzer target: the virtual cell's text servers reading what a client
// sends — the UR dashboard server (port 29999), the Robotiq URCap socket
// (63352) and the depth-frame server through their LineServer (line ends,
// lines longer than the limit, the greeting) and their command parsers, and
// the secondary interface (30002) splitting URScript into programs, each
// parsed as the virtual cell does. The input's first byte picks the server
// (0: dashboard, 1: Robotiq, 2: depth, 3: a depth server whose camera fails,
// 4: secondary); the rest is one client's whole stream over loopback TCP. One server of each kind for the whole run, in front of
// backends that follow what they are told; each input starts the backends
// from the same state. A server must answer or drop the client, never crash,
// leak or hang (5 s without a byte or a close is a finding).
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "binpick/serve/dashboard_server.hpp"
#include "binpick/serve/depth_server.hpp"
#include "binpick/driver/urscript.hpp"
#include "binpick/serve/robotiq_server.hpp"
#include "binpick/serve/secondary_server.hpp"
#include "loopback_client.hpp"

namespace {

using binpick::driver::RobotMode;
using binpick::driver::SafetyMode;
namespace serve = binpick::serve;

// An arm that powers, boots and releases its brakes at once, in a protective
// stop that is 6 s old until it is unlocked.
class Controller final : public serve::ControllerBackend {
 public:
  void reset() {
    mode_ = RobotMode::kPowerOff;
    safety_ = SafetyMode::kProtectiveStop;
  }
  RobotMode robot_mode() const override { return mode_; }
  SafetyMode safety_mode() const override { return safety_; }
  double seconds_since_protective_stop() const override { return 6.0; }
  void unlock_protective_stop() override { safety_ = SafetyMode::kNormal; }
  void power(bool on) override { mode_ = on ? RobotMode::kIdle : RobotMode::kPowerOff; }
  void brake_release() override {
    if (mode_ == RobotMode::kIdle) mode_ = RobotMode::kRunning;
  }
  void stop_program() override {}

 private:
  RobotMode mode_ = RobotMode::kPowerOff;
  SafetyMode safety_ = SafetyMode::kProtectiveStop;
};

// Fingers that are where they were asked to be at once, once activated.
class Fingers final : public serve::GripperBackend {
 public:
  void reset() { s_ = serve::GripperStatus(); }
  void activate(bool on) override { s_.activated = on; }
  void go_to(int position, int, int) override {
    if (!s_.activated) return;
    s_.request_counts = s_.position_counts = position;
    s_.object = binpick::driver::robotiq::ObjectStatus::kAtPosition;
  }
  serve::GripperStatus status() const override { return s_; }

 private:
  serve::GripperStatus s_;
};

constexpr int kWidth = 16, kHeight = 12;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Controller controller;
  static Fingers fingers;
  static serve::DashboardServer dashboard(controller, [] {
    serve::DashboardServerOptions o;
    o.port = 0;
    return o;
  }());
  static serve::RobotiqServer robotiq(fingers, 0);
  static serve::DepthServer depth([] { return binpick::DepthImage(kHeight, kWidth, 0.75f); }, kWidth, kHeight, 0);
  static serve::DepthServer failing([]() -> binpick::DepthImage { throw std::runtime_error("no frame"); }, kWidth,
                                    kHeight, 0);
  // (The virtual cell refuses a script parse_script refuses: std::invalid_argument.)
  static serve::SecondaryServer secondary([](const std::string& script) {
    try {
      (void)binpick::driver::urscript::parse_script(script);
    } catch (const std::invalid_argument&) {
    }
  });
  if (size == 0) return 0;
  controller.reset();
  fingers.reset();
  const std::uint16_t ports[] = {dashboard.port(), robotiq.port(), depth.port(), failing.port(), secondary.port()};
  binpick::fuzz::send_as_client(ports[data[0] % 5], data + 1, size - 1);
  return 0;
}
