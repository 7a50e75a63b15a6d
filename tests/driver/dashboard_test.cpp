// The dashboard client against the loopback fake of the dashboard server.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "binpick/driver/dashboard.hpp"
#include "driver/fake_ur.hpp"

namespace binpick::driver {
namespace {

using namespace std::chrono_literals;
using testing::FakeDashboard;
using testing::FakeFaults;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

FakeDashboard::Options running() {
  FakeDashboard::Options options;
  options.mode = "RUNNING";
  return options;
}

DashboardClient connect_to(const FakeDashboard& fake, Milliseconds timeout = 1000ms) {
  return DashboardClient::connect("127.0.0.1", fake.port(), timeout);
}

TEST(Dashboard, ReadsTheGreetingAndAnswersQueries) {
  FakeDashboard fake;
  DashboardClient dash = connect_to(fake);
  EXPECT_TRUE(dash.is_open());
  EXPECT_EQ(dash.polyscope_version().rfind("URSoftware 3.15", 0), 0u);
  EXPECT_EQ(dash.robot_mode(), RobotMode::kPowerOff);
  EXPECT_EQ(dash.safety_mode(), SafetyMode::kNormal);
  const ProgramState state = dash.program_state();
  EXPECT_EQ(state.run, ProgramState::Run::kStopped);
  EXPECT_EQ(state.program, "<unnamed>");
  EXPECT_EQ(fake.lines(), (std::vector<std::string>{"PolyscopeVersion", "robotmode", "safetymode", "programState"}));
}

TEST(Dashboard, AnUnexpectedGreetingIsAnErrorNamingTheEndpoint) {
  FakeDashboard::Options options;
  options.greeting = "220 ftp.example.com ready";
  FakeDashboard fake(options);
  try {
    connect_to(fake);
    FAIL() << "no error";
  } catch (const ConnectionError& e) {
    EXPECT_TRUE(contains(e.what(), "127.0.0.1:" + std::to_string(fake.port()))) << e.what();
    EXPECT_TRUE(contains(e.what(), "220 ftp.example.com ready")) << e.what();
  }
}

TEST(Dashboard, PowersOnWaitsForIdleReleasesTheBrakesAndRuns) {
  FakeDashboard fake;  // POWER_OFF; power on and brake release take 2 polls each
  DashboardClient dash = connect_to(fake);
  dash.power_on();
  EXPECT_EQ(dash.robot_mode(), RobotMode::kBooting);  // not there yet
  dash.wait_for_mode(RobotMode::kIdle, 2000ms, 1ms);
  EXPECT_EQ(fake.robot_mode(), "IDLE");
  dash.brake_release();
  dash.wait_for_mode(RobotMode::kRunning, 2000ms, 1ms);
  EXPECT_EQ(fake.robot_mode(), "RUNNING");
  const auto lines = fake.lines();
  EXPECT_GE(std::count(lines.begin(), lines.end(), "robotmode"), 4);  // it polled
  dash.power_off();
  EXPECT_EQ(dash.robot_mode(), RobotMode::kPowerOff);
}

TEST(Dashboard, WaitingForAModeTimesOutNamingTheModeSeen) {
  FakeDashboard::Options options;
  options.power_on_polls = 1000000;
  FakeDashboard fake(options);
  DashboardClient dash = connect_to(fake);
  dash.power_on();
  try {
    dash.wait_for_mode(RobotMode::kIdle, 100ms, 5ms);
    FAIL() << "no timeout";
  } catch (const DashboardError& e) {
    EXPECT_TRUE(contains(e.what(), "BOOTING")) << e.what();
    EXPECT_TRUE(contains(e.what(), "IDLE")) << e.what();
    EXPECT_EQ(e.reply(), "Robotmode: BOOTING");
  }
  EXPECT_TRUE(dash.is_open());  // a slow robot is no broken connection
}

TEST(Dashboard, UnlocksAProtectiveStopOnceTheControllerAllowsIt) {
  FakeDashboard::Options options = running();
  options.unlock_refusals = 1;  // "until 5s after occurrence"
  FakeDashboard fake(options);
  DashboardClient dash = connect_to(fake);
  fake.set_protective_stop(true);
  EXPECT_EQ(dash.safety_mode(), SafetyMode::kProtectiveStop);
  try {
    dash.unlock_protective_stop();
    FAIL() << "the refusal was not an error";
  } catch (const DashboardError& e) {
    EXPECT_EQ(e.command(), "unlock protective stop");
    EXPECT_EQ(e.reply().rfind("Cannot unlock protective stop until 5s", 0), 0u) << e.reply();
    EXPECT_TRUE(contains(e.what(), e.reply())) << e.what();
  }
  EXPECT_TRUE(fake.protective_stop());
  dash.unlock_protective_stop();
  EXPECT_FALSE(fake.protective_stop());
  EXPECT_EQ(dash.safety_mode(), SafetyMode::kNormal);
  dash.close_safety_popup();
  EXPECT_EQ(fake.popups_closed(), 1);
}

TEST(Dashboard, LoadsPlaysPausesAndStopsAProgram) {
  FakeDashboard fake(running());
  DashboardClient dash = connect_to(fake);
  dash.load("pick.urp");
  EXPECT_EQ(fake.program_state(), "STOPPED pick.urp");
  dash.play();
  ProgramState state = dash.program_state();
  EXPECT_EQ(state.run, ProgramState::Run::kPlaying);
  EXPECT_EQ(state.program, "pick.urp");
  dash.pause();
  EXPECT_EQ(dash.program_state().run, ProgramState::Run::kPaused);
  dash.play();
  dash.stop();
  EXPECT_EQ(fake.program_state(), "STOPPED pick.urp");
}

TEST(Dashboard, RefusedCommandsThrowQuotingTheCommandAndTheReply) {
  FakeDashboard fake(running());
  DashboardClient dash = connect_to(fake);
  const auto expect_refused = [](auto call, const std::string& command, const std::string& reply) {
    try {
      call();
      ADD_FAILURE() << command << ": no error";
    } catch (const DashboardError& e) {
      EXPECT_EQ(e.command(), command);
      EXPECT_EQ(e.reply(), reply);
      EXPECT_TRUE(contains(e.what(), "\"" + command + "\"")) << e.what();
      EXPECT_TRUE(contains(e.what(), "\"" + reply + "\"")) << e.what();
    }
  };
  expect_refused([&] { dash.play(); }, "play", "Failed to execute: play");  // nothing loaded
  expect_refused([&] { dash.load("missing.urp"); }, "load missing.urp", "File not found: missing.urp");
  expect_refused([&] { dash.stop(); }, "stop", "Failed to execute: stop");  // nothing playing
  expect_refused([&] { dash.command("frobnicate"); }, "frobnicate", "could not understand: 'frobnicate'");
  // A protective stop refuses play too.
  dash.load("pick.urp");
  fake.set_protective_stop(true);
  expect_refused([&] { dash.play(); }, "play", "Failed to execute: play");
  EXPECT_TRUE(dash.is_open());  // refusals leave the connection usable
  EXPECT_EQ(dash.robot_mode(), RobotMode::kRunning);
}

TEST(Dashboard, CommandsAreSingleLines) {
  FakeDashboard fake;
  DashboardClient dash = connect_to(fake);
  EXPECT_THROW(dash.command("stop\nplay"), std::invalid_argument);
  EXPECT_THROW(dash.command(""), std::invalid_argument);
  EXPECT_THROW(dash.load("a.urp\rplay"), std::invalid_argument);
  EXPECT_EQ(dash.command("robotmode"), "Robotmode: POWER_OFF");
  EXPECT_EQ(fake.lines(), std::vector<std::string>{"robotmode"});  // nothing else was sent
}

TEST(Dashboard, AGarbageReplyIsAnError) {
  FakeDashboard fake;
  DashboardClient dash = connect_to(fake);
  FakeFaults faults;
  faults.garbage = true;
  fake.set_faults(faults);
  try {
    dash.robot_mode();
    FAIL() << "no error";
  } catch (const DashboardError& e) {
    EXPECT_EQ(e.reply(), FakeFaults::kGarbage);
  }
  EXPECT_TRUE(dash.is_open());  // a reply line was read: still in step
  EXPECT_THROW(dash.power_on(), DashboardError);
}

TEST(Dashboard, ASilentServerIsATimeoutNotAHang) {
  FakeDashboard fake;
  FakeFaults faults;
  faults.silent = true;
  fake.set_faults(faults);
  try {
    connect_to(fake, 200ms);  // no greeting
    FAIL() << "no timeout";
  } catch (const ConnectionError& e) {
    EXPECT_TRUE(contains(e.what(), "timed out")) << e.what();
  }
  fake.set_faults(FakeFaults());
  DashboardClient dash = connect_to(fake, 2000ms);
  fake.set_faults(faults);
  EXPECT_THROW(dash.robot_mode(), ConnectionError);
  EXPECT_FALSE(dash.is_open());  // out of step: closed
}

TEST(Dashboard, AClosedConnectionIsAnError) {
  FakeDashboard fake;
  FakeFaults faults;
  faults.close_after_lines = 1;
  fake.set_faults(faults);
  DashboardClient dash = connect_to(fake);
  EXPECT_EQ(dash.robot_mode(), RobotMode::kPowerOff);
  try {
    dash.robot_mode();
    FAIL() << "no error";
  } catch (const ConnectionError& e) {
    EXPECT_TRUE(contains(e.what(), "127.0.0.1:" + std::to_string(fake.port()))) << e.what();
  }
  EXPECT_FALSE(dash.is_open());
}

TEST(Dashboard, ModeNamesRoundTrip) {
  for (int m = int(RobotMode::kNoController); m <= int(RobotMode::kUpdatingFirmware); ++m) {
    const auto mode = RobotMode(m);
    EXPECT_EQ(parse_robot_mode(to_string(mode)), mode) << to_string(mode);
  }
  for (int m = int(SafetyMode::kNormal); m <= int(SafetyMode::kFault); ++m) {
    const auto mode = SafetyMode(m);
    EXPECT_EQ(parse_safety_mode(to_string(mode)), mode) << to_string(mode);
  }
  EXPECT_EQ(parse_robot_mode("running"), std::nullopt);  // the controller's names are upper case
  EXPECT_EQ(parse_safety_mode(""), std::nullopt);
}

}  // namespace
}  // namespace binpick::driver
