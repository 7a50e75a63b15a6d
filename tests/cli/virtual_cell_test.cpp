// The real cell's binary against the virtual cell, as a user runs them:
// `binpick serve` (the simulated cell behind UR's and Robotiq's protocols)
// and `binpick-driver run` in another process, talking only through the
// sockets. A whole clear-the-bin run, a dry run, and each fault the driver
// must stop on.
#include <unistd.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

const std::string kExperiment = std::string(BINPICK_SOURCE_DIR) + "/scenes/try/separated_red_3.yaml";

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The CSV's data rows (comments and the header skipped), split at commas:
// the fields read here come before the first that may hold one (reason, in
// quotes, where it is empty on these rows) or are read from the raw text.
std::vector<std::vector<std::string>> csv_rows(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  bool header = true;
  for (const auto& line : lines_of(slurp(p))) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

// Entries of driver.log of a kind ("urscript", "fault"), in order, with the
// index of each among all entries.
struct LogEntry {
  std::size_t index;
  std::string kind;
  std::string text;
};
std::vector<LogEntry> log_entries(const fs::path& p) {
  std::vector<LogEntry> out;
  for (const auto& line : lines_of(slurp(p))) {
    if (line.empty() || line[0] == ' ') continue;  // a program's further lines
    const std::size_t space = line.find(' ');
    const std::size_t colon = line.find(": ", space);
    if (space == std::string::npos || colon == std::string::npos) continue;
    out.push_back({out.size(), line.substr(space + 1, colon - space - 1), line.substr(colon + 2)});
  }
  return out;
}

class VirtualCell : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("binpick_virtual_cell_" + std::to_string(::getpid()) + "_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    stop_serve();
    fs::remove_all(dir_);
  }

  // Starts `binpick serve` on free ports, 4x faster than real time; returns
  // once it has written its cell file.
  void start_serve(const std::string& extra) {
    const std::string cmd = std::string(BINPICK_EXE) + " serve --experiment " + kExperiment +
                            " --time-scale 4 --rtde-port 0 --script-port 0 --dashboard-port 0 --gripper-port 0 "
                            "--depth-port 0 --write-cell " + cell() + " --out " + path("serve") + " " + extra +
                            " > " + path("serve.out") + " 2> " + path("serve.err") + " & echo $! > " + path("serve.pid");
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    pid_ = std::stoi(slurp(path("serve.pid")));  // first, so that TearDown stops it whatever fails next
    for (int i = 0; i < 600 && !fs::exists(cell()); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(fs::exists(cell())) << slurp(path("serve.err"));
  }
  // Stops it (Ctrl-C) if it runs, and waits until it has written its --out.
  void stop_serve() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGINT);
    wait_serve();
  }
  // Waits up to a minute for it to end; then kills it, so that no server
  // outlives its test (a failed `--until-cleared` run once ran on for hours).
  void wait_serve() {
    for (int i = 0; i < 600 && ::kill(pid_, 0) == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (::kill(pid_, 0) == 0) {
      ADD_FAILURE() << "binpick serve (pid " << pid_ << ") still ran a minute on: killed";
      ::kill(pid_, SIGKILL);
    }
    pid_ = -1;
  }

  int run(const std::string& exe, const std::string& args, const std::string& name) const {
    const std::string cmd = exe + " " + args + " > " + path(name + ".out") + " 2> " + path(name + ".err");
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  int driver_run(const std::string& extra) const {
    return run(BINPICK_DRIVER_EXE, "run --cell " + cell() + " --experiment " + kExperiment + " --out " +
                                       path("driver") + " " + extra,
               "driver");
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string cell() const { return path("cell.yaml"); }

  fs::path dir_;
  int pid_ = -1;
};

// The whole loop through the wire: RTDE, URScript on the secondary
// interface, the URCap socket, the depth frames. The virtual cell's truth
// (which the driver never sees) says the task-space is empty, and the
// attempts are binpick trial's on the same scene and seed: the same
// planner seeds, outcomes, ranks and grasp yaws, the grasp positions within
// the millimetre the depth frames are sent in.
TEST_F(VirtualCell, AFullTrialThroughTheWireClearsTheTaskSpace) {
  start_serve("--until-cleared");
  const int code = driver_run("--execute --unattended");
  EXPECT_EQ(code, 0) << slurp(path("driver.err")) << slurp(path("driver.out"));
  wait_serve();

  // The same files as binpick trial writes.
  for (const char* f : {"attempts.csv", "attempts.jsonl", "runs.csv", "tables.md", "gap.md", "experiments.json",
                        "driver.log", "pictures/attempt_001.png"})
    EXPECT_TRUE(fs::exists(dir_ / "driver" / f)) << f;
  const auto runs = csv_rows(dir_ / "driver" / "runs.csv");
  ASSERT_EQ(runs.size(), 1u);
  const std::string runs_text = slurp(dir_ / "driver" / "runs.csv");
  EXPECT_NE(runs_text.find(",cleared,"), std::string::npos) << runs_text;

  const nlohmann::json truth = nlohmann::json::parse(slurp(dir_ / "serve" / "truth.json"));
  EXPECT_EQ(truth["left_in_task_space"], 0) << truth.dump(2);
  EXPECT_EQ(truth["end"], "the task-space is empty");
  for (const auto& o : truth["objects"]) EXPECT_FALSE(o["in_gripper"].get<bool>()) << o.dump();

  // Every script the driver logged reached the cell, and nothing else.
  int sent = 0;
  for (const auto& e : log_entries(dir_ / "driver" / "driver.log")) sent += e.kind == "urscript" ? 1 : 0;
  const std::string scripts = slurp(dir_ / "serve" / "scripts.urscript");
  int received = 0;
  for (const auto& line : lines_of(scripts)) received += line.rfind("def ", 0) == 0 ? 1 : 0;
  EXPECT_EQ(sent, received);
  EXPECT_GE(received, 15);  // 3 picks of 5 motions each

  ASSERT_EQ(run(BINPICK_EXE, "trial --experiment " + kExperiment + " --out " + path("trial"), "trial"), 0)
      << slurp(path("trial.err"));
  const auto wire = csv_rows(dir_ / "driver" / "attempts.csv");
  const auto sim = csv_rows(dir_ / "trial" / "attempts.csv");
  ASSERT_EQ(wire.size(), sim.size());
  // Columns: experiment, planner, repeat, scene_seed, cell_draw, attempt, seed,
  // outcome, reason, target, object, rank, score, grasp x, y, z, yaw, opening, ...
  for (std::size_t i = 0; i < wire.size(); ++i) {
    SCOPED_TRACE("attempt " + std::to_string(i + 1));
    for (const int column : {1, 3, 4, 5, 6, 7, 11})
      EXPECT_EQ(wire[i][static_cast<std::size_t>(column)], sim[i][static_cast<std::size_t>(column)]) << column;
    EXPECT_NEAR(std::stod(wire[i][16]), std::stod(sim[i][16]), 1e-3);  // yaw [rad]
    for (const int column : {13, 14, 15})
      EXPECT_NEAR(std::stod(wire[i][static_cast<std::size_t>(column)]), std::stod(sim[i][static_cast<std::size_t>(column)]),
                  0.002);
  }
}

// Without --execute nothing is sent: the driver logs the programs it would
// send, and the cell receives none.
TEST_F(VirtualCell, ADryRunSendsNothing) {
  start_serve("");
  ASSERT_EQ(driver_run(""), 0) << slurp(path("driver.err"));
  stop_serve();
  const std::string out = slurp(path("driver.out"));
  EXPECT_NE(out.find("dry run: separated_red_3 gdi_share: planned 1 attempt and logged the 5 programs"), std::string::npos)
      << out;
  int would = 0;
  for (const auto& e : log_entries(dir_ / "driver" / "driver.log"))
    would += e.kind == "urscript (dry run, not sent)" ? 1 : 0;
  EXPECT_EQ(would, 5);
  EXPECT_EQ(slurp(dir_ / "serve" / "scripts.urscript"), "");
  EXPECT_EQ(slurp(dir_ / "serve" / "events.log").find("running"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "driver" / "tables.md"));  // no table of a run that moved nothing
  const std::string attempts = slurp(dir_ / "driver" / "attempts.csv");
  EXPECT_NE(attempts.find("dry run: nothing was sent"), std::string::npos) << attempts;
}

// Each fault the real cell meets, raised by the virtual cell in the middle
// of the run: the driver stops, records the attempt as an error naming the
// fault, sends one stopj and no motion after it, and exits 2.
TEST_F(VirtualCell, EachFaultEndsInASafeStopWithNoMotionAfterIt) {
  const std::vector<std::pair<std::string, std::string>> faults = {
      {"protective_stop:7", "PROTECTIVE_STOP"},
      {"emergency_stop:3", "ROBOT_EMERGENCY_STOP"},
      {"rtde_stall:8", "no data package within 200 ms"},  // the virtual cell's file: 25 periods
      {"rtde_drop:2", "the peer closed the connection"},
      {"power_off:6", "the robot is in robot mode POWER_OFF, not RUNNING"},
      {"gripper_fault:4", "the gripper is not active any more (STA 0, FLT 14)"},
  };
  for (const auto& [fault, reason] : faults) {
    SCOPED_TRACE(fault);
    fs::remove_all(dir_ / "driver");
    fs::remove_all(dir_ / "serve");
    fs::remove(cell());
    start_serve("--fault " + fault);
    EXPECT_EQ(driver_run("--execute --unattended"), 2) << slurp(path("driver.err"));
    stop_serve();
    const auto attempts = csv_rows(dir_ / "driver" / "attempts.csv");
    ASSERT_FALSE(attempts.empty());
    EXPECT_EQ(attempts.back()[7], "error");
    const std::string text = slurp(dir_ / "driver" / "attempts.csv");
    const std::string last = text.substr(text.rfind("\nseparated_red_3,"));
    EXPECT_NE(last.find(reason), std::string::npos) << last;
    const auto entries = log_entries(dir_ / "driver" / "driver.log");
    std::size_t fault_at = entries.size();
    for (const auto& e : entries)
      if (e.kind == "fault" && fault_at == entries.size()) fault_at = e.index;
    ASSERT_LT(fault_at, entries.size()) << slurp(dir_ / "driver" / "driver.log");
    int after = 0;
    for (const auto& e : entries) {
      if (e.index <= fault_at || (e.kind != "urscript" && e.kind != "gripper")) continue;
      ++after;
      EXPECT_EQ(e.text.rfind("stopj(", 0), 0u) << "sent after the fault: " << e.text;
    }
    EXPECT_EQ(after, 1);
    const std::string events = slurp(dir_ / "serve" / "events.log");
    EXPECT_NE(events.find("injected fault: " + fault.substr(0, fault.find(':'))), std::string::npos) << events;
  }
}

// Bad input to either side: one line naming what is wrong, exit 2, nothing
// left running or written.
TEST_F(VirtualCell, BadInputIsOneLineAndExit2) {
  EXPECT_EQ(run(BINPICK_EXE, "serve --experiment no_such_experiment", "bad1"), 2);
  EXPECT_NE(slurp(path("bad1.err")).find("binpick serve: error: "), std::string::npos) << slurp(path("bad1.err"));
  EXPECT_NE(slurp(path("bad1.err")).find("no_such_experiment.yaml: no such experiment file"), std::string::npos);
  EXPECT_EQ(run(BINPICK_EXE, "serve --experiment " + kExperiment + " --fault stall:3", "bad2"), 2);
  EXPECT_NE(slurp(path("bad2.err")).find("fault 'stall:3': expected KIND:N"), std::string::npos) << slurp(path("bad2.err"));
  // A port taken: the second cell cannot listen on the first one's RTDE port.
  start_serve("");
  const std::string rtde_port = [&] {
    const std::string text = slurp(cell());
    const std::size_t at = text.find("rtde_port: ");
    return text.substr(at + 11, text.find_first_of(" \n", at + 11) - at - 11);
  }();
  EXPECT_EQ(run(BINPICK_EXE, "serve --experiment " + kExperiment + " --rtde-port " + rtde_port, "bad3"), 2);
  EXPECT_NE(slurp(path("bad3.err")).find("binpick serve: error: 127.0.0.1:" + rtde_port + ": cannot listen"),
            std::string::npos)
      << slurp(path("bad3.err"));
  // The driver against no cell: the endpoint named, no results folder.
  stop_serve();
  EXPECT_EQ(driver_run("--execute"), 2);
  EXPECT_NE(slurp(path("driver.err")).find("binpick-driver: error: 127.0.0.1:"), std::string::npos)
      << slurp(path("driver.err"));
  EXPECT_FALSE(fs::exists(dir_ / "driver"));
}

}  // namespace
