// The UR controller's dashboard server (TCP 29999): ASCII command lines, one
// reply line each, after a greeting line on connect. It powers the arm on,
// releases the brakes, loads, plays, pauses and stops programs, unlocks
// protective stops and closes safety popups, and reports the robot and
// safety modes. Written for a CB3 (PolyScope 3.x); the commands used here
// exist on e-Series controllers too.
//
// Every typed call checks the reply against the one the controller gives on
// success and throws a DashboardError quoting the command and the reply
// otherwise ("Failed to execute: play", "File not found: x.urp", "could not
// understand: '...'", "Cannot unlock protective stop until 5s after
// occurrence..."). Slow transitions (power on, brake release: several
// seconds on a real arm) are waited for with wait_for_mode(), which polls
// robotmode.
//
// Not thread-safe: one client per thread. After a timeout or a failed read
// or write the connection is closed (a late reply would otherwise be taken
// for the next command's): connect again. A refused command or an
// unexpected reply line leaves it open.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "binpick/driver/tcp.hpp"
#include "binpick/driver/ur_modes.hpp"

namespace binpick::driver {

/// The dashboard refused a command or answered something unexpected.
/// what() names the endpoint, the command and the reply.
class DashboardError : public ConnectionError {
 public:
  DashboardError(const std::string& message, std::string command, std::string reply)
      : ConnectionError(message), command_(std::move(command)), reply_(std::move(reply)) {}
  const std::string& command() const { return command_; }  ///< the command sent
  const std::string& reply() const { return reply_; }      ///< the reply line received
 private:
  std::string command_;
  std::string reply_;
};

/// "programState" answers: "STOPPED pick.urp", "PLAYING <unnamed>".
struct ProgramState {
  enum class Run { kStopped, kPlaying, kPaused };
  Run run = Run::kStopped;
  std::string program;  ///< the loaded program's name as the controller gives it
};

class DashboardClient {
 public:
  static constexpr std::uint16_t kDefaultPort = 29999;
  /// The greeting a dashboard server sends on connect starts with this.
  static constexpr const char* kGreeting = "Connected: Universal Robots Dashboard Server";

  DashboardClient() = default;  ///< not connected
  /// Connects and reads the greeting, each within `timeout`, which also
  /// bounds every later reply (see set_timeout()). An unexpected greeting is
  /// a ConnectionError naming the endpoint.
  static DashboardClient connect(const std::string& host, std::uint16_t port = kDefaultPort,
                                 Milliseconds timeout = Milliseconds(2000));

  bool is_open() const { return stream_.is_open(); }
  void close() { stream_.close(); }
  const std::string& endpoint() const { return stream_.endpoint(); }
  /// How long a reply may take (loading a program takes a while on a real
  /// controller), > 0.
  void set_timeout(Milliseconds timeout);

  /// Sends one command line (without "\n"; std::invalid_argument for an
  /// empty one or one with a line break) and returns the reply line. A
  /// "could not understand" reply is a DashboardError.
  std::string command(const std::string& text);

  RobotMode robot_mode();    ///< "robotmode"
  SafetyMode safety_mode();  ///< "safetymode"
  ProgramState program_state();  ///< "programState"
  std::string polyscope_version();  ///< "PolyscopeVersion": "URSoftware 3.15.7.106331 (...)"

  // Each of these returns once the controller has accepted the command: the
  // transition itself may take seconds (see wait_for_mode()).
  void power_on();                ///< "power on": POWER_OFF -> (BOOTING) -> IDLE
  void power_off();               ///< "power off"
  void brake_release();           ///< "brake release": IDLE -> RUNNING
  void load(const std::string& program);  ///< "load <program>", e.g. "pick.urp"
  void play();                    ///< "play" the loaded program
  void pause();                   ///< "pause" the running program
  void stop();                    ///< "stop" the running or paused program
  void unlock_protective_stop();  ///< refused until 5 s after the stop happened
  void close_safety_popup();

  /// Polls robotmode every `poll` until it is `mode`; a DashboardError naming
  /// the last mode seen if it is not within `timeout`.
  void wait_for_mode(RobotMode mode, Milliseconds timeout, Milliseconds poll = Milliseconds(100));

 private:
  explicit DashboardClient(TcpStream stream, Milliseconds timeout)
      : stream_(std::move(stream)), timeout_(timeout) {}
  /// command(text), then a DashboardError unless the reply starts with
  /// `expected` (compared ignoring case).
  std::string expect(const std::string& text, std::string_view expected);
  [[noreturn]] void fail(const std::string& text, const std::string& reply, const std::string& why) const;

  TcpStream stream_;
  Milliseconds timeout_{2000};
};

}  // namespace binpick::driver
