// trial::Gripper on the Robotiq client, against the loopback fake.
#include <gtest/gtest.h>

#include "binpick/driver/gripper.hpp"
#include "driver/fake_ur.hpp"

namespace binpick::driver {
namespace {

using namespace std::chrono_literals;
using testing::FakeRobotiq;

TEST(TrialGripper, ClosesOnAnObjectOpensAndClosesOnNothing) {
  FakeRobotiq fake;
  RobotiqGripper robotiq = RobotiqGripper::connect("127.0.0.1", fake.port(), 2000ms);
  robotiq.activate(2000ms, 1ms);
  GripperConfig config;
  Gripper gripper(robotiq, config);
  trial::Gripper& g = gripper;  // what run_attempt sees
  EXPECT_DOUBLE_EQ(g.max_opening(), 0.085);
  EXPECT_DOUBLE_EQ(g.opening(), 0.085);  // activation leaves it open

  fake.set_object_at(120);  // a 45 mm object
  g.close(100.0);
  EXPECT_TRUE(g.holding());
  EXPECT_DOUBLE_EQ(g.opening(), robotiq::counts_to_opening(120));
  EXPECT_EQ(fake.var("FOR"), robotiq::force_to_counts(100.0));

  g.open(1.0);  // clamped to the stroke
  EXPECT_FALSE(g.holding());
  EXPECT_DOUBLE_EQ(g.opening(), 0.085);
  EXPECT_EQ(fake.var("FOR"), robotiq::force_to_counts(20.0));

  fake.set_object_at(-1);  // nothing between the fingers
  g.close(500.0);          // clamped to 235 N
  EXPECT_FALSE(g.holding());
  EXPECT_DOUBLE_EQ(g.opening(), 0.0);
  EXPECT_EQ(fake.var("FOR"), 255);
}

TEST(TrialGripper, BadConfigurationsAndInputsAreRefused) {
  FakeRobotiq fake;
  RobotiqGripper robotiq = RobotiqGripper::connect("127.0.0.1", fake.port(), 2000ms);
  GripperConfig slow;
  slow.speed_m_s = 0.01;
  EXPECT_THROW(Gripper(robotiq, slow), std::invalid_argument);
  GripperConfig no_wait;
  no_wait.timeout = Milliseconds(0);
  EXPECT_THROW(Gripper(robotiq, no_wait), std::invalid_argument);
  robotiq.activate(2000ms, 1ms);
  Gripper gripper(robotiq, GripperConfig());
  EXPECT_THROW(gripper.close(std::nan("")), std::invalid_argument);
  EXPECT_THROW(gripper.open(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace binpick::driver
