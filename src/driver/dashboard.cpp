#include "binpick/driver/dashboard.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <utility>

namespace binpick::driver {
namespace {

using Clock = std::chrono::steady_clock;

bool starts_with_ignoring_case(std::string_view text, std::string_view prefix) {
  if (text.size() < prefix.size()) return false;
  return std::equal(prefix.begin(), prefix.end(), text.begin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
  });
}

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

}  // namespace


DashboardClient DashboardClient::connect(const std::string& host, std::uint16_t port, Milliseconds timeout) {
  if (timeout.count() <= 0) throw std::invalid_argument("dashboard: the timeout must be > 0 ms");
  TcpStream stream = TcpStream::connect(host, port, timeout);
  const std::string greeting = stream.read_line(timeout);
  if (!starts_with_ignoring_case(greeting, kGreeting))
    throw ConnectionError(stream.endpoint() + ": not a UR dashboard server: the greeting was " + quoted(greeting) +
                          ", expected " + quoted(kGreeting));
  return DashboardClient(std::move(stream), timeout);
}

void DashboardClient::set_timeout(Milliseconds timeout) {
  if (timeout.count() <= 0) throw std::invalid_argument("dashboard: the timeout must be > 0 ms");
  timeout_ = timeout;
}

void DashboardClient::fail(const std::string& text, const std::string& reply, const std::string& why) const {
  throw DashboardError(endpoint() + ": dashboard " + quoted(text) + " " + why + ": " + quoted(reply), text, reply);
}

std::string DashboardClient::command(const std::string& text) {
  if (text.empty() || text.find_first_of("\r\n") != std::string::npos)
    throw std::invalid_argument("dashboard: a command is one non-empty line, got " + quoted(text));
  std::string reply;
  try {
    stream_.send(text + "\n", timeout_);
    reply = stream_.read_line(timeout_);
  } catch (const ConnectionError&) {
    stream_.close();  // a late reply must not be taken for the next command's
    throw;
  }
  if (starts_with_ignoring_case(reply, "could not understand")) fail(text, reply, "was not understood");
  return reply;
}

std::string DashboardClient::expect(const std::string& text, std::string_view expected) {
  std::string reply = command(text);
  if (!starts_with_ignoring_case(reply, expected)) fail(text, reply, "failed");
  return reply;
}

RobotMode DashboardClient::robot_mode() {
  constexpr std::string_view kPrefix = "Robotmode: ";
  const std::string reply = expect("robotmode", kPrefix);
  const auto mode = parse_robot_mode(std::string_view(reply).substr(kPrefix.size()));
  if (!mode) fail("robotmode", reply, "gave an unknown mode");
  return *mode;
}

SafetyMode DashboardClient::safety_mode() {
  constexpr std::string_view kPrefix = "Safetymode: ";
  const std::string reply = expect("safetymode", kPrefix);
  const auto mode = parse_safety_mode(std::string_view(reply).substr(kPrefix.size()));
  if (!mode) fail("safetymode", reply, "gave an unknown mode");
  return *mode;
}

ProgramState DashboardClient::program_state() {
  const std::string reply = command("programState");
  const std::size_t space = reply.find(' ');
  const std::string run = reply.substr(0, space);
  ProgramState state;
  if (run == "STOPPED") {
    state.run = ProgramState::Run::kStopped;
  } else if (run == "PLAYING") {
    state.run = ProgramState::Run::kPlaying;
  } else if (run == "PAUSED") {
    state.run = ProgramState::Run::kPaused;
  } else {
    fail("programState", reply, "gave an unknown state");
  }
  if (space != std::string::npos) state.program = reply.substr(space + 1);
  return state;
}

std::string DashboardClient::polyscope_version() { return expect("PolyscopeVersion", "URSoftware"); }

void DashboardClient::power_on() { expect("power on", "Powering on"); }
void DashboardClient::power_off() { expect("power off", "Powering off"); }
void DashboardClient::brake_release() { expect("brake release", "Brake releasing"); }
void DashboardClient::play() { expect("play", "Starting program"); }
void DashboardClient::pause() { expect("pause", "Pausing program"); }
void DashboardClient::stop() { expect("stop", "Stopped"); }
void DashboardClient::unlock_protective_stop() { expect("unlock protective stop", "Protective stop releasing"); }
void DashboardClient::close_safety_popup() { expect("close safety popup", "closing safety popup"); }

void DashboardClient::load(const std::string& program) {
  if (program.empty() || program.find_first_of("\r\n") != std::string::npos)
    throw std::invalid_argument("dashboard: load needs a program file name on one line, got " + quoted(program));
  expect("load " + program, "Loading program:");
}

void DashboardClient::wait_for_mode(RobotMode mode, Milliseconds timeout, Milliseconds poll) {
  if (poll.count() <= 0) throw std::invalid_argument("dashboard: wait_for_mode's poll period must be > 0 ms");
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const RobotMode now = robot_mode();
    if (now == mode) return;
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero())
      throw DashboardError(endpoint() + ": the robot mode is still " + to_string(now) + " after " +
                               std::to_string(timeout.count()) + " ms waiting for " + to_string(mode),
                           "robotmode", std::string("Robotmode: ") + to_string(now));
    std::this_thread::sleep_for(std::min<Clock::duration>(poll, left));  // a last poll at the deadline
  }
}

}  // namespace binpick::driver
