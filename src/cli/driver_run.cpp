// binpick-driver run --cell CELL --experiment FILE: trial::run_clear on the
// cell the cell file describes, with the experiment's planner configuration,
// writing the same results files as binpick trial. A dry run by default:
// it plans on a real frame and logs every program it would send, and sends
// none; --execute moves the arm.
#include "cli/driver_run.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "binpick/bench/experiment.hpp"
#include "binpick/core/visualize.hpp"
#include "binpick/driver/arm.hpp"
#include "binpick/driver/cell_file.hpp"
#include "binpick/driver/dashboard.hpp"
#include "binpick/driver/depth_stream.hpp"
#include "binpick/driver/gripper.hpp"
#include "binpick/driver/kinect.hpp"
#include "binpick/driver/real_cell.hpp"
#include "binpick/driver/robotiq.hpp"
#include "binpick/driver/rtde.hpp"
#include "binpick/driver/urscript.hpp"
#include "binpick/io/error.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/robot/kinematics.hpp"
#include "binpick/sim/trial_cell.hpp"
#include "binpick/trial/report.hpp"
#include "binpick/version.hpp"

namespace binpick::cli {
namespace {

using namespace binpick::driver;

struct RunOptions {
  std::string cell;
  std::string experiment;
  std::string planner;
  std::vector<std::string> names;
  int objects = 0;
  long long seed = -1;
  int max_attempts = 0;
  bool execute = false;
  bool unattended = false;
  bool verbose = false;
  std::string out;
  std::string urdf;
};

// Plans with binpick::plan() as run_attempt would, and keeps each attempt's
// frame and plan for its stage pictures.
class RecordingPlanner final : public trial::GraspPlanner {
 public:
  PlanResult plan(const PlanConfig& config, const trial::DepthFrame& frame, std::uint64_t seed) override {
    PlanResult r = binpick::plan(config, PlanInput{frame.depth, frame.camera, frame.roi}, seed);
    pictures.push_back(draw_stages(config, PlanInput{frame.depth, frame.camera, frame.roi}, r).overview);
    return r;
  }
  std::vector<cv::Mat> pictures;
};

int run(const RunOptions& o, const std::string& command) {
  const CellFile cell = read_cell_file(o.cell);
  bench::Experiment e = bench::read_experiment(bench::experiment_path(o.experiment));
  if (o.seed >= 0) e.seed = static_cast<std::uint64_t>(o.seed);
  if (o.max_attempts > 0) e.limits.max_attempts = o.max_attempts;
  trial::Method method = e.planners.front();
  if (!o.planner.empty()) method = *trial::method_from_string(o.planner);
  if (method.simulation_only())
    throw io::InputError(o.experiment, "planner " + method.name +
                                           " reads the simulation's truth or its noise-free depth: it cannot run on a "
                                           "real cell (choose one of the core's planners, e.g. gdi)");
  std::vector<std::string> names = o.names;
  if (names.empty()) {
    const int n = o.objects > 0 ? o.objects : e.scene.objects;
    for (int i = 1; i <= n; ++i) names.push_back("object_" + std::to_string(i));
  }
  const std::string out = o.out.empty() ? "results/driver_" + e.name : o.out;
  const robot::ArmModel model = robot::ArmModel::from_urdf_file(o.urdf.empty() ? default_urdf() : o.urdf);
  // As binpick-driver check: a task-space the arm cannot reach at a floor
  // corner is refused before anything connects.
  const ReachReport reach = check_reach(cell, model);
  if (!reach.ok()) {
    std::string corners;
    for (const ReachPoint* p : reach.unreachable_corners()) corners += (corners.empty() ? "" : ", ") + p->name;
    throw io::InputError(o.cell, reach.home_within_limits
                                     ? "task_space: floor corners out of the arm's reach (" + corners + ")"
                                     : "arm.home_joints_rad: outside the joint limits of " + model.source());
  }

  CommandLog log(o.verbose ? &std::cerr : nullptr);
  log.add("start", std::string(o.execute ? "run --execute" : "dry run (nothing is sent to the arm or the gripper)") +
                       ": cell " + o.cell + ", experiment " + e.name + ", planner " + method.name + ", " +
                       std::to_string(names.size()) + " objects");
  FaultLatch faults;
  const ArmConfig arm_config = driver::arm_config(cell);
  const Milliseconds timeout(2000);

  // The camera.
  std::unique_ptr<trial::DepthSource> depth;
  const CameraModel camera = camera_model(cell);
  const trial::Workspace ws = workspace(cell);
  const RegionOfInterest roi = task_space_roi(camera, ws);
  if (cell.camera.source == CameraSource::kStream) {
    StreamDepthConfig sc;
    sc.host = cell.camera.host;
    sc.port = cell.camera.port;
    sc.camera = camera;
    sc.roi = roi;
    sc.timeout = Milliseconds(10000);
    depth = std::make_unique<StreamDepth>(sc);
  } else {
    KinectConfig kc = kinect_config(cell);
    kc.roi = roi;
    depth = std::make_unique<KinectDepth>(kc);
    // Frames that do not fit the intrinsics are refused before anything
    // moves (a stream's size is checked on connecting).
    const trial::DepthFrame probe = depth->capture();
    check_frame_size(cell, probe.depth.cols, probe.depth.rows);
  }

  // The arm and the gripper: the real ones, or the dry run's.
  RtdeClient rtde;
  urscript::ScriptSender script;
  RobotiqGripper robotiq;
  std::unique_ptr<trial::Arm> inner_arm;
  std::unique_ptr<trial::Gripper> inner_gripper;
  std::function<double()> clock;
  std::function<void()> on_fault;
  std::function<std::string()> gripper_check;
  Arm* real_arm = nullptr;
  if (o.execute) {
    DashboardClient dashboard = DashboardClient::connect(cell.controller.address, cell.controller.dashboard_port, timeout);
    const RobotMode mode = dashboard.robot_mode();
    const SafetyMode safety = dashboard.safety_mode();
    log.add("state", std::string("dashboard: robot mode ") + to_string(mode) + ", safety mode " + to_string(safety));
    if (mode != RobotMode::kRunning || safety != SafetyMode::kNormal)
      throw std::runtime_error(dashboard.endpoint() + ": the robot is in " + to_string(mode) + " / " +
                               to_string(safety) + ", not RUNNING / NORMAL: power it on, release the brakes and "
                               "clear any stop at the pendant first");
    rtde.connect(cell.controller.address, cell.controller.rtde_port, timeout);
    Arm::start_rtde(rtde, arm_config, cell.controller.rtde_frequency_hz);
    script = urscript::ScriptSender::connect(cell.controller.address, cell.controller.script_port, timeout);
    ArmConfig ac = arm_config;
    ac.package_timeout = Milliseconds(static_cast<long>(std::ceil(1000.0 * cell.controller.stale_after_s())));
    auto arm = std::make_unique<Arm>(rtde, script, model, ac);
    arm->set_send_log([&log](const std::string& s) { log.add("urscript", s); });
    // The controller's TCP setting against the cell file's: the pose it
    // reports against the flange's forward kinematics times tcp_offset.
    {
      const rtde::RobotState s = arm->state();
      robot::Joints q;
      for (int i = 0; i < 6; ++i) q[i] = s.q_rad[static_cast<std::size_t>(i)];
      const Eigen::Isometry3d expected = robot::ur_forward(robot::UrDh{}, q) * cell.X_tool0_tcp;
      const Eigen::Isometry3d reported = pose_to_isometry(s.tcp_pose);
      const double off_m = (expected.translation() - reported.translation()).norm();
      const double off_rad = Eigen::AngleAxisd(expected.linear().transpose() * reported.linear()).angle();
      if (off_m > 0.002 || off_rad > 0.01) {
        char text[200];
        std::snprintf(text, sizeof text,
                      "arm.tcp_offset does not match the controller's TCP setting: the TCP it reports is %.1f mm and "
                      "%.2f deg from the flange's pose times the offset (set the controller's TCP, or the file's)",
                      1000.0 * off_m, off_rad * 180.0 / M_PI);
        throw io::InputError(o.cell, text);
      }
    }
    real_arm = arm.get();
    clock = [real_arm, &faults, last = 0.0]() mutable {
      if (faults.raised()) return last;  // nothing more is read after a fault
      try {
        last = real_arm->state().timestamp_s;
      } catch (const std::exception&) {
        // the arm's next call latches the fault
      }
      return last;
    };
    on_fault = [&cell, &log, timeout] {
      // A fresh connection: the old one may be the one that failed.
      urscript::ScriptSender stop = urscript::ScriptSender::connect(cell.controller.address, cell.controller.script_port, timeout);
      stop.send(urscript::stopj(2.0) + "\n");
      log.add("urscript", urscript::stopj(2.0) + " (the stop after the fault)");
    };
    inner_arm = std::move(arm);
    robotiq = RobotiqGripper::connect(cell.gripper.address, cell.gripper.port, timeout);
    robotiq.set_send_log([&log](const std::string& line) { log.add("gripper", line); });
    robotiq.activate(Milliseconds(10000));
    inner_gripper = std::make_unique<Gripper>(robotiq, gripper_config(cell));
    gripper_check = [&robotiq] {
      const int sta = robotiq.get("STA"), flt = robotiq.get("FLT");
      if (sta == 3 && flt == 0) return std::string();
      return "the gripper is not active any more (STA " + std::to_string(sta) + ", FLT " + std::to_string(flt) + ")";
    };
  } else {
    inner_arm = std::make_unique<DryArm>(model, arm_config, cell.home_joints_rad, log);
    inner_gripper = std::make_unique<DryGripper>(cell.gripper.speed_m_s, log);
    const auto t0 = std::chrono::steady_clock::now();
    clock = [t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    e.limits.max_attempts = 1;  // the scene does not change: one attempt shows every program
  }
  TargetBox box;
  box.workspace = ws;
  box.height_m = cell.task_space.height_m;
  SafeArm arm(*inner_arm, box, faults, log, on_fault);
  SafeGripper gripper(*inner_gripper, arm, faults, gripper_check);
  RealReferee::Ask ask;
  if (o.execute && !o.unattended) ask = terminal_prompt(std::cin, std::cerr);
  RealReferee referee(names, gripper, arm, faults, log, ask, clock);
  RecordingPlanner planner;
  trial::Cell c;
  c.depth = depth.get();
  c.arm = &arm;
  c.gripper = &gripper;
  c.referee = &referee;
  c.planner = &planner;
  c.workspace = ws;

  // As binpick trial seeds repeat 0 of the experiment.
  const std::uint64_t scene_seed = bench::scene_seed(e, 0);
  const trial::RunConfig rc = bench::run_config(e, method, scene_seed);
  std::cerr << "binpick-driver: " << (o.execute ? "running" : "dry run of") << " " << e.name << " with " << method.name
            << " on " << cell.controller.address << ", " << names.size() << " objects\n";
  trial::RunRecord run = trial::run_clear(c, rc, [&](const trial::AttemptRecord& a) {
    std::cerr << "  attempt " << a.attempt << ": " << (o.execute ? "" : "(dry run) ") << trial::to_string(a.outcome)
              << (a.reason.empty() ? "" : " (" + a.reason + ")") << "; " << referee.remaining() << " left\n";
  });
  run.experiment = e.name;
  run.planner = method.name;
  run.scene_seed = scene_seed;
  if (!o.execute)
    for (auto& a : run.attempts)
      a.reason = "dry run: nothing was sent; the grasp was assumed to hold" + (a.reason.empty() ? "" : "; " + a.reason);
  log.add("end", std::string(trial::to_string(run.end)) + (run.error.empty() ? "" : ": " + run.error));

  trial::ReportProvenance prov;
  prov.version = kVersion;
  prov.git_commit = kGitCommit;
  prov.command = command;
  nlohmann::json cell_info = {{"file", o.cell}, {"controller", cell.controller.address},
                              {"camera", to_string(cell.camera.source)}, {"execute", o.execute},
                              {"unattended", o.unattended}};
  prov.configuration = {{"experiments", nlohmann::json::array({e.to_json()})}, {"cell", cell_info}};
  trial::ExperimentSummaryInput s;
  s.name = e.name;
  s.table = e.table;
  s.label = e.label;
  s.arrangement = sim::to_string(e.scene.arrangement);  // as the operator set the objects out: beside binpick trial's rows
  s.paper = e.paper;
  s.runs = {run};
  io::OutputSet files;
  files.add("attempts.csv", trial::attempts_csv(prov, s.runs));
  files.add("attempts.jsonl", trial::attempts_jsonl(prov, s.runs));
  files.add("runs.csv", trial::runs_csv(prov, s.runs));
  if (o.execute) {
    files.add("tables.md", trial::tables_markdown(prov, {s}));
    files.add("gap.md", trial::gap_markdown(prov, {s}));
  }
  files.add("experiments.json", trial::experiments_json(prov, "binpick-driver"));
  files.add("driver.log", log.text());
  files.add("cell.yaml", cell_yaml(cell));
  for (std::size_t i = 0; i < planner.pictures.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "pictures/attempt_%03zu.png", i + 1);
    files.add(name, io::encode_png(planner.pictures[i]));
  }
  if (!planner.pictures.empty())
    files.add("pictures/" + e.name + "__" + method.name + ".png", io::encode_png(planner.pictures.front()));
  files.commit(out);
  const trial::RunMetrics m = trial::metrics(run);
  if (o.execute)
    std::cout << e.name << " " << method.name << ": " << run.attempts.size() << " attempts, " << m.op << " of "
              << m.not_ << " picked, " << trial::to_string(run.end) << (run.error.empty() ? "" : " (" + run.error + ")");
  else
    std::cout << "dry run: " << e.name << " " << method.name << ": planned " << run.attempts.size()
              << " attempt and logged the " << log.of_kind("urscript (dry run, not sent)").size()
              << " programs and " << log.of_kind("gripper (dry run, not sent)").size()
              << " gripper commands it would send; nothing was sent (--execute moves the arm)";
  std::cout << "\nwrote " << out
            << "/ (attempts.csv, attempts.jsonl, runs.csv" << (o.execute ? ", tables.md, gap.md" : "")
            << ", experiments.json, driver.log, cell.yaml, pictures/)\n";
  return run.end == trial::RunEnd::kError ? 2 : 0;
}

}  // namespace

std::string default_urdf() {
  const char* dir = std::getenv("BINPICK_DATA_DIR");
  return std::string(dir && *dir ? dir : BINPICK_SOURCE_DIR) + "/models/ur5/ur5.urdf";
}

void add_driver_run_command(CLI::App& app, const std::string& command, std::function<int()>& action) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* r = app.add_subcommand(
      "run", "Clear the task-space on the cell CELL describes with an experiment's planner (trial::run_clear, as "
             "binpick trial runs it in the simulation), writing the same results files. A DRY RUN unless "
             "--execute: it captures a frame, plans, and logs every URScript program and gripper command it would "
             "send, sending none. With --execute it moves the arm: every target is checked against the task-space "
             "box and the joint limits first, speeds are capped by the cell file, and a fault (protective or "
             "emergency stop, a stale RTDE stream, a gripper fault) stops the run with the attempt recorded as "
             "error. After each release it asks where the object went (--unattended: the gripper's word).");
  r->add_option("--cell", o->cell, "Cell file (binpick-driver check CELL validates it)")->required()->check(CLI::ExistingFile);
  r->add_option("--experiment", o->experiment, "Experiment name (scenes/experiments/NAME.yaml) or file: its planner "
                                               "configuration, K, attempt and limits")
      ->required();
  r->add_option("--planner", o->planner, "The method (default: the experiment's first)")->check([](const std::string& v) {
    return trial::method_from_string(v) ? std::string() : "unknown planner '" + v + "'";
  });
  CLI::Option* objects = r->add_option("--objects", o->objects,
                                       "Objects the operator put in the task-space (default: the experiment's)")
                             ->check(CLI::Range(1, 60));
  r->add_option("--names", o->names, "Or their names, for the logs (default object_1 ...)")
      ->delimiter(',')
      ->excludes(objects);
  r->add_option("--seed", o->seed, "The run's seed (default: the experiment's)")->check(CLI::NonNegativeNumber);
  r->add_option("--max-attempts", o->max_attempts, "At most this many trials (default: the experiment's limit)")
      ->check(CLI::Range(1, 1000));
  r->add_flag("--execute", o->execute, "Move the arm (without it: a dry run)");
  r->add_flag("--unattended", o->unattended, "Take the gripper's object detection alone, ask nobody");
  r->add_flag("--verbose", o->verbose, "Print every command as it is sent");
  r->add_option("--out", o->out, "Results folder (default results/driver_NAME)");
  r->add_option("--urdf", o->urdf, "The UR5's URDF (default: models/ur5/ur5.urdf)")->check(CLI::ExistingFile);
  r->callback([&action, o, command] { action = [o, command] { return run(*o, command); }; });
}

}  // namespace binpick::cli
