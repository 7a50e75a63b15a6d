// The real cell's loop parts that need no socket: the guards, the referee
// that asks the gripper and the operator, the dry run, the command log.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "binpick/driver/real_cell.hpp"
#include "binpick/robot/kinematics.hpp"

namespace binpick::driver {
namespace {

// An arm that records what reaches it and can fail on request.
class RecordingArm final : public trial::Arm {
 public:
  bool reachable(const Eigen::Isometry3d&) const override { return true; }
  trial::MotionStatus move_to(const Eigen::Isometry3d& X) override {
    if (fail) throw std::runtime_error("arm: move: the robot is in safety mode PROTECTIVE_STOP");
    calls.push_back("move_to");
    at = X;
    return trial::MotionStatus::kDone;
  }
  trial::MotionStatus move_linear(const Eigen::Isometry3d& X, double, trial::ContactReport*) override {
    calls.push_back("move_linear");
    at = X;
    return trial::MotionStatus::kDone;
  }
  trial::MotionStatus move_home() override {
    calls.push_back("move_home");
    at = home_tcp();
    return trial::MotionStatus::kDone;
  }
  Eigen::Isometry3d home_tcp() const override { return Eigen::Isometry3d(Eigen::Translation3d(0.15, 0.63, 0.19)); }
  Eigen::Isometry3d tcp() const override { return at; }
  std::vector<std::string> calls;
  Eigen::Isometry3d at = Eigen::Isometry3d(Eigen::Translation3d(0.15, 0.63, 0.19));
  bool fail = false;
};

class FakeGripper final : public trial::Gripper {
 public:
  void open(double) override { held = false; }
  void close(double) override { held = object_between; }
  double opening() const override { return held ? 0.03 : 0.0; }
  bool holding() const override { return held; }
  double max_opening() const override { return 0.085; }
  bool held = false;
  bool object_between = true;
};

Eigen::Isometry3d at(double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); }

TargetBox bin_box() {
  TargetBox box;
  box.workspace.task_centre_m = Eigen::Vector3d(0.45, 0, 0);
  box.workspace.task_half_extent_m = Eigen::Vector2d(0.2, 0.3);
  box.height_m = 0.45;
  box.home_m = Eigen::Vector3d(0.15, 0.63, 0.19);
  return box;
}

TEST(TargetBox, TakesTheTaskSpaceAndTheWayDownToHomeOnly) {
  const TargetBox box = bin_box();
  EXPECT_EQ(box.refuses({0.45, 0.0, 0.05}), "");
  EXPECT_EQ(box.refuses({0.64, -0.29, 0.44}), "");          // a corner, near the top
  EXPECT_EQ(box.refuses({0.15, 0.63, 0.19}), "");           // home
  EXPECT_EQ(box.refuses({0.15, 0.63, 0.40}), "");           // straight above it (the carry)
  EXPECT_NE(box.refuses({0.70, 0.0, 0.05}), "");            // past the x+ wall
  EXPECT_NE(box.refuses({0.45, 0.0, -0.05}), "");           // under the floor
  EXPECT_NE(box.refuses({0.45, 0.0, 0.50}), "");            // over the top
  EXPECT_NE(box.refuses({0.30, 0.63, 0.30}), "");           // beside home
  EXPECT_NE(box.refuses({0.45, 0.0, std::nan("")}), "");
  EXPECT_NE(box.refuses({0.70, 0.0, 0.05}).find("outside the task-space box"), std::string::npos);
}

TEST(SafeArm, ATargetOutsideTheBoxNeverReachesTheArmAndStopsTheRun) {
  RecordingArm inner;
  FaultLatch faults;
  CommandLog log;
  int stops = 0;
  SafeArm arm(inner, bin_box(), faults, log, [&] { ++stops; });
  EXPECT_TRUE(arm.reachable(at(0.45, 0, 0.1)));
  EXPECT_FALSE(arm.reachable(at(0.9, 0, 0.1)));  // the attempt tries another grasp
  EXPECT_FALSE(faults.raised());
  EXPECT_EQ(arm.move_to(at(0.45, 0, 0.1)), trial::MotionStatus::kDone);
  EXPECT_EQ(arm.move_linear(at(0.45, 0, 0.6), 60, nullptr), trial::MotionStatus::kUnreachable);  // over the top
  EXPECT_EQ(inner.calls, std::vector<std::string>{"move_to"});
  EXPECT_TRUE(faults.raised());
  EXPECT_NE(faults.reason().find("move_linear refused"), std::string::npos) << faults.reason();
  EXPECT_EQ(stops, 1);
  // Nothing more reaches the arm.
  EXPECT_EQ(arm.move_home(), trial::MotionStatus::kUnreachable);
  EXPECT_EQ(arm.move_to(at(0.45, 0, 0.1)), trial::MotionStatus::kUnreachable);
  EXPECT_FALSE(arm.reachable(at(0.45, 0, 0.1)));
  EXPECT_EQ(inner.calls.size(), 1u);
  EXPECT_EQ(stops, 1);
  EXPECT_EQ(log.of_kind("fault").size(), 1u);
}

TEST(SafeArm, AnErrorFromTheArmIsLatchedOnceAndTheRefereeReportsIt) {
  RecordingArm inner;
  FakeGripper fingers;
  FaultLatch faults;
  CommandLog log;
  int stops = 0;
  SafeArm arm(inner, bin_box(), faults, log, [&] { ++stops; throw std::runtime_error("the stop failed too"); });
  SafeGripper gripper(fingers, arm, faults);
  RealReferee referee({"a"}, gripper, arm, faults, log, {}, [] { return 1.0; });
  inner.fail = true;
  EXPECT_EQ(arm.move_to(at(0.45, 0, 0.1)), trial::MotionStatus::kUnreachable);
  EXPECT_EQ(faults.reason(), "arm: move: the robot is in safety mode PROTECTIVE_STOP");  // not prefixed twice
  EXPECT_EQ(referee.failure(), faults.reason());
  EXPECT_EQ(stops, 1);
  EXPECT_EQ(log.of_kind("fault").size(), 2u);  // the fault, and the failed stop
  gripper.close(60);                           // nothing reaches the gripper either
  EXPECT_FALSE(fingers.held);
}

TEST(SafeGripper, AFaultedGripperStopsTheRunNamingItsStatus) {
  RecordingArm inner;
  FakeGripper fingers;
  FaultLatch faults;
  CommandLog log;
  SafeArm arm(inner, bin_box(), faults, log);
  std::string status;
  SafeGripper gripper(fingers, arm, faults, [&] { return status; });
  gripper.close(60);
  EXPECT_FALSE(faults.raised());
  status = "the gripper is not active any more (STA 0, FLT 14)";
  gripper.open(0.085);
  EXPECT_EQ(faults.reason(), "gripper: open: the gripper is not active any more (STA 0, FLT 14)");
  EXPECT_EQ(arm.move_home(), trial::MotionStatus::kUnreachable);
  EXPECT_TRUE(inner.calls.empty());
}

// A pick, a slip and a miss as run_attempt asks the referee.
TEST(RealReferee, BelievesTheGripperAndAsksWhereAReleasedObjectWent) {
  RecordingArm arm;
  FakeGripper gripper;
  FaultLatch faults;
  CommandLog log;
  std::vector<std::string> asked;
  RealReferee::Where answer = RealReferee::Where::kDropBox;
  RealReferee referee({"cup", "box"}, gripper, arm, faults, log,
                      [&](const std::string& object, RealReferee::Where suggested) {
                        asked.push_back(object + " " + to_string(suggested));
                        return answer;
                      },
                      [] { return 0.0; });
  auto count = [&](auto pred) {
    int n = 0;
    for (const auto& v : referee.objects()) n += pred(v) ? 1 : 0;
    return n;
  };
  auto in_task = [](const trial::ObjectView& v) { return v.in_task_space; };
  EXPECT_EQ(count(in_task), 2);
  // Picked: held over the bin, let go at home.
  arm.at = at(0.45, 0, 0.3);
  gripper.close(60);
  EXPECT_EQ(count([](const trial::ObjectView& v) { return v.in_gripper && v.name == "cup"; }), 1);
  EXPECT_EQ(count(in_task), 1);
  arm.move_home();
  gripper.open(0.085);
  EXPECT_EQ(count([](const trial::ObjectView& v) { return v.in_drop_box && v.name == "cup"; }), 1);
  EXPECT_EQ(asked, std::vector<std::string>{"cup drop box"});
  // Slipped while lifting: the operator says it fell back.
  arm.at = at(0.45, 0, 0.3);
  gripper.close(60);
  EXPECT_EQ(count([](const trial::ObjectView& v) { return v.in_gripper && v.name == "box"; }), 1);  // after the close
  answer = RealReferee::Where::kTaskSpace;
  gripper.open(0.085);
  EXPECT_EQ(count(in_task), 1);
  EXPECT_EQ(asked.back(), "box task-space");
  // Closed on nothing: nothing to ask.
  gripper.object_between = false;
  gripper.close(60);
  EXPECT_EQ(count(in_task), 1);
  EXPECT_EQ(asked.size(), 2u);
  EXPECT_EQ(referee.remaining(), 1);
  EXPECT_EQ(referee.object_near({0.45, 0, 0}), "");  // a real cell cannot tell
}

TEST(RealReferee, UnattendedItTakesTheDefault) {
  RecordingArm arm;
  FakeGripper gripper;
  FaultLatch faults;
  CommandLog log;
  RealReferee referee({"cup"}, gripper, arm, faults, log, {}, [] { return 0.0; });
  arm.at = at(0.45, 0, 0.3);
  gripper.close(60);
  referee.objects();
  gripper.open(0.085);  // let go away from home: back in the task-space
  EXPECT_EQ(referee.remaining(), 1);
  gripper.close(60);
  referee.objects();
  arm.move_home();
  gripper.open(0.085);
  referee.objects();
  EXPECT_EQ(referee.remaining(), 0);
  EXPECT_NE(log.text().find("cup is no longer held (at home): it went to the drop box (unattended)"), std::string::npos)
      << log.text();
}

TEST(TerminalPrompt, ReadsTheAnswerOrTakesTheDefault) {
  std::istringstream in("t\n\nx\no\n");
  std::ostringstream out;
  const RealReferee::Ask ask = terminal_prompt(in, out);
  EXPECT_EQ(ask("cup", RealReferee::Where::kDropBox), RealReferee::Where::kTaskSpace);
  EXPECT_EQ(ask("cup", RealReferee::Where::kDropBox), RealReferee::Where::kDropBox);  // Enter
  EXPECT_EQ(ask("cup", RealReferee::Where::kDropBox), RealReferee::Where::kOutside);  // "x" asked again, then "o"
  EXPECT_EQ(ask("cup", RealReferee::Where::kTaskSpace), RealReferee::Where::kTaskSpace);  // end of input
  EXPECT_NE(out.str().find("Where did cup go? [d]rop box, [t]ask-space, [o]utside (Enter: drop box): "),
            std::string::npos);
  EXPECT_NE(out.str().find("(answer d, t or o)"), std::string::npos);
}

TEST(DryArm, WritesTheProgramsTheArmWouldSendAndSendsNothing) {
  const robot::ArmModel model = robot::ArmModel::from_urdf_file(BINPICK_UR5_URDF);
  CommandLog log;
  ArmConfig config;
  DryArm arm(model, config, config.home_joints, log);
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
  down.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  down.translation() = Eigen::Vector3d(0.45, 0.0, 0.2);
  ASSERT_TRUE(arm.reachable(down));
  EXPECT_EQ(arm.move_to(down), trial::MotionStatus::kDone);
  EXPECT_LT((arm.tcp().translation() - down.translation()).norm(), 1e-6);
  Eigen::Isometry3d low = down;
  low.translation().z() = 0.05;
  EXPECT_EQ(arm.move_linear(low, 60, nullptr), trial::MotionStatus::kDone);
  EXPECT_EQ(arm.move_linear(down, std::numeric_limits<double>::infinity(), nullptr), trial::MotionStatus::kDone);
  EXPECT_EQ(arm.move_home(), trial::MotionStatus::kDone);
  ASSERT_EQ(arm.programs().size(), 4u);
  EXPECT_EQ(arm.programs()[0], movej_program(config, *nearest_solution(model, config, down, config.home_joints)));
  EXPECT_EQ(arm.programs()[1].rfind("def binpick_guarded_descent():", 0), 0u);
  EXPECT_EQ(arm.programs()[2].rfind("def binpick_line():\n  movel(p[0.450000, 0.000000, 0.200000", 0), 0u)
      << arm.programs()[2];
  EXPECT_EQ(arm.programs()[3], movej_program(config, config.home_joints));
  EXPECT_EQ(log.of_kind("urscript (dry run, not sent)").size(), 4u);
  EXPECT_FALSE(arm.reachable(Eigen::Isometry3d(Eigen::Translation3d(3, 0, 0))));
}

TEST(CommandLog, EntriesAreTimestampedAndProgramsIndented) {
  std::ostringstream mirror;
  CommandLog log(&mirror);
  log.add("urscript", "def p():\n  stopj(2.0)\nend\n");
  log.add("fault", "a stop");
  const std::string text = log.text();
  EXPECT_EQ(text, mirror.str());
  EXPECT_NE(text.find("Z urscript: def p():\n      stopj(2.0)\n    end\n"), std::string::npos) << text;
  EXPECT_EQ(text.substr(4, 1), "-");  // 2026-...
  EXPECT_EQ(log.of_kind("fault"), std::vector<std::string>{"a stop"});
}

}  // namespace
}  // namespace binpick::driver
