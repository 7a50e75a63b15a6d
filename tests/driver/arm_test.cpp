// trial::Arm on the UR5 driver (driver::Arm), against a loopback fake
// controller (FakeController: RTDE + secondary interface playing the
// programs it receives).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <thread>
#include <vector>

#include "binpick/driver/arm.hpp"
#include "driver/fake_controller.hpp"

namespace binpick::driver {
namespace {

using namespace std::chrono_literals;
using testing::FakeController;

const robot::ArmModel& ur5() {
  static const robot::ArmModel model = robot::ArmModel::from_urdf_file(BINPICK_UR5_URDF);
  return model;
}

/// A fake controller and an arm connected to it.
struct Rig {
  explicit Rig(const ArmConfig& config = ArmConfig(), FakeController::Options options = FakeController::Options())
      : fake(ur5(), with_registers(options, config)) {
    rtde.connect("127.0.0.1", fake.rtde_port(), 2000ms);
    Arm::start_rtde(rtde, config, 250.0);
    script = urscript::ScriptSender::connect("127.0.0.1", fake.script_port(), 2000ms);
    arm = std::make_unique<Arm>(rtde, script, ur5(), config);
  }
  static FakeController::Options with_registers(FakeController::Options options, const ArmConfig& config) {
    options.status_register = config.status_register;
    options.force_register = config.force_register;
    options.X_tool0_tcp = config.X_tool0_tcp;
    return options;
  }
  FakeController fake;
  RtdeClient rtde;
  urscript::ScriptSender script;
  std::unique_ptr<Arm> arm;
};

Eigen::Isometry3d world_tcp(const ArmConfig& config, const robot::Joints& q) {
  return config.X_world_base * ur5().forward(q) * config.X_tool0_tcp;
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

ArmConfig offset_config() {
  ArmConfig config;
  config.X_world_base = Eigen::Translation3d(0.1, -0.2, 0.05) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ());
  config.status_register = 3;
  config.force_register = 5;
  return config;
}

TEST(TrialArm, MoveToReachesAReachablePoseAndMoveHomeGoesHome) {
  const ArmConfig config = offset_config();
  Rig rig(config);
  trial::Arm& arm = *rig.arm;  // what run_attempt sees
  // At the start the arm is at the ready pose: tcp() agrees with it.
  EXPECT_LT((arm.tcp().translation() - world_tcp(config, config.home_joints).translation()).norm(), 1e-6);

  robot::Joints goal;
  goal << 2.8, -1.3, 1.7, -1.9, -1.5, 0.4;
  const Eigen::Isometry3d target = world_tcp(config, goal);
  ASSERT_TRUE(arm.reachable(target));
  const std::optional<robot::Joints> q = rig.arm->solve(target);
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(arm.move_to(target), trial::MotionStatus::kDone);
  EXPECT_LT((rig.fake.joints() - *q).cwiseAbs().maxCoeff(), config.arrival_tolerance_rad);
  EXPECT_LT((arm.tcp().translation() - target.translation()).norm(), 1e-3);
  EXPECT_LT(angle_between(arm.tcp().linear(), target.linear()), 1e-2);
  ASSERT_EQ(rig.fake.programs().size(), 1u);
  EXPECT_NE(rig.fake.programs()[0].find("movej(["), std::string::npos);

  EXPECT_EQ(arm.move_home(), trial::MotionStatus::kDone);
  EXPECT_LT((rig.fake.joints() - config.home_joints).cwiseAbs().maxCoeff(), config.arrival_tolerance_rad);
  EXPECT_EQ(rig.fake.programs().size(), 2u);
  // home_tcp() (the DH model's forward kinematics) is where the controller
  // says the TCP is at home.
  EXPECT_LT((arm.home_tcp().translation() - arm.tcp().translation()).norm(), 1e-3);
  EXPECT_LT(angle_between(arm.home_tcp().linear(), arm.tcp().linear()), 1e-2);
}

TEST(TrialArm, AnUnreachablePoseReturnsUnreachableAndSendsNothing) {
  Rig rig;
  trial::Arm& arm = *rig.arm;
  Eigen::Isometry3d far = arm.tcp();
  far.translation() += Eigen::Vector3d(3.0, 0.0, 0.0);  // the UR5 reaches 0.85 m
  EXPECT_FALSE(arm.reachable(far));
  EXPECT_EQ(arm.move_to(far), trial::MotionStatus::kUnreachable);
  trial::ContactReport contact;
  EXPECT_EQ(arm.move_linear(far, 20.0, &contact), trial::MotionStatus::kUnreachable);
  std::this_thread::sleep_for(50ms);
  EXPECT_TRUE(rig.fake.programs().empty());
  EXPECT_LT((rig.fake.joints() - ArmConfig().home_joints).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(TrialArm, MoveLinearStopsOnContactWithTheForceAndArrivesWhenThereIsNothing) {
  ArmConfig config;
  config.X_world_base = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.1));  // base 10 cm above the world
  config.status_register = 2;
  config.force_register = 7;
  FakeController::Options options;
  options.contact_force_n = 31.5;
  Rig rig(config, options);
  trial::Arm& arm = *rig.arm;

  const Eigen::Isometry3d start = arm.tcp();
  const double contact_z_base = start.translation().z() - 0.1 - 0.05;  // 5 cm below the start, base frame
  rig.fake.set_contact_z(contact_z_base);
  Eigen::Isometry3d below = start;
  below.translation().z() -= 0.10;
  trial::ContactReport contact;
  ASSERT_EQ(arm.move_linear(below, 20.0, &contact), trial::MotionStatus::kContact);
  EXPECT_FALSE(contact.with_environment);
  EXPECT_DOUBLE_EQ(contact.force_n, 31.5);
  EXPECT_NE(contact.what.find("31.5 N"), std::string::npos) << contact.what;
  const double contact_z_world = contact_z_base + 0.1;
  const std::size_t z_at = contact.what.find("z = ");
  ASSERT_NE(z_at, std::string::npos) << contact.what;
  EXPECT_NEAR(std::stod(contact.what.substr(z_at + 4)), contact_z_world, 1e-3) << contact.what;
  EXPECT_NEAR(arm.tcp().translation().z(), contact_z_world, 1e-3);
  EXPECT_LT((arm.tcp().translation().head<2>() - start.translation().head<2>()).norm(), 1e-3);
  ASSERT_EQ(rig.fake.programs().size(), 1u);
  EXPECT_NE(rig.fake.programs()[0].find("write_output_integer_register(2, outcome)"), std::string::npos);
  EXPECT_NE(rig.fake.programs()[0].find("write_output_float_register(7, contact_force)"), std::string::npos);
  EXPECT_NE(rig.fake.programs()[0].find("if contact_force > 20.000000:"), std::string::npos);

  // Nothing there: it arrives (the status register still says kContact from
  // the descent before until the new one starts).
  rig.fake.set_contact_z(-std::numeric_limits<double>::infinity());
  Eigen::Isometry3d further = arm.tcp();
  further.translation().z() -= 0.03;
  contact = trial::ContactReport();
  EXPECT_EQ(arm.move_linear(further, 20.0, &contact), trial::MotionStatus::kDone);
  EXPECT_LT((arm.tcp().translation() - further.translation()).norm(), 1e-3);
  EXPECT_LT(angle_between(arm.tcp().linear(), start.linear()), 1e-3);  // the orientation is kept
  EXPECT_EQ(rig.fake.programs().size(), 2u);
  EXPECT_THROW(arm.move_linear(further, 0.0, &contact), std::invalid_argument);  // the limit is (0, 150]
}

TEST(TrialArm, AProtectiveStopDuringAMoveIsAnErrorNamingTheMode) {
  Rig rig;
  trial::Arm& arm = *rig.arm;
  robot::Joints goal;
  goal << 2.8, -1.3, 1.7, -1.9, -1.5, 0.4;
  rig.fake.protective_stop_on_next_move();
  try {
    arm.move_to(world_tcp(ArmConfig(), goal));
    FAIL() << "no error";
  } catch (const ArmError& e) {
    EXPECT_NE(std::string(e.what()).find("PROTECTIVE_STOP"), std::string::npos) << e.what();
  }
  // Still stopped: the next move is refused before anything is sent.
  EXPECT_THROW(arm.move_home(), ArmError);
  EXPECT_EQ(rig.fake.programs().size(), 1u);
}

TEST(TrialArm, RotationVectorsAndTransformsRoundTrip) {
  const std::vector<Eigen::Vector3d> vectors = {
      {0, 0, 0},          {1e-14, 0, 0},        {0.3, -0.2, 0.1},          {0, 0, M_PI / 2},
      {-2.0, 1.0, 0.5},   {0, M_PI - 1e-9, 0},  Eigen::Vector3d(1, 1, 1).normalized() * M_PI,
      {0, 0, -M_PI + 1e-7}, Eigen::Vector3d(1, -2, 3).normalized() * (M_PI - 1e-4)};
  for (const Eigen::Vector3d& r : vectors) {
    const urscript::Pose pose = {0.1, -0.2, 0.3, r.x(), r.y(), r.z()};
    const Eigen::Isometry3d X = pose_to_isometry(pose);
    const double angle = r.norm();
    const Eigen::Matrix3d expected =
        angle > 0 ? Eigen::AngleAxisd(angle, r / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
    EXPECT_LT((X.linear() - expected).cwiseAbs().maxCoeff(), 1e-12) << r.transpose();
    EXPECT_EQ(X.translation(), Eigen::Vector3d(0.1, -0.2, 0.3));
    const urscript::Pose back = isometry_to_pose(X);
    const Eigen::Vector3d r_back(back[3], back[4], back[5]);
    EXPECT_LE(r_back.norm(), M_PI + 1e-12);
    EXPECT_LT((pose_to_isometry(back).linear() - X.linear()).cwiseAbs().maxCoeff(), 1e-9) << r.transpose();
    // The vector itself comes back, but for angle pi, where r and -r are one rotation.
    if (angle < M_PI - 1e-6) EXPECT_LT((r_back - r).norm(), 1e-9) << r.transpose();
    else EXPECT_LT(std::min((r_back - r).norm(), (r_back + r).norm()), 1e-6) << r.transpose();
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(back[static_cast<std::size_t>(i)], pose[static_cast<std::size_t>(i)]);
  }
}

TEST(TrialArm, BadConfigurationsAreRefused) {
  const auto refused = [](const std::function<void(ArmConfig&)>& change) {
    ArmConfig config;
    change(config);
    EXPECT_THROW(config.validate(), std::invalid_argument);
  };
  refused([](ArmConfig& c) { c.joint_speed_rad_s = 0.0; });
  refused([](ArmConfig& c) { c.descent_speed_m_s = 0.3; });
  refused([](ArmConfig& c) { c.motion_timeout_s = 61.0; });
  refused([](ArmConfig& c) { c.status_register = 24; });
  refused([](ArmConfig& c) { c.force_register = -1; });
  refused([](ArmConfig& c) { c.arrival_tolerance_rad = std::nan(""); });
  refused([](ArmConfig& c) { c.X_world_base.linear() *= 2.0; });
  refused([](ArmConfig& c) { c.home_joints[0] = std::nan(""); });
  EXPECT_NO_THROW(ArmConfig().validate());
  EXPECT_EQ(Arm::rtde_outputs(offset_config()).back(), "output_double_register_5");
  EXPECT_EQ(Arm::rtde_outputs(offset_config())[rtde::kStateOutputs.size()], "output_int_register_3");
}

}  // namespace
}  // namespace binpick::driver
