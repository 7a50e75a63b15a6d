// binpick-driver: the real cell's side of binpick (a UR5 on a CB3 controller,
// a Robotiq 2F-85 on its URCap socket, a Kinect V1). This first form checks
// the cell:
// `binpick-driver status` asks the dashboard server, the RTDE interface and
// the gripper what state they are in; `binpick-driver capture` takes a depth
// frame from the Kinect for `binpick plan`; `binpick-driver check CELL`
// validates a cell file (driver/cell_file.hpp) and the arm's reach over its
// task-space, contacting nothing. Exit codes: 0 every interface answered (the
// cell file is valid and every task-space corner reachable), 2 bad usage, an
// interface that did not answer properly, or a bad cell file.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/app.hpp"
#include "cli/driver_run.hpp"

#include "binpick/driver/cell_file.hpp"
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

struct CheckOptions {
  std::string cell;  ///< the cell file
  std::string urdf;  ///< the arm model ("" = models/ur5/ur5.urdf of the data folder)
};

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char text[160];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

std::string vec3(const Eigen::Vector3d& v) { return fmt("[%.3f, %.3f, %.3f]", v.x(), v.y(), v.z()); }

/// A pose as translation [m] and rotation vector [rad] (the controller's p[...] form).
std::string pose_text(const Eigen::Isometry3d& X) {
  const binpick::driver::urscript::Pose p = isometry_to_pose(X);
  return "translation " + vec3(X.translation()) + " m, rotation vector " + fmt("[%.4f, %.4f, %.4f]", p[3], p[4], p[5]) +
         " rad";
}

int check(const CheckOptions& o) {
  const CellFile cell = read_cell_file(o.cell);
  const std::string urdf = o.urdf.empty() ? binpick::cli::default_urdf() : o.urdf;
  const binpick::robot::ArmModel model = binpick::robot::ArmModel::from_urdf_file(urdf);
  const ReachReport reach = check_reach(cell, model);

  // The summary: what the file says, in the words of the pick loop.
  const CellController& c = cell.controller;
  const CellGripper& g = cell.gripper;
  const CellCamera& k = cell.camera;
  const binpick::Intrinsics& K = k.intrinsics;
  const CellTaskSpace& t = cell.task_space;
  const CellLimits& l = cell.limits;
  std::cout << "cell file " << o.cell << ": valid\n"
            << "controller  " << c.address << ": rtde " << c.rtde_port << " at " << fmt("%g", c.rtde_frequency_hz)
            << " Hz (stale after " << c.stale_periods << " periods, " << fmt("%.1f", 1000.0 * c.stale_after_s())
            << " ms), script " << c.script_port << ", dashboard " << c.dashboard_port << "\n"
            << "gripper     " << g.address << ":" << g.port << ": speed " << fmt("%g", g.speed_m_s)
            << " m/s, opening force " << fmt("%g", g.open_force_n) << " N, timeout " << g.timeout_ms << " ms\n"
            << "camera      " << to_string(k.source) << " "
            << (k.source == CameraSource::kKinect ? "device " + std::to_string(k.device_index)
                                                  : k.host + ":" + std::to_string(k.port))
            << ", " << K.width << " x " << K.height << " px, " << fmt("fx %g, fy %g", K.fx, K.fy)
            << fmt(", principal point (%g, %g)", K.cx, K.cy) << "\n"
            << "            X_world_camera " << pose_text(camera_model(cell).X_world_camera) << "\n"
            << "arm         X_world_base " << pose_text(cell.X_world_base) << "\n"
            << "            TCP offset (tool0 to TCP) " << pose_text(cell.X_tool0_tcp) << "\n"
            << "            home joints [rad] " << joined({cell.home_joints_rad[0], cell.home_joints_rad[1],
                                                          cell.home_joints_rad[2], cell.home_joints_rad[3],
                                                          cell.home_joints_rad[4], cell.home_joints_rad[5]},
                                                         4)
            << (reach.home_within_limits ? "" : " (OUTSIDE the model's joint limits)") << "\n"
            << "            home TCP at " << vec3(reach.X_world_home_tcp.translation()) << " m (world)"
            << (reach.home_over_task_space ? ", seen over the task-space: the arm hides objects at home" : ", out of the camera's view of the task-space") << "\n"
            << "task-space  floor centre " << vec3(t.centre_m) << " m, "
            << fmt("%.3f x %.3f m, height %.3f m", 2 * t.half_extent_m.x(), 2 * t.half_extent_m.y(), t.height_m)
            << (t.walls ? fmt(", walls %.3f m", t.wall_height_m) : std::string(", no walls")) << "\n"
            << "limits      joints " << fmt("%g rad/s, %g rad/s^2", l.joint_speed_rad_s, l.joint_accel_rad_s2)
            << "; descent " << fmt("%g m/s, %g m/s^2", l.descent_speed_m_s, l.descent_accel_m_s2) << "\n";

  // The reach table.
  const int corners = 4;  // the floor's; the top's are reported with the grid
  const int grid = reach.total() - corners;
  const int grid_reached = reach.reached() - reach.corners_reached();
  std::cout << "reach (" << model.source() << "; TCP pointing down, closing along world x and along world y; floor + "
            << fmt("%.0f", 1000 * kReachFloorClearance_m) << " mm and top):\n"
            << "  floor corners  " << reach.corners_reached() << " / " << corners << "\n"
            << "  the rest       " << grid_reached << " / " << grid << " (the top's corners, a 5 x 5 grid at both heights)\n"
            << "  all            " << reach.reached() << " / " << reach.total() << "\n";
  for (const ReachPoint& p : reach.points) {
    if (p.reached()) continue;
    std::cout << "  " << (p.corner ? "UNREACHABLE " : "warning: unreachable ") << p.name << " at " << vec3(p.p_world_m)
              << ": closing x " << binpick::robot::to_string(p.closing_x) << ", closing y "
              << binpick::robot::to_string(p.closing_y) << "\n";
  }
  if (!reach.home_within_limits) {
    throw std::runtime_error(o.cell + ": arm.home_joints_rad: outside the joint limits of " + model.source());
  }
  const std::vector<const ReachPoint*> missed = reach.unreachable_corners();
  if (!missed.empty()) {
    std::string names;
    for (const ReachPoint* p : missed) names += (names.empty() ? "" : ", ") + p->name;
    throw std::runtime_error(o.cell + ": task_space: " + std::to_string(missed.size()) + " of " +
                             std::to_string(corners) + " floor corners out of the arm's reach (" + names + ")");
  }
  std::cout << "ok: every corner of the task-space's floor is within reach\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"binpick-driver: the real cell's side of binpick (UR5 on a CB3 controller, Robotiq 2F-85 gripper, "
               "Kinect V1), linking the same grasp core as the simulator: it checks the cell's interfaces (status), "
               "takes Kinect depth frames for binpick plan (capture), validates a cell file (check) and runs the "
               "clear-the-bin loop on the cell (run: a dry run unless --execute). binpick serve is a virtual cell "
               "to try it on.\nExit codes: 0 success, 2 bad usage, an interface that did not answer properly, a bad "
               "cell file, or a run that ended on a fault.",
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
  CheckOptions ch;
  CLI::App* chk = app.add_subcommand(
      "check", "Read and validate a cell file (controller, gripper, camera, arm, task-space, limits; "
               "include/binpick/driver/cell_file.hpp describes it, scenes/cells/example_ur5_cell.yaml is an "
               "example), print what it says, and check with the closed-form IK that the TCP, pointing down, reaches "
               "every corner of the task-space box and a 5 x 5 x 2 grid inside. Contacts no server. Exit 0 when the "
               "file is valid and every corner is reachable, 2 otherwise (the message names the file)");
  chk->add_option("CELL", ch.cell, "The cell file (YAML)")->required();
  chk->add_option("--urdf", ch.urdf, "The arm's URDF (default: models/ur5/ur5.urdf of $BINPICK_DATA_DIR or the "
                                     "source tree)")
      ->check(CLI::ExistingFile);
  std::function<int()> run;
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  binpick::cli::add_driver_run_command(app, command, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return binpick::cli::exit_for(app, e);
  }
  try {
    if (run) return run();
    if (chk->parsed()) return check(ch);
    return k->parsed() ? capture(c) : status(o);
  } catch (const std::exception& e) {
    std::cerr << "binpick-driver: error: " << e.what() << "\n";
    return 2;
  }
}
