// The virtual cell in-process: a hard hit raises a protective stop that the
// dashboard reports and unlocks, programs are refused meanwhile, and the
// RTDE state follows the simulated arm.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "binpick/driver/arm.hpp"
#include "binpick/driver/dashboard.hpp"
#include "binpick/driver/rtde.hpp"
#include "binpick/driver/urscript.hpp"
#include "binpick/objects/catalog.hpp"
#include "binpick/robot/kinematics.hpp"
#include "binpick/serve/virtual_cell.hpp"
#include "binpick/sim/cell.hpp"

namespace binpick::serve {
namespace {

using namespace std::chrono_literals;

std::unique_ptr<sim::TrialCell> empty_bin() {
  sim::SceneSpec spec;
  spec.environment = "bin";
  static const objects::Catalog catalog = objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  return std::make_unique<sim::TrialCell>(spec, catalog, sim::TrialCellConfig{});
}

VirtualCellConfig free_ports(double time_scale) {
  VirtualCellConfig c;
  c.rtde_port = c.script_port = c.dashboard_port = c.gripper_port = c.depth_port = 0;
  c.time_scale = time_scale;
  return c;
}

bool contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

TEST(VirtualCellPhysics, AHardHitOnTheBinIsAProtectiveStopTheDashboardUnlocks) {
  VirtualCell vc(empty_bin(), free_ports(5.0));
  const VirtualCellPorts ports = vc.ports();
  driver::ArmConfig config;
  config.X_world_base = vc.geometry().X_world_base;
  config.X_tool0_tcp = vc.geometry().X_tool0_tcp;
  const robot::ArmModel model = robot::ArmModel::from_urdf_file(BINPICK_UR5_URDF);
  // The TCP pointing down 4 cm under the bin's floor, at its middle: a
  // joint move there drives the fingers into the floor.
  Eigen::Isometry3d below = Eigen::Isometry3d::Identity();
  below.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  below.translation() = vc.geometry().workspace.task_centre_m + Eigen::Vector3d(0, 0, -0.04);
  const auto q = driver::nearest_solution(model, config, below, vc.geometry().home_joints);
  ASSERT_TRUE(q.has_value());

  driver::DashboardClient dashboard = driver::DashboardClient::connect("127.0.0.1", ports.dashboard);
  EXPECT_EQ(dashboard.safety_mode(), driver::SafetyMode::kNormal);
  EXPECT_EQ(dashboard.robot_mode(), driver::RobotMode::kRunning);
  driver::urscript::ScriptSender script = driver::urscript::ScriptSender::connect("127.0.0.1", ports.script);
  script.send(driver::movej_program(config, *q));
  for (int i = 0; i < 200 && dashboard.safety_mode() != driver::SafetyMode::kProtectiveStop; ++i)
    std::this_thread::sleep_for(50ms);
  ASSERT_EQ(dashboard.safety_mode(), driver::SafetyMode::kProtectiveStop);
  EXPECT_TRUE(contains(vc.events(), "protective stop: the robot hit the cell with")) << vc.events().back();

  // RTDE says so too, and the arm stopped above where it was sent.
  driver::RtdeClient rtde;
  rtde.connect("127.0.0.1", ports.rtde);
  driver::Arm::start_rtde(rtde, config);
  const driver::rtde::RobotState s = driver::rtde::robot_state(rtde.receive_latest(1000ms));
  EXPECT_EQ(s.safety_mode, int(driver::SafetyMode::kProtectiveStop));
  const Eigen::Isometry3d tcp = config.X_world_base * driver::pose_to_isometry(s.tcp_pose);
  EXPECT_GT(tcp.translation().z(), below.translation().z() + 0.02);

  // A program now is refused.
  script.send(driver::movej_program(config, vc.geometry().home_joints));
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(contains(vc.events(), "refused 'binpick_move': the robot is in PROTECTIVE_STOP"));

  // Unlocked 5 s (of the cell's clock) after it happened, then it moves again.
  for (int i = 0; i < 100; ++i) {
    try {
      dashboard.unlock_protective_stop();
      break;
    } catch (const driver::DashboardError&) {
      std::this_thread::sleep_for(100ms);
    }
  }
  EXPECT_EQ(dashboard.safety_mode(), driver::SafetyMode::kNormal);
  script.send(driver::movej_program(config, vc.geometry().home_joints));
  for (int i = 0; i < 200; ++i) {
    const auto now = driver::rtde::robot_state(rtde.receive_latest(1000ms));
    robot::Joints at;
    for (int j = 0; j < 6; ++j) at[j] = now.q_rad[static_cast<std::size_t>(j)];
    if ((at - vc.geometry().home_joints).cwiseAbs().maxCoeff() < 0.002) break;
    std::this_thread::sleep_for(50ms);
  }
  const auto home = driver::rtde::robot_state(rtde.receive_latest(1000ms));
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(home.q_rad[static_cast<std::size_t>(j)], vc.geometry().home_joints[j], 0.002);
  EXPECT_EQ(vc.failure(), "");
}

// A recording recipe of the guide's standard outputs reads the simulated
// arm: every name found, the values those of the cell.
TEST(VirtualCellPhysics, ARecorderReadsTheSimulatedArmsState) {
  VirtualCell vc(empty_bin(), free_ports(2.0));
  driver::RtdeClient rtde;
  rtde.connect("127.0.0.1", vc.ports().rtde);
  rtde.negotiate_protocol();
  const std::vector<std::string> recipe = {
      "timestamp", "target_q", "target_qd", "actual_q", "actual_qd", "actual_current", "target_moment",
      "actual_TCP_pose", "target_TCP_pose", "actual_TCP_speed", "actual_TCP_force", "joint_temperatures",
      "robot_mode", "joint_mode", "safety_mode", "safety_status", "runtime_state", "speed_scaling",
      "robot_status_bits", "safety_status_bits", "actual_main_voltage", "output_int_register_0"};
  rtde.setup_outputs(recipe, 125.0);
  rtde.start();
  const driver::rtde::DataPackage first = rtde.receive(1000ms);
  std::this_thread::sleep_for(100ms);
  const driver::rtde::DataPackage p = rtde.receive_latest(1000ms);
  for (const auto& name : recipe) EXPECT_TRUE(p.has(name)) << name;
  EXPECT_GT(p.get<double>("timestamp"), first.get<double>("timestamp"));  // the cell's clock runs
  const auto q = p.get<std::array<double, 6>>("actual_q");
  const auto target = p.get<std::array<double, 6>>("target_q");  // NOLINT: read once
  using Vector6 = std::array<double, 6>;
  using Vector6Int = std::array<std::int32_t, 6>;
  const Vector6 qd = p.get<Vector6>("actual_qd");
  const Vector6 temperatures = p.get<Vector6>("joint_temperatures");
  const Vector6Int modes = p.get<Vector6Int>("joint_mode");
  robot::Joints joints;
  for (std::size_t i = 0; i < 6; ++i) {
    joints[static_cast<int>(i)] = q[i];
    EXPECT_NEAR(q[i], target[i], 0.01) << i;  // holding still
    EXPECT_NEAR(qd[i], 0.0, 0.05) << i;
    EXPECT_DOUBLE_EQ(temperatures[i], 32.0);
    EXPECT_EQ(modes[i], 253);
  }
  // The TCP pose is the flange's forward kinematics times the TCP offset.
  const robot::ArmModel model = robot::ArmModel::from_urdf_file(BINPICK_UR5_URDF);
  const Eigen::Isometry3d expected = model.forward(joints) * vc.geometry().X_tool0_tcp;
  const Eigen::Isometry3d reported = driver::pose_to_isometry(p.get<Vector6>("actual_TCP_pose"));
  EXPECT_LT((expected.translation() - reported.translation()).norm(), 1e-6);
  EXPECT_EQ(p.get<std::int32_t>("robot_mode"), int(driver::RobotMode::kRunning));
  EXPECT_EQ(p.get<std::int32_t>("safety_mode"), int(driver::SafetyMode::kNormal));
  EXPECT_EQ(p.get<std::int32_t>("safety_status"), int(driver::SafetyMode::kNormal));
  EXPECT_EQ(p.get<std::uint32_t>("runtime_state"), 1u);  // stopped: no program
  EXPECT_DOUBLE_EQ(p.get<double>("speed_scaling"), 1.0);
  EXPECT_EQ(p.get<std::uint32_t>("robot_status_bits"), 1u);  // powered, no program running
  EXPECT_EQ(p.get<std::uint32_t>("safety_status_bits"), 1u);  // normal mode
  EXPECT_DOUBLE_EQ(p.get<double>("actual_main_voltage"), 48.0);
  // The servos hold the arm up against gravity: the shoulder's torque is not zero.
  const Vector6 moments = p.get<Vector6>("target_moment");
  EXPECT_GT(std::abs(moments[1]), 1.0);
  // An unknown name is refused as the controller refuses it.
  driver::RtdeClient other;
  other.connect("127.0.0.1", vc.ports().rtde);
  other.negotiate_protocol();
  EXPECT_THROW(other.setup_outputs({"actual_q", "joint_position_deviation_ratio"}, 125.0), driver::RtdeError);
}

TEST(VirtualCellPhysics, ScriptsItDoesNotKnowAreRefusedAndLogged) {
  VirtualCell vc(empty_bin(), free_ports(5.0));
  driver::urscript::ScriptSender script = driver::urscript::ScriptSender::connect("127.0.0.1", vc.ports().script);
  script.send("set_digital_out(1, True)\n");
  script.send("def p():\n  textmsg(\"hello\")\nend\n");
  // A number that does not fit (std::out_of_range from std::stod once
  // escaped the refusal and ended the process), then the cell still listens.
  script.send("stopj(1e999)\n");
  script.send("stopj(2.0)\n");
  for (int i = 0; i < 100 && vc.scripts().size() < 4; ++i) std::this_thread::sleep_for(20ms);
  ASSERT_EQ(vc.scripts().size(), 4u);
  EXPECT_EQ(vc.scripts()[1], "def p():\n  textmsg(\"hello\")\nend\n");
  EXPECT_TRUE(contains(vc.events(), "refused a script: urscript: not understood: 'set_digital_out(1, True)'"));
  EXPECT_TRUE(contains(vc.events(), "refused a script: urscript: not understood: 'textmsg(\"hello\")'"));
  EXPECT_TRUE(contains(vc.events(), "refused a script: urscript: number out of range: 1e999"));
}

TEST(VirtualCellPhysics, BadConfigurationsAreRefusedNamingTheField) {
  VirtualCellConfig c = free_ports(0.0);
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = free_ports(1.0);
  c.faults.push_back({InjectedFault::Kind::kRtdeStall, 0});
  EXPECT_THROW(c.validate(), std::invalid_argument);
  EXPECT_EQ(parse_fault("rtde_stall:8").at_script, 8);
  EXPECT_EQ(parse_fault("gripper_fault:1").kind, InjectedFault::Kind::kGripperFault);
  for (const char* bad : {"rtde_stall", "rtde_stall:0", "rtde_stall:x", "stall:3", "rtde_stall:3x"})
    EXPECT_THROW(parse_fault(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace binpick::serve
