// binpick sweep and binpick report as a user runs them: a batch killed with
// SIGKILL and resumed, shards merged, bad folders refused.
#include <unistd.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// runs.csv without its wall-time column (the last).
std::string runs_without_wall_time(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string out, line;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

int data_rows(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  int n = -1;  // the header
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') ++n;
  return n;
}

// Two experiments, two planners, two repeats: 8 runs of a few seconds each.
const std::string kSweep =
    "sweep --experiment table1_1_clutter_red_11 --experiment table2_3_separated_red_8 --quick --repeats 2 "
    "--planner gdi --planner oracle";
constexpr int kRuns = 8;

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("binpick_sweep_cli_" + std::to_string(::getpid()) + "_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int sh(const std::string& script) const {
    const std::string cmd = "cd " + dir_.string() + " && B=" + BINPICK_EXE + " && " + script + " > " +
                            (dir_ / "stdout").string() + " 2> " + (dir_ / "stderr").string();
    const int status = std::system(("bash -c '" + cmd + "'").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string err() const { return slurp(dir_ / "stderr"); }
  fs::path path(const std::string& p) const { return dir_ / p; }
  // The report files of two folders are the same (runs.csv but its wall times).
  void expect_same_report(const std::string& a, const std::string& b) const {
    for (const std::string f : {"tables.md", "gap.md", "sweep.md", "experiments.json"}) {
      ASSERT_TRUE(fs::exists(path(a) / f)) << a << "/" << f;
      EXPECT_EQ(slurp(path(a) / f), slurp(path(b) / f)) << f << " differs between " << a << " and " << b;
    }
    EXPECT_EQ(runs_without_wall_time(path(a) / "runs.csv"), runs_without_wall_time(path(b) / "runs.csv"));
    EXPECT_EQ(data_rows(path(b) / "runs.csv"), kRuns);
    // The plots too, but the one drawn from wall times.
    int plots = 0;
    for (const auto& e : fs::directory_iterator(path(a) / "plots")) {
      const std::string name = e.path().filename().string();
      if (name.rfind("attempt_time.", 0) == 0) continue;
      ++plots;
      EXPECT_EQ(slurp(e.path()), slurp(path(b) / "plots" / name)) << "plots/" << name << " differs";
    }
    EXPECT_GE(plots, 4) << "no plots in " << a;
  }
  fs::path dir_;
};

TEST_F(Sweep, AKilledBatchResumesToTheSameTablesWithNoRunTwice) {
  ASSERT_EQ(sh("$B " + kSweep + " --threads 2 --out whole -q"), 0) << err();
  // SIGKILL once two runs are on disk: the others are not, or half written.
  ASSERT_EQ(sh("($B " + kSweep + " --threads 2 --out killed -q & pid=$!; "
               "for i in $(seq 600); do n=$(ls killed/runs 2>/dev/null | grep -c \"json$\"); "
               "[ \"$n\" -ge 2 ] && break; sleep 0.05; done; kill -9 $pid; wait $pid; true)"),
            0);
  int finished = 0;
  for (const auto& e : fs::directory_iterator(path("killed/runs"))) finished += e.path().extension() == ".json";
  ASSERT_GE(finished, 2);
  ASSERT_LT(finished, kRuns) << "the batch ended before the kill: nothing was resumed";
  EXPECT_FALSE(fs::exists(path("killed/tables.md")));
  ASSERT_EQ(sh("$B sweep --resume killed --threads 2"), 0) << err();
  EXPECT_NE(err().find(std::to_string(finished) + " finished, " + std::to_string(kRuns - finished) + " to run"),
            std::string::npos)
      << err();
  expect_same_report("whole", "killed");
  // Resuming a finished sweep runs nothing and writes the same report.
  ASSERT_EQ(sh("$B sweep --resume killed"), 0) << err();
  EXPECT_NE(err().find(std::to_string(kRuns) + " finished, 0 to run"), std::string::npos) << err();
  expect_same_report("whole", "killed");
}

TEST_F(Sweep, ThreeShardsMergedAreTheWhole) {
  ASSERT_EQ(sh("$B " + kSweep + " --threads 2 --out whole -q"), 0) << err();
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(sh("$B " + kSweep + " --threads 1 --shard " + std::to_string(i) + "/3 --out s" + std::to_string(i)), 0)
        << err();
  EXPECT_FALSE(fs::exists(path("s0/tables.md"))) << "a shard wrote a report";
  // Too few shards: the tables of what is there, and exit 2 naming what is missing.
  EXPECT_EQ(sh("$B report s0 s1 --out part"), 2);
  EXPECT_NE(err().find("runs are not finished"), std::string::npos) << err();
  EXPECT_EQ(data_rows(path("part/runs.csv")), kRuns - 2);
  ASSERT_EQ(sh("$B report s0 s1 s2 --out merged"), 0) << err();
  expect_same_report("whole", "merged");
  EXPECT_TRUE(fs::exists(path("merged/pictures/table1_1_clutter_red_11__scene.png")));
}

TEST_F(Sweep, BadFoldersAndOptionsAreOneMessageAndExitTwo) {
  // Not a sweep's folder.
  fs::create_directories(path("empty"));
  EXPECT_EQ(sh("$B sweep --resume empty"), 2);
  EXPECT_NE(err().find("empty/sweep.json: no such file"), std::string::npos) << err();
  EXPECT_EQ(sh("$B report empty"), 2);
  EXPECT_NE(err().find("empty/sweep.json"), std::string::npos) << err();
  // Folders of two plans.
  ASSERT_EQ(sh("$B sweep --experiment table2_3_separated_red_8 --quick --planner oracle --out a -q"), 0) << err();
  ASSERT_EQ(sh("$B sweep --experiment table2_3_separated_red_8 --quick --planner gdi --out b -q"), 0) << err();
  EXPECT_EQ(sh("$B report a b --out ab"), 2);
  EXPECT_NE(err().find("b/sweep.json: another sweep"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(path("ab")));
  // A corrupt record names its file.
  std::ofstream(path("a/runs/table2_3_separated_red_8__oracle__r0000.json")) << "{\"experiment\":";
  EXPECT_EQ(sh("$B report a"), 2);
  EXPECT_NE(err().find("a/runs/table2_3_separated_red_8__oracle__r0000.json: not JSON"), std::string::npos) << err();
  // A grid key the file does not have, a bad value, a bad shard: nothing is written.
  EXPECT_EQ(sh("$B sweep --experiment table2_3_separated_red_8 --grid nosuch=1 --out g1"), 2);
  EXPECT_NE(err().find("nosuch"), std::string::npos) << err();
  EXPECT_EQ(sh("$B sweep --experiment table2_3_separated_red_8 --grid k.max=-2 --out g2"), 2);
  EXPECT_NE(err().find("table2_3_separated_red_8.yaml (grid point k.max=-2)"), std::string::npos) << err();
  EXPECT_EQ(sh("$B sweep --experiment table2_3_separated_red_8 --shard 3/3 --out g3"), 2);
  EXPECT_EQ(sh("$B sweep --resume a --repeats 3"), 2);  // the plan is the folder's
  EXPECT_EQ(sh("$B sweep --out g4"), 2);
  EXPECT_NE(err().find("--experiment"), std::string::npos) << err();
  for (const std::string d : {"g1", "g2", "g3", "g4"}) EXPECT_FALSE(fs::exists(path(d))) << d;
}

TEST_F(Sweep, SlurmScriptsAreWrittenAndNothingRunsHere) {
  // Three scenes of one run each: each of the 3 tasks has one.
  ASSERT_EQ(sh("$B sweep --experiment table2_3_separated_red_8 --quick --repeats 3 --planner oracle --slurm --tasks 3 "
               "--cpus-per-task 2 --out s"),
            0)
      << err();
  EXPECT_TRUE(fs::exists(path("s/sweep.json")));
  EXPECT_TRUE(fs::is_empty(path("s/runs")));
  const std::string array = slurp(path("s/slurm/array.sbatch"));
  EXPECT_NE(array.find("#SBATCH --array=0-2"), std::string::npos) << array;
  EXPECT_NE(array.find(" sweep --resume '" + fs::canonical(path("s")).string() + "' --shard"), std::string::npos)
      << array;
  EXPECT_NE(slurp(path("stdout")).find("sbatch --dependency=afterok:"), std::string::npos);
  // The array's task, run by hand, is a shard of the sweep.
  ASSERT_EQ(sh("SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=1 bash s/slurm/array.sbatch"), 0) << err();
  int records = 0;
  for (const auto& e : fs::directory_iterator(path("s/runs"))) records += e.path().extension() == ".json";
  EXPECT_EQ(records, 1);
  EXPECT_NE(slurp(path("stdout")).find("shard 1/3: 1 run(s) run"), std::string::npos) << slurp(path("stdout"));
}

// --video goes through libbinpick_video.so (OpenCV's videoio, loaded only
// then); without the plugin, one line naming the video and exit 2.
TEST_F(Sweep, TrialVideosGoThroughThePlugin) {
  const std::string trial = "trial --experiment " + std::string(BINPICK_SOURCE_DIR) +
                            "/scenes/try/separated_red_3.yaml --planner oracle --repeats 1";
  ASSERT_EQ(sh("$B " + trial + " --video run.mp4 --out t"), 0) << err();
  const std::string mp4 = slurp(path("run.mp4"));
  ASSERT_GT(mp4.size(), 10000u);
  EXPECT_EQ(mp4.substr(4, 4), "ftyp");  // an MPEG-4 file
  // H.264 where OpenCV's FFmpeg has the encoder (Debian 12's links libx264),
  // MPEG-4 part 2 otherwise; the log says which, and the sample entry agrees.
  const bool h264 = err().find("frames, H.264)") != std::string::npos;
  const bool part2 = err().find("frames, MPEG-4 part 2: OpenCV's FFmpeg here has no H.264 encoder)") != std::string::npos;
  EXPECT_NE(h264, part2) << err();
  EXPECT_EQ(mp4.find("avc1") != std::string::npos, h264);
  EXPECT_EQ(mp4.find("mp4v") != std::string::npos, part2);
  EXPECT_FALSE(fs::exists(path("run.mp4.part.mp4")));
  // binpick-full alone in a folder: no plugin beside it (nor installed).
  const fs::path full = fs::path(BINPICK_EXE).parent_path() / "binpick-full";
  fs::create_directories(path("alone"));
  fs::copy_file(full, path("alone/binpick-full"));
  EXPECT_EQ(sh("alone/binpick-full " + trial + " --video nothing.mp4 --out t2 -q"), 2);
  EXPECT_NE(err().find("nothing.mp4: cannot write videos: libbinpick_video.so is neither beside"),
            std::string::npos)
      << err();
  EXPECT_FALSE(fs::exists(path("nothing.mp4")));
}

}  // namespace
