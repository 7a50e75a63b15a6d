// The Robotiq URCap socket client against the loopback fake of the gripper.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "binpick/driver/robotiq.hpp"
#include "driver/fake_ur.hpp"

namespace binpick::driver {
namespace {

using namespace std::chrono_literals;
using robotiq::ObjectStatus;
using testing::FakeFaults;
using testing::FakeRobotiq;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

RobotiqGripper connect_to(const FakeRobotiq& fake, Milliseconds timeout = 1000ms) {
  return RobotiqGripper::connect("127.0.0.1", fake.port(), timeout);
}

TEST(Robotiq, CountsAndUnitsMapBothWays) {
  using namespace robotiq;
  EXPECT_EQ(opening_to_counts(0.085), 0);
  EXPECT_EQ(opening_to_counts(0.0), 255);
  EXPECT_EQ(opening_to_counts(0.05), 105);
  EXPECT_DOUBLE_EQ(counts_to_opening(0), 0.085);
  EXPECT_DOUBLE_EQ(counts_to_opening(255), 0.0);
  for (int c = 0; c <= 255; ++c) EXPECT_EQ(opening_to_counts(counts_to_opening(c)), c) << c;
  for (double opening = 0.0; opening <= 0.085; opening += 0.0001)
    EXPECT_NEAR(counts_to_opening(opening_to_counts(opening)), opening, 0.5 * 0.085 / 255 + 1e-12) << opening;
  EXPECT_EQ(speed_to_counts(0.02), 0);
  EXPECT_EQ(speed_to_counts(0.15), 255);
  EXPECT_EQ(speed_to_counts(0.1), 157);  // 156.9
  EXPECT_EQ(force_to_counts(20.0), 0);
  EXPECT_EQ(force_to_counts(235.0), 255);
  EXPECT_EQ(force_to_counts(100.0), 95);  // 94.9
  // clamped
  EXPECT_EQ(opening_to_counts(0.2), 0);
  EXPECT_EQ(opening_to_counts(-0.01), 255);
  EXPECT_EQ(opening_to_counts(std::nan("")), 0);
  EXPECT_EQ(speed_to_counts(1.0), 255);
  EXPECT_EQ(force_to_counts(0.0), 0);
  EXPECT_DOUBLE_EQ(counts_to_opening(300), 0.0);
}

TEST(Robotiq, ActivatesAndWaitsUntilActive) {
  FakeRobotiq fake;  // STA 1 for 2 steps, then 3
  RobotiqGripper gripper = connect_to(fake);
  gripper.activate(1000ms, 1ms);
  EXPECT_EQ(fake.var("STA"), 3);
  EXPECT_EQ(fake.var("ACT"), 1);
  EXPECT_EQ(fake.var("GTO"), 1);
  const auto lines = fake.lines();
  ASSERT_GE(lines.size(), 6u);
  EXPECT_EQ(lines[0], "GET STA");  // 0: not active
  EXPECT_EQ(lines[1], "SET ACT 0");  // reset first
  EXPECT_EQ(lines[2], "GET STA");
  EXPECT_EQ(lines[3], "SET ACT 1");
  EXPECT_EQ(lines[4], "SET GTO 1");
  EXPECT_EQ(lines.back(), "GET STA");
  // Active already: nothing is reset (it would drop what the fingers hold).
  const std::size_t sent = lines.size();
  gripper.activate(1000ms, 1ms);
  ASSERT_EQ(fake.lines().size(), sent + 1);
  EXPECT_EQ(fake.lines().back(), "GET STA");
}

TEST(Robotiq, AGripperStuckWithActOneIsResetThenActivated) {
  FakeRobotiq fake;
  {
    RobotiqGripper first = connect_to(fake);
    first.set("ACT 1");  // activating...
  }
  fake.fault();  // ...then a fault: ACT 1, not active; SET ACT 1 alone does nothing
  RobotiqGripper gripper = connect_to(fake);
  gripper.activate(1000ms, 1ms);
  EXPECT_EQ(fake.var("STA"), 3);
}

TEST(Robotiq, ACloseStopsOnAnObjectAndHoldsIt) {
  FakeRobotiq::Options options;
  options.object_at = 150;
  FakeRobotiq fake(options);
  RobotiqGripper gripper = connect_to(fake);
  gripper.activate(1000ms, 1ms);
  gripper.move(0.0, 0.15, 235.0);
  EXPECT_EQ(fake.lines().back(), "SET POS 255 SPE 255 FOR 255 GTO 1");
  // The fake's status lags: right after the SET it still says OBJ 3 (at the
  // position of before). wait_until_stopped must not take that for the end.
  EXPECT_EQ(gripper.wait_until_stopped(1000ms, 1ms), ObjectStatus::kHolding);
  EXPECT_TRUE(gripper.holding());
  EXPECT_EQ(gripper.position_counts(), 150);
  EXPECT_DOUBLE_EQ(gripper.opening_m(), robotiq::counts_to_opening(150));
  EXPECT_NEAR(gripper.opening_m(), 0.085 * 105 / 255, 1e-12);
}

TEST(Robotiq, OpensFullyAndClosesOnNothing) {
  FakeRobotiq::Options options;
  options.object_at = 150;
  FakeRobotiq fake(options);
  RobotiqGripper gripper = connect_to(fake);
  gripper.activate(1000ms, 1ms);
  gripper.move(0.0, 0.15, 235.0);
  ASSERT_EQ(gripper.wait_until_stopped(1000ms, 1ms), ObjectStatus::kHolding);

  gripper.move(0.085, 0.02, 20.0);
  EXPECT_EQ(fake.lines().back(), "SET POS 0 SPE 0 FOR 0 GTO 1");
  EXPECT_EQ(gripper.wait_until_stopped(1000ms, 1ms), ObjectStatus::kAtPosition);
  EXPECT_FALSE(gripper.holding());
  EXPECT_EQ(gripper.position_counts(), 0);
  EXPECT_DOUBLE_EQ(gripper.opening_m(), 0.085);

  fake.set_object_at(-1);  // the object is gone
  gripper.move(0.01, 0.1, 100.0);
  EXPECT_EQ(gripper.wait_until_stopped(1000ms, 1ms), ObjectStatus::kAtPosition);
  EXPECT_FALSE(gripper.holding());
  EXPECT_EQ(gripper.position_counts(), robotiq::opening_to_counts(0.01));
  EXPECT_EQ(fake.var("SPE"), robotiq::speed_to_counts(0.1));
  EXPECT_EQ(fake.var("FOR"), robotiq::force_to_counts(100.0));
}

TEST(Robotiq, OutOfRangeMovesAreRejectedBeforeAnythingIsSent) {
  FakeRobotiq fake;
  RobotiqGripper gripper = connect_to(fake);
  const auto expect_rejected = [&](double opening, double speed, double force, const std::string& name) {
    try {
      gripper.move(opening, speed, force);
      ADD_FAILURE() << name << ": no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_TRUE(contains(e.what(), name)) << e.what();
    }
  };
  expect_rejected(0.09, 0.1, 100.0, "opening_m");
  expect_rejected(-0.001, 0.1, 100.0, "opening_m");
  expect_rejected(std::nan(""), 0.1, 100.0, "opening_m");
  expect_rejected(0.05, 0.01, 100.0, "speed_m_s");
  expect_rejected(0.05, 0.2, 100.0, "speed_m_s");
  expect_rejected(0.05, 0.1, 19.0, "force_n");
  expect_rejected(0.05, 0.1, HUGE_VAL, "force_n");
  EXPECT_EQ(gripper.get("STA"), 0);
  EXPECT_EQ(fake.lines(), std::vector<std::string>{"GET STA"});  // only that was sent
}

TEST(Robotiq, AGarbageReplyIsAnErrorQuotingTheRequest) {
  FakeRobotiq fake;
  FakeFaults faults;
  faults.garbage = true;
  fake.set_faults(faults);
  RobotiqGripper gripper = connect_to(fake, 2000ms);
  try {
    gripper.activate(500ms, 1ms);
    FAIL() << "no error";
  } catch (const RobotiqError& e) {
    EXPECT_TRUE(contains(e.what(), "\"GET STA\"")) << e.what();
    EXPECT_TRUE(contains(e.what(), FakeFaults::kGarbage)) << e.what();
    EXPECT_TRUE(contains(e.what(), "127.0.0.1:" + std::to_string(fake.port()))) << e.what();
  }
  EXPECT_FALSE(gripper.is_open());
}

TEST(Robotiq, AReplyForAnotherVariableIsAnError) {
  FakeRobotiq fake;
  RobotiqGripper gripper = connect_to(fake, 2000ms);
  EXPECT_THROW(gripper.get("XYZ"), RobotiqError);  // the fake answers "?"
  EXPECT_THROW(gripper.get("pos"), std::invalid_argument);
}

TEST(Robotiq, ASilentGripperIsATimeoutNotAHang) {
  FakeRobotiq fake;
  FakeFaults faults;
  faults.silent = true;
  fake.set_faults(faults);
  RobotiqGripper gripper = connect_to(fake, 200ms);
  try {
    gripper.activate(500ms, 1ms);
    FAIL() << "no timeout";
  } catch (const ConnectionError& e) {
    EXPECT_TRUE(contains(e.what(), "timed out")) << e.what();
  }
  EXPECT_FALSE(gripper.is_open());
}

TEST(Robotiq, AClosedConnectionIsAnError) {
  FakeRobotiq fake;
  FakeFaults faults;
  faults.close_after_lines = 1;  // answers GET STA, then hangs up
  fake.set_faults(faults);
  RobotiqGripper gripper = connect_to(fake, 2000ms);
  try {
    gripper.activate(500ms, 1ms);
    FAIL() << "no error";
  } catch (const ConnectionError& e) {
    EXPECT_TRUE(contains(e.what(), "closed")) << e.what();
    EXPECT_TRUE(contains(e.what(), "\"SET ACT 0\"")) << e.what();  // the request it waited for
  }
  EXPECT_FALSE(gripper.is_open());
}

TEST(Robotiq, ActivationAndMotionTimeOut) {
  FakeRobotiq::Options options;
  options.activation_steps = 1000000;
  FakeRobotiq slow(options);
  RobotiqGripper gripper = connect_to(slow);
  try {
    gripper.activate(100ms, 2ms);
    FAIL() << "no timeout";
  } catch (const RobotiqError& e) {
    EXPECT_TRUE(contains(e.what(), "STA: 1")) << e.what();
  }

  FakeRobotiq::Options crawling;
  crawling.counts_per_step = 1;
  FakeRobotiq fake(crawling);
  RobotiqGripper other = connect_to(fake);
  other.activate(1000ms, 1ms);
  other.move(0.0, 0.02, 20.0);
  EXPECT_THROW(other.wait_until_stopped(50ms, 10ms), RobotiqError);
  EXPECT_TRUE(other.is_open());  // slow is not broken
}

}  // namespace
}  // namespace binpick::driver
