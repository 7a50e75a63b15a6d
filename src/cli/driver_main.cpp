// binpick-driver: the real cell's side of binpick (a UR5 on a CB3 controller,
// a Robotiq 2F-85 on its URCap socket, a Kinect V1). This first form checks
// the cell:
// `binpick-driver status` asks the dashboard server, the RTDE interface and
// the gripper what state they are in; `binpick-driver capture` takes a depth
// frame from the Kinect for `binpick plan`. Exit codes: 0 every interface
// answered, 2 bad usage or an interface that did not answer properly.
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "binpick/driver/dashboard.hpp"
#include "binpick/driver/kinect.hpp"
#include "binpick/driver/robotiq.hpp"
#include "binpick/driver/rtde.hpp"
#include "binpick/io/camera_io.hpp"
#include "binpick/io/depth_io.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/version.hpp"

namespace {

using namespace binpick::driver;

struct StatusOptions {
  std::string robot;                                    ///< the controller's address
  std::string gripper;                                  ///< the gripper's address (default: the robot's)
  std::uint16_t dashboard_port = DashboardClient::kDefaultPort;
  std::uint16_t rtde_port = rtde::kDefaultPort;
  std::uint16_t gripper_port = RobotiqGripper::kDefaultPort;
  bool no_gripper = false;
  int timeout_ms = 2000;
};

std::string joined(const std::array<double, 6>& v, int decimals) {
  std::string out;
  char text[32];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(text, sizeof text, "%s%.*f", i ? " " : "", decimals, v[i]);
    out += text;
  }
  return out;
}

int status(const StatusOptions& o) {
  const Milliseconds timeout(o.timeout_ms);
  DashboardClient dashboard = DashboardClient::connect(o.robot, o.dashboard_port, timeout);
  std::cout << "dashboard " << dashboard.endpoint() << ": " << dashboard.polyscope_version() << "\n"
            << "  robot mode  " << to_string(dashboard.robot_mode()) << "\n"
            << "  safety mode " << to_string(dashboard.safety_mode()) << "\n";

  RtdeClient rtde_client;
  rtde_client.connect(o.robot, o.rtde_port, timeout);
  rtde_client.negotiate_protocol();
  const rtde::ControllerVersion v = rtde_client.controller_version();
  rtde_client.setup_outputs(rtde::kStateOutputs, 125.0);
  rtde_client.start();
  const rtde::RobotState s = rtde::robot_state(rtde_client.receive(timeout));
  rtde_client.pause();
  std::cout << "rtde " << rtde_client.endpoint() << ": controller " << v.major << "." << v.minor << "." << v.bugfix
            << "." << v.build << "\n"
            << "  robot mode " << rtde::robot_mode_name(s.robot_mode) << ", safety mode "
            << rtde::safety_mode_name(s.safety_mode) << ", program " << rtde::runtime_state_name(s.runtime_state)
            << ", speed scaling " << s.speed_scaling << "\n"
            << "  joints [rad]  " << joined(s.q_rad, 4) << "\n"
            << "  tcp [m, rad]  " << joined(s.tcp_pose, 4) << "\n";

  if (!o.no_gripper) {
    RobotiqGripper gripper = RobotiqGripper::connect(o.gripper.empty() ? o.robot : o.gripper, o.gripper_port, timeout);
    const int activation = gripper.get("STA");
    const int position = gripper.position_counts();
    const int object = gripper.get("OBJ");
    char opening[32];
    std::snprintf(opening, sizeof opening, "%.1f", 1000.0 * binpick::driver::robotiq::counts_to_opening(position));
    std::cout << "gripper " << gripper.endpoint() << ": " << (activation == 3 ? "active" : "not active")
              << " (STA " << activation << "), position " << position << " (" << opening << " mm open), OBJ "
              << object << (object == 2 ? " (holding)" : "") << "\n";
  }
  return 0;
}

struct CaptureOptions {
  std::string out;     ///< folder for depth.png and camera.yaml
  std::string camera;  ///< camera YAML with the calibrated intrinsics and pose ("" = Kinect V1 defaults)
  int device = 0;
};

int capture(const CaptureOptions& o) {
  KinectConfig config;
  config.device_index = o.device;
  if (!o.camera.empty()) config.camera = binpick::io::read_camera_yaml(o.camera);
  KinectDepth kinect(config);
  const binpick::trial::DepthFrame frame = kinect.capture();
  binpick::io::OutputSet files;
  files.add("depth.png", binpick::io::encode_depth_png(frame.depth, 0.001));
  files.add("camera.yaml", binpick::io::camera_yaml(frame.camera, "kinect"));
  files.commit(o.out);
  const binpick::DepthSummary summary = binpick::summarize_depth(frame.depth);
  std::cout << "wrote " << o.out << "/depth.png (uint16 mm, 0 = no data; " << summary.valid << " valid pixels) and "
            << o.out << "/camera.yaml\n"
            << "plan on it: binpick plan --depth " << o.out << "/depth.png --intrinsics " << o.out << "/camera.yaml\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"binpick-driver: the real cell's side of binpick (UR5 on a CB3 controller, Robotiq 2F-85 gripper, "
               "Kinect V1), linking the same grasp core as the simulator. This version checks the cell's interfaces "
               "(status) and takes Kinect depth frames for binpick plan (capture); the pick loop on hardware is still "
               "to come.\nExit codes: 0 success, 2 bad usage or an interface that did not answer properly.",
               "binpick-driver"};
  app.set_version_flag("--version", std::string("binpick-driver ") + binpick::kVersion + " (commit " +
                                        binpick::kGitCommit + ")");
  app.require_subcommand(1);
  StatusOptions o;
  const CLI::Validator kNotEmpty([](std::string& v) { return v.empty() ? std::string("an empty address") : std::string(); },
                                 "ADDRESS");
  CLI::App* s = app.add_subcommand("status", "Ask the dashboard server (robot and safety mode), the RTDE interface "
                                             "(controller version, joints, TCP) and the gripper's URCap socket "
                                             "(activation, position, object) what state they are in");
  s->add_option("--robot", o.robot, "The controller's address (host name or IPv4)")
      ->required()
      ->check(kNotEmpty);
  s->add_option("--gripper", o.gripper, "The gripper's address (default: the robot's; the URCap serves it)")
      ->check(kNotEmpty);
  const CLI::Range port(1, 65535);
  s->add_option("--dashboard-port", o.dashboard_port, "Dashboard server port")->check(port)->capture_default_str();
  s->add_option("--rtde-port", o.rtde_port, "RTDE port")->check(port)->capture_default_str();
  s->add_option("--gripper-port", o.gripper_port, "Robotiq URCap socket port")->check(port)->capture_default_str();
  s->add_flag("--no-gripper", o.no_gripper, "Do not ask the gripper");
  s->add_option("--timeout-ms", o.timeout_ms, "Longest wait for a connection or a reply [ms]")
      ->check(CLI::Range(10, 60000))
      ->capture_default_str();
  CaptureOptions c;
  CLI::App* k = app.add_subcommand("capture", "Take one depth frame from the Kinect V1 (libfreenect) and write "
                                              "depth.png (uint16 mm) and camera.yaml, for binpick plan");
  k->add_option("--out", c.out, "Output folder")->required();
  k->add_option("--camera", c.camera, "Camera YAML with the calibrated intrinsics and X_world_camera "
                                      "(default: Kinect V1 intrinsics, identity pose)")
      ->check(CLI::ExistingFile);
  k->add_option("--device", c.device, "libfreenect device number")->check(CLI::Range(0, 7))->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return k->parsed() ? capture(c) : status(o);
  } catch (const std::exception& e) {
    std::cerr << "binpick-driver: error: " << e.what() << "\n";
    return 2;
  }
}
