// Loopback fakes of the UR controller's dashboard server (29999) and
// secondary interface (30002), and of the Robotiq URCap socket (63352), for
// the driver's tests. Each listens on 127.0.0.1 on a free port, serves one
// client at a time on its own thread, keeps the state the real server keeps
// (what the tests rely on is listed with each fake), and can misbehave on
// request (FakeFaults). Every wait inside is bounded; destructors stop and
// join the thread within about 50 ms.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "binpick/driver/tcp.hpp"

namespace binpick::driver::testing {

/// Ways a line-based fake misbehaves; switchable while it runs.
struct FakeFaults {
  int close_after_lines = -1;  ///< close the connection once N lines are answered (0: after the greeting); -1 never
  bool garbage = false;        ///< answer every line with kGarbage
  bool silent = false;         ///< read lines, answer nothing (and send no greeting)
  static constexpr const char* kGarbage = "\x7f#?garbage?#";
};

/// A line server: sends `greeting` (if not empty) on connect, then answers
/// each line received with handler(line), on its own thread.
class LineServer {
 public:
  /// The reply's bytes, line end included (the URCap's "ack" has none).
  using Handler = std::function<std::string(const std::string& line)>;
  LineServer(std::string greeting, Handler handler);
  ~LineServer();
  LineServer(const LineServer&) = delete;
  LineServer& operator=(const LineServer&) = delete;

  std::uint16_t port() const { return listener_.port(); }
  void set_faults(const FakeFaults& faults);
  std::vector<std::string> lines() const;  ///< every line received, in order
  int connections() const;                 ///< clients accepted so far

 private:
  void run();
  void serve(TcpStream& client);
  const std::string greeting_;
  const Handler handler_;
  TcpListener listener_;
  mutable std::mutex mutex_;
  FakeFaults faults_;
  std::vector<std::string> lines_;
  int connections_ = 0;
  bool stopping_ = false;
  std::thread thread_;  ///< last: starts once the rest exists
};

/// The dashboard server. State:
/// - robot mode: "power on" takes POWER_OFF to BOOTING, and IDLE after
///   `power_on_polls` robotmode replies; "brake release" takes IDLE to
///   RUNNING after `brake_release_polls` replies (IDLE meanwhile), only from
///   IDLE; "power off" takes any mode to POWER_OFF and stops the program;
/// - a protective stop (set_protective_stop()), reported by safetymode,
///   which pauses a playing program; "unlock protective stop" clears it,
///   after refusing `unlock_refusals` times with the controller's
///   "Cannot unlock protective stop until 5s after occurrence..." reply;
/// - the loaded program: "load" takes only names in `programs`; "play" needs
///   one loaded, the mode RUNNING and no protective stop; "pause" needs it
///   playing, "stop" playing or paused; otherwise "Failed to execute: <cmd>".
class FakeDashboard {
 public:
  struct Options {
    std::string greeting = "Connected: Universal Robots Dashboard Server";
    std::string mode = "POWER_OFF";  ///< the robot mode at the start
    int power_on_polls = 2;
    int brake_release_polls = 2;
    int unlock_refusals = 0;
    std::set<std::string> programs = {"pick.urp"};
  };
  FakeDashboard() : FakeDashboard(Options()) {}
  explicit FakeDashboard(Options options);

  std::uint16_t port() const { return server_.port(); }
  void set_faults(const FakeFaults& faults) { server_.set_faults(faults); }
  std::vector<std::string> lines() const { return server_.lines(); }

  void set_protective_stop(bool on);
  std::string robot_mode() const;
  bool protective_stop() const;
  std::string program_state() const;  ///< "STOPPED pick.urp", as programState answers
  int popups_closed() const;

 private:
  std::string answer(const std::string& command);
  std::string robotmode_reply();
  mutable std::mutex mutex_;
  Options options_;
  std::string mode_;
  std::string next_mode_;  ///< where a transition in progress goes
  int polls_left_ = 0;     ///< robotmode replies until it gets there
  bool protective_stop_ = false;
  int unlock_refusals_ = 0;
  std::string loaded_;         ///< empty: none
  std::string run_ = "STOPPED";  ///< STOPPED, PLAYING, PAUSED
  int popups_closed_ = 0;
  LineServer server_;  ///< last: destroyed (joined) first
};

/// The gripper behind the URCap socket. State: ACT, GTO, POS (request), SPE,
/// FOR, the fingers' position, PRE, STA, OBJ. Each GET is answered from the
/// state as it is, and then the gripper takes one step:
/// - activation: after SET ACT 1, STA is 1 for `activation_steps` steps,
///   then 3 (the fingers at 0, open; OBJ 3); SET ACT 0 resets (STA 0);
/// - when active with GTO 1, a new POS request is taken (PRE, OBJ 0) at the
///   next step, so the first GET after a SET still tells of the motion
///   before, as a real gripper's status lags its commands; then the fingers
///   move `counts_per_step` toward it per step, stop at `object_at` when
///   closing past it (OBJ 2), else at the request (OBJ 3).
/// A SET with an unknown variable or a value outside 0..255 is answered
/// "?" and changes nothing (the real URCap's answer is not documented).
class FakeRobotiq {
 public:
  struct Options {
    int activation_steps = 2;
    int counts_per_step = 40;
    int object_at = -1;  ///< where closing fingers meet an object, counts; -1 none
  };
  FakeRobotiq() : FakeRobotiq(Options()) {}
  explicit FakeRobotiq(Options options);

  std::uint16_t port() const { return server_.port(); }
  void set_faults(const FakeFaults& faults) { server_.set_faults(faults); }
  std::vector<std::string> lines() const { return server_.lines(); }
  void set_object_at(int counts);
  int var(const std::string& name) const;  ///< the value GET <name> would give now
  /// A fault or an emergency stop: not active any more (STA 0), ACT stays
  /// 1, so SET ACT 1 alone does nothing until a reset (SET ACT 0).
  void fault();

 private:
  std::string answer(const std::string& line);
  void step();
  mutable std::mutex mutex_;
  Options options_;
  std::map<std::string, int> vars_;  ///< ACT GTO POS(request) SPE FOR PRE STA OBJ FLT
  int position_ = 0;                 ///< the fingers, counts
  int activating_ = 0;               ///< steps until active
  LineServer server_;  ///< last
};

/// The secondary interface: records the text a client sends (lines), and
/// streams state packets the way the controller does: a version message
/// (type 20) on connect, then a robot state packet (type 16) every 10 ms.
class FakeSecondary {
 public:
  FakeSecondary();
  ~FakeSecondary();
  FakeSecondary(const FakeSecondary&) = delete;
  FakeSecondary& operator=(const FakeSecondary&) = delete;

  std::uint16_t port() const { return listener_.port(); }
  /// From now on, send a packet whose length field is 3 (too short).
  void send_malformed_packet();
  /// Waits until at least `size` bytes have arrived (or `timeout`), and
  /// returns all received so far.
  std::string wait_for_text(std::size_t size, Milliseconds timeout) const;
  std::uint64_t packets_sent() const;

 private:
  void run();
  void serve(TcpStream& client);
  TcpListener listener_;
  mutable std::mutex mutex_;
  mutable std::condition_variable received_;
  std::string text_;
  std::uint64_t packets_ = 0;
  bool malformed_ = false;
  bool stopping_ = false;
  std::thread thread_;  ///< last
};

}  // namespace binpick::driver::testing
