// Sweeps without the simulator's runs: the records and the plans read back
// as themselves, grids, shards, the report from records, the Slurm scripts.
#include <unistd.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>

#include "binpick/bench/results_page.hpp"
#include "binpick/bench/sweep.hpp"
#include "binpick/io/error.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/trial/record_json.hpp"
#include "binpick/trial/report.hpp"

namespace binpick {
namespace {

namespace fs = std::filesystem;

trial::RunRecord sample_run(const std::string& experiment, const std::string& planner, int repeat) {
  trial::RunRecord run;
  run.experiment = experiment;
  run.planner = planner;
  run.repeat = repeat;
  run.scene_seed = 18446744073709551557ull;  // above 2^63: stays unsigned
  run.objects = 3;
  run.limits.max_attempts = 7;
  run.limits.count_unexecuted = true;
  run.limits.protocol = trial::Protocol::kFailureCap;
  run.layout = {0.0321, 0.1 / 3, -0.002};
  run.end = trial::RunEnd::kFailureCap;
  run.object_names = {"soap_bar", "baseball", "flashlight"};
  run.wall_s = 1.25;
  for (int i = 1; i <= 3; ++i) {
    trial::AttemptRecord a;
    a.attempt = i;
    a.seed = 1234567890123ull * i;
    a.planner = planner;
    a.outcome = i == 2 ? trial::Outcome::kSlipped : trial::Outcome::kSuccess;
    a.reason = i == 2 ? "lost while lifting, \"quoted\"" : "";
    a.object = "baseball";
    a.target = "baseball";
    a.rank = i;
    a.push = i == 3;
    a.score = 0.1 + 0.2;  // 0.30000000000000004: no decimal rounding on the way
    a.grasp_position_m = {0.1 / 3, -std::numeric_limits<double>::infinity(), 1e-300};
    a.grasp_yaw_rad = -std::acos(-1.0);
    a.opening_m = 0.085;
    a.knocked_out = i - 1;
    a.remaining = 3 - i;
    a.moved_m = i == 1 ? std::numeric_limits<double>::quiet_NaN() : 0.0123;
    a.plan_ms = 2.2;
    a.render_ms = 14.0;
    a.attempt_ms = 340.5;
    a.sim_time_s = 6.2;
    a.executed = i != 3;
    run.attempts.push_back(a);
  }
  return run;
}

TEST(RunRecordJson, EveryFieldReadsBackBitForBit) {
  const trial::RunRecord run = sample_run("x", "gdi", 2);
  const nlohmann::json j = trial::run_record_json(run);
  const trial::RunRecord back = trial::run_record_from_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(trial::run_record_json(back), j);
  EXPECT_EQ(back.scene_seed, run.scene_seed);
  EXPECT_EQ(back.attempts[0].score, run.attempts[0].score);
  EXPECT_EQ(back.attempts[0].grasp_position_m.x(), run.attempts[0].grasp_position_m.x());
  EXPECT_TRUE(std::isinf(back.attempts[0].grasp_position_m.y()));
  EXPECT_TRUE(std::isnan(back.attempts[0].moved_m));
  EXPECT_FALSE(back.attempts[2].executed);
  EXPECT_EQ(back.limits.protocol, trial::Protocol::kFailureCap);
  EXPECT_EQ(back.layout.min_gap_m, run.layout.min_gap_m);
  EXPECT_EQ(back.layout.median_gap_m, run.layout.median_gap_m);
  EXPECT_EQ(back.layout.min_wall_m, run.layout.min_wall_m);
  EXPECT_EQ(trial::attempts_fingerprint({back}), trial::attempts_fingerprint({run}));
  trial::ReportProvenance p;
  EXPECT_EQ(trial::runs_csv(p, {back}), trial::runs_csv(p, {run}));
}

// A record from before the protocols were named and the layout measured
// ran the failure cap and has no layout.
TEST(RunRecordJson, AnOlderRecordRanTheFailureCapAndHasNoLayout) {
  trial::RunRecord run = sample_run("x", "gdi", 0);
  run.limits.protocol = trial::Protocol::kPaper;
  nlohmann::json j = trial::run_record_json(run);
  j["limits"].erase("protocol");
  j.erase("layout");
  const trial::RunRecord back = trial::run_record_from_json(j);
  EXPECT_EQ(back.limits.protocol, trial::Protocol::kFailureCap);
  EXPECT_TRUE(std::isnan(back.layout.min_gap_m));
  j["limits"]["protocol"] = "vgn";
  try {
    trial::run_record_from_json(j);
    FAIL() << "accepted an unknown protocol";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("limits.protocol"), std::string::npos) << e.what();
  }
}

TEST(RunRecordJson, ABadRecordNamesTheField) {
  nlohmann::json j = trial::run_record_json(sample_run("x", "gdi", 0));
  j["attempts"][1]["outcome"] = "teleported";
  try {
    trial::run_record_from_json(j);
    FAIL() << "accepted an unknown outcome";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("attempts[1].outcome"), std::string::npos) << e.what();
  }
  j = trial::run_record_json(sample_run("x", "gdi", 0));
  j.erase("scene_seed");
  EXPECT_THROW(trial::run_record_from_json(j), std::invalid_argument);
}

// A sweep's copy from before the protocols and the strict separation were
// named (no "protocol", no "separation") resumes as it ran: the failure cap,
// the crowded placement with its own gaps.
TEST(SweepPlan, AnOlderCopyResumesUnderTheFailureCapAndTheCrowdedRule) {
  nlohmann::json j = bench::read_experiment(bench::experiment_path("table2_1_separated_red_8")).to_json();
  j["limits"].erase("protocol");
  j.erase("separation");
  j["min_gap_m"] = 0.02;
  j["wall_gap_m"] = 0.005;
  const bench::Experiment old = bench::experiment_from_json(j, "sweep.json");
  EXPECT_EQ(old.limits.protocol, trial::Protocol::kFailureCap);
  EXPECT_EQ(old.scene.separation, sim::Separation::kCrowded);
  EXPECT_DOUBLE_EQ(old.scene.min_gap_m, 0.02);
  j.erase("limits");
  EXPECT_EQ(bench::experiment_from_json(j, "sweep.json").limits.protocol, trial::Protocol::kFailureCap);
}

// The paper's protocol offers every ranked grasp; the failure-cap row the top 5.
TEST(SweepPlan, TheProtocolSetsTheRunsCapAndHowManyGraspsAreOffered) {
  const bench::Experiment e = bench::read_experiment(bench::experiment_path("table1_1_clutter_red_11"));
  ASSERT_EQ(e.limits.protocol, trial::Protocol::kPaper);
  const trial::RunConfig paper = bench::run_config(e, *trial::method_from_string("gdi_share"), 1);
  EXPECT_EQ(paper.limits.protocol, trial::Protocol::kPaper);
  EXPECT_EQ(paper.plan.top_n, 100);
  EXPECT_EQ(paper.limits.attempt_cap(11), 33);
  const trial::RunConfig capped = bench::run_config(e, *trial::method_from_string("gdi_share_failure_cap"), 1);
  EXPECT_EQ(capped.limits.protocol, trial::Protocol::kFailureCap);
  EXPECT_EQ(capped.plan.top_n, 5);
  EXPECT_EQ(capped.limits.attempt_cap(11), 24);
  EXPECT_EQ(capped.seed, paper.seed);  // the same stream: paired attempt for attempt
}

// The band's runs: its planners on its first scenes in each drawn cell,
// named apart from the nominal runs, their draw in the record.
TEST(SweepPlan, TheBandRunsItsPlannersOnTheSameScenesInEachDrawnCell) {
  bench::Experiment e = bench::read_experiment(bench::experiment_path("table2_2_separated_wood_8"));
  e.repeats = 3;
  e.planners = {*trial::method_from_string("gdi_share"), *trial::method_from_string("oracle")};
  e.band.draws = 2;
  e.band.repeats = 2;
  e.band.planners = {*trial::method_from_string("gdi_share")};
  EXPECT_NO_THROW(e.validate());
  const std::vector<bench::RunJob> jobs = bench::make_jobs({e});
  ASSERT_EQ(jobs.size(), 3u * 2u + 2u * 2u);
  std::set<std::string> ids;
  for (const bench::RunJob& j : jobs) ids.insert(bench::run_id(j));
  EXPECT_EQ(ids.size(), jobs.size());
  // Each scene's runs together: its planners', then its draws'.
  const bench::RunJob& band = jobs[7];
  EXPECT_EQ(band.cell_draw, 2);
  EXPECT_EQ(band.repeat, 1);
  EXPECT_EQ(band.planner.name, "gdi_share");
  EXPECT_EQ(jobs[4].cell_draw, 0);
  EXPECT_EQ(band.scene_seed, jobs[4].scene_seed);  // repeat 1's scene
  EXPECT_EQ(band.run_seed, jobs[4].run_seed);      // and its stream
  EXPECT_EQ(jobs.back().cell_draw, 0);             // repeat 2: no band
  // --repeats below the band's scenes: the band on the scenes there are.
  bench::Experiment fewer = e;
  fewer.repeats = 1;
  EXPECT_EQ(bench::make_jobs({fewer}).size(), 2u + 2u);
  EXPECT_EQ(bench::run_id(band), "table2_2_separated_wood_8__gdi_share__r0001__d0002");
  // Read back from its JSON; the record keeps its draw.
  const bench::Experiment back = bench::experiment_from_json(e.to_json(), "test");
  EXPECT_EQ(back.band.draws, 2);
  EXPECT_EQ(back.band.planners.size(), 1u);
  EXPECT_DOUBLE_EQ(back.band.cell.camera_deg, e.band.cell.camera_deg);
  trial::RunRecord run = sample_run("x", "gdi", 0);
  run.cell_draw = 7;
  trial::ObjectSamples census;
  census.object = "soap_bar_00";
  census.top_m = 0.033;
  census.pixels = 900;
  census.sampled = 40;
  census.kept = 30;
  census.centre_invalid = 1;
  census.below_margin = 2;
  census.end_invalid = 3;
  census.ends_differ = 4;
  census.grasps = 1;
  run.first_samples = {census};
  const trial::RunRecord read = trial::run_record_from_json(trial::run_record_json(run));
  EXPECT_EQ(read.cell_draw, 7);
  EXPECT_EQ(trial::run_record_json(read), trial::run_record_json(run));
  ASSERT_EQ(read.first_samples.size(), 1u);
  EXPECT_EQ(read.first_samples[0].ends_differ, 4);
  nlohmann::json j = trial::run_record_json(run);
  j.erase("cell_draw");  // a record from before the band: the nominal cell
  j.erase("first_samples");
  EXPECT_EQ(trial::run_record_from_json(j).cell_draw, 0);
  EXPECT_TRUE(trial::run_record_from_json(j).first_samples.empty());
  j["first_samples"] = nlohmann::json::array({{{"object", "x"}}});
  try {
    trial::run_record_from_json(j);
    ADD_FAILURE() << "accepted a census without its counts";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("first_samples[0]."), std::string::npos) << err.what();
  }
  // Its bad values name the key.
  const auto rejects = [&](bench::Experiment x, const std::string& key) {
    try {
      x.validate();
      ADD_FAILURE() << "accepted a bad " << key;
    } catch (const std::invalid_argument& err) {
      EXPECT_NE(std::string(err.what()).find(key), std::string::npos) << err.what();
    }
  };
  bench::Experiment bad = e;
  bad.band.repeats = 1001;
  rejects(bad, "band.repeats");
  bad = e;
  bad.band.planners.push_back(bad.band.planners.front());
  rejects(bad, "band.planners: gdi_share twice");
  bad = e;
  bad.band.planners = {*trial::method_from_string("gdi_max")};
  rejects(bad, "band.planners");
  bad = e;
  bad.band.cell.friction = 0.95;
  rejects(bad, "band.friction");
}

TEST(SweepPlan, EveryBuiltInExperimentReadsBackFromItsJson) {
  const auto names = bench::experiment_names();
  ASSERT_GE(names.size(), 10u);
  for (const auto& name : names) {
    const bench::Experiment e = bench::read_experiment(bench::experiment_path(name));
    const bench::Experiment back = bench::experiment_from_json(e.to_json(), "test");
    EXPECT_EQ(back.to_json(), e.to_json()) << name;
    EXPECT_EQ(bench::make_jobs({back}).size(), bench::make_jobs({e}).size());
    EXPECT_EQ(bench::make_jobs({back}).back().run_seed, bench::make_jobs({e}).back().run_seed);
  }
  // Fields a file rarely sets.
  bench::Experiment e = bench::read_experiment(bench::experiment_path(names.front()));
  e.scene.drop_spread = 0.25;
  e.scene.keep_first = true;
  e.grid = {{"k.max", "8"}};
  e.name = "other_name";
  e.sleep.enabled = false;
  const bench::Experiment back = bench::experiment_from_json(e.to_json(), "test");
  EXPECT_EQ(back.to_json(), e.to_json());
  EXPECT_EQ(back.scene.drop_spread, 0.25);
  EXPECT_TRUE(back.scene.keep_first);
}

TEST(SweepPlan, GridAxesParseAndRejectBadText) {
  const bench::GridAxis a = bench::parse_grid_axis("plan.gdi.score=max_deviation,free_fraction");
  EXPECT_EQ(a.key, "plan.gdi.score");
  EXPECT_EQ(a.values, (std::vector<std::string>{"max_deviation", "free_fraction"}));
  const bench::GridAxis b = bench::parse_grid_axis("planners=[gdi,oracle],[random]");
  EXPECT_EQ(b.values, (std::vector<std::string>{"[gdi,oracle]", "[random]"}));
  for (const std::string bad : {"k.max", "=8", "k.max=", "k.max=8,,12", "k.max=8,8", "K.Max=8", "k..max=8"})
    EXPECT_THROW(bench::parse_grid_axis(bad), std::invalid_argument) << bad;
}

TEST(SweepPlan, AGridIsTheCrossProductOnTheSameScenes) {
  const std::string path = bench::experiment_path("table3_clutter_red_10");
  const bench::Experiment base = bench::read_experiment(path);
  const auto points = bench::expand_grid(
      path, {bench::parse_grid_axis("k.max=8,12"), bench::parse_grid_axis("attempt.grip_force_n=40,60,80")});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].name, "table3_clutter_red_10__k_max_8__attempt_grip_force_n_40");
  EXPECT_EQ(points[5].name, "table3_clutter_red_10__k_max_12__attempt_grip_force_n_80");
  EXPECT_EQ(points[0].k.k_max, 8);
  EXPECT_EQ(points[5].k.k_max, 12);
  EXPECT_EQ(points[1].attempt.grip_force_n, 60.0);
  for (const auto& p : points) {
    EXPECT_EQ(p.table, "extra");
    EXPECT_EQ(p.seed, base.seed);
    EXPECT_EQ(bench::scene_seed(p, 3), bench::scene_seed(base, 3));
    EXPECT_NE(p.label.find("k.max="), std::string::npos);
    EXPECT_EQ(bench::experiment_from_json(p.to_json(), "test").to_json(), p.to_json());
  }
  // A key the file does not have is made; a bad value is the file's error.
  EXPECT_EQ(bench::expand_grid(path, {bench::parse_grid_axis("plan.gdi.samples_across=4,6")})[1].plan.gdi.samples_across,
            6);
  EXPECT_THROW(bench::expand_grid(path, {bench::parse_grid_axis("k.max=-3")}), io::InputError);
  EXPECT_THROW(bench::expand_grid(path, {bench::parse_grid_axis("no_such_key=1")}), io::InputError);
  EXPECT_THROW(bench::expand_grid(path, {bench::parse_grid_axis("k.max=8"), bench::parse_grid_axis("k.max=12")}),
               io::InputError);
}

TEST(SweepPlan, ShardsSplitTheRunsExactlyOnce) {
  EXPECT_EQ(bench::parse_shard("2/3").index, 2);
  EXPECT_EQ(bench::parse_shard("2/3").count, 3);
  for (const std::string bad : {"3/3", "-1/3", "1/0", "1", "1/2x", "a/b", "0/10001"})
    EXPECT_THROW(bench::parse_shard(bad), std::invalid_argument) << bad;
  bench::Experiment e = bench::read_experiment(bench::experiment_path("table3_clutter_red_10"));
  e.repeats = 10;  // 8 planners: 80 runs
  const auto jobs = bench::make_jobs({e});
  std::vector<int> owners(jobs.size(), 0);
  std::set<int> sizes;
  for (int i = 0; i < 3; ++i) {
    const auto mine = bench::shard_jobs(jobs, bench::parse_shard(std::to_string(i) + "/3"));
    sizes.insert(static_cast<int>(mine.size()));
    EXPECT_TRUE(std::is_sorted(mine.begin(), mine.end()));
    std::map<int, int> per_repeat;  // whole scenes: every planner of a repeat
    for (const auto j : mine) {
      ++owners[j];
      ++per_repeat[jobs[j].repeat];
    }
    for (const auto& [repeat, n] : per_repeat) EXPECT_EQ(n, 8) << "repeat " << repeat << " split";
  }
  EXPECT_EQ(sizes, (std::set<int>{24, 32}));  // 10 scenes in 3: 4, 3, 3
  for (int n : owners) EXPECT_EQ(n, 1);
  EXPECT_EQ(bench::shard_jobs(jobs, bench::Shard{}).size(), jobs.size());
}

class SweepDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("binpick_sweep_" + std::to_string(::getpid()) + "_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    bench::Experiment e = bench::read_experiment(bench::experiment_path("table3_separated_red_8"));
    e.repeats = 2;
    e.planners = {*trial::method_from_string("gdi"), *trial::method_from_string("oracle")};
    sweep_.command = "binpick sweep --experiment table3_separated_red_8";
    sweep_.version = "test";
    sweep_.experiments = {e};
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir(const std::string& sub = "") const { return (dir_ / sub).string(); }
  fs::path dir_;
  bench::Sweep sweep_;
};

TEST_F(SweepDir, RecordsReadBackAndTheReportIsTheSameFromAnySplit) {
  bench::start_sweep(dir("whole"), sweep_);
  EXPECT_EQ(bench::open_sweep(dir("whole")).to_json(), sweep_.to_json());
  std::vector<trial::RunRecord> runs;
  for (const auto& job : sweep_.jobs()) runs.push_back(sample_run(job.experiment->name, job.planner.name, job.repeat));
  ASSERT_EQ(runs.size(), 4u);
  for (const auto& r : runs) bench::write_run(dir("whole"), r);
  // Two shards in two folders.
  bench::start_sweep(dir("a"), sweep_);
  bench::start_sweep(dir("b"), sweep_);
  for (std::size_t i = 0; i < runs.size(); ++i) bench::write_run(dir(i % 2 ? "b" : "a"), runs[i]);
  // A write a kill interrupted is dropped, not read.
  std::ofstream(dir_ / "a" / "runs" / "x__gdi__r0009.json.tmp-binpick") << "{\"half";
  const bench::Collected whole = bench::collect_runs(sweep_, {dir("whole")});
  const bench::Collected merged = bench::collect_runs(sweep_, {dir("a"), dir("b")});
  EXPECT_TRUE(whole.missing.empty());
  EXPECT_TRUE(merged.missing.empty());
  EXPECT_FALSE(fs::exists(dir_ / "a" / "runs" / "x__gdi__r0009.json.tmp-binpick"));
  const auto w = bench::report_files(sweep_, whole.runs).files();
  const auto m = bench::report_files(sweep_, merged.runs).files();
  ASSERT_EQ(w.size(), m.size());
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(w[i], m[i]) << w[i].first;
  // In memory, before any file: the same bytes too.
  const auto direct = bench::report_files(sweep_, runs).files();
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(w[i], direct[i]) << w[i].first;
  // A folder counted twice counts each run once.
  EXPECT_EQ(bench::collect_runs(sweep_, {dir("a"), dir("whole"), dir("b")}).runs.size(), 4u);
  // One run missing is listed.
  fs::remove(dir_ / "b" / "runs" / (bench::run_id(sweep_.jobs()[1]) + ".json"));
  const bench::Collected part = bench::collect_runs(sweep_, {dir("a"), dir("b")});
  EXPECT_EQ(part.runs.size(), 3u);
  EXPECT_EQ(part.missing, std::vector<std::string>{bench::run_id(sweep_.jobs()[1])});
}

TEST_F(SweepDir, FoldersOfAnotherPlanOrOtherResultsDoNotMerge) {
  bench::start_sweep(dir("a"), sweep_);
  bench::Sweep other = sweep_;
  other.experiments[0].repeats = 3;
  bench::start_sweep(dir("b"), other);
  try {
    bench::collect_runs(sweep_, {dir("a"), dir("b")});
    ADD_FAILURE() << "another configuration merged";
  } catch (const io::InputError& e) {
    // Named by both configurations' ids, and how to merge anyway.
    EXPECT_NE(std::string(e.what()).find(trial::configuration_id(other.configuration())), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(trial::configuration_id(sweep_.configuration())), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("--mixed"), std::string::npos);
  }
  bench::start_sweep(dir("b"), sweep_);
  const auto job = sweep_.jobs()[0];
  trial::RunRecord r = sample_run(job.experiment->name, job.planner.name, job.repeat);
  bench::write_run(dir("a"), r);
  r.attempts[0].outcome = trial::Outcome::kCollision;
  bench::write_run(dir("b"), r);
  EXPECT_THROW(bench::collect_runs(sweep_, {dir("a"), dir("b")}), io::InputError);
}

TEST_F(SweepDir, ShardsStartedElsewhereMergeAnotherBinaryDoesNot) {
  // Another command line and another checkout's experiment files: the same configuration.
  bench::Sweep elsewhere = sweep_;
  elsewhere.command = "binpick sweep --experiment /opt/binpick/table3_separated_red_8.yaml --shard 1/2";
  elsewhere.experiments[0].source = "/opt/binpick/scenes/experiments/table3_separated_red_8.yaml";
  EXPECT_EQ(trial::configuration_id(elsewhere.configuration()), trial::configuration_id(sweep_.configuration()));
  bench::start_sweep(dir("a"), sweep_);
  bench::start_sweep(dir("b"), elsewhere);
  const bench::Collected c = bench::collect_runs(sweep_, {dir("a"), dir("b")});
  EXPECT_FALSE(c.configuration.contains("merged"));
  EXPECT_EQ(c.configuration, sweep_.configuration());
  // Another commit: refused, saying so.
  bench::Sweep other_binary = sweep_;
  other_binary.git_commit = "0123456789ab";
  bench::start_sweep(dir("b"), other_binary);
  try {
    bench::collect_runs(sweep_, {dir("a"), dir("b")});
    ADD_FAILURE() << "another binary's runs merged";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("commit 0123456789ab"), std::string::npos) << e.what();
  }
}

TEST_F(SweepDir, MixedMergesOtherConfigurationsNamingEach) {
  bench::Sweep other = sweep_;
  other.experiments[0].name = "other";
  other.experiments[0].seed += 1;
  bench::start_sweep(dir("a"), sweep_);
  bench::start_sweep(dir("b"), other);
  for (const auto& job : sweep_.jobs()) bench::write_run(dir("a"), sample_run(job.experiment->name, job.planner.name, job.repeat));
  for (const auto& job : other.jobs()) bench::write_run(dir("b"), sample_run(job.experiment->name, job.planner.name, job.repeat));
  EXPECT_THROW(bench::collect_runs(sweep_, {dir("a"), dir("b")}), io::InputError);
  const bench::Collected c = bench::collect_runs(sweep_, {dir("a"), dir("b")}, true);
  EXPECT_TRUE(c.missing.empty());
  EXPECT_EQ(c.runs.size(), sweep_.jobs().size() + other.jobs().size());
  ASSERT_EQ(c.plan.experiments.size(), sweep_.experiments.size() + 1);
  EXPECT_EQ(c.plan.experiments.back().name, "other");
  ASSERT_TRUE(c.configuration.contains("merged"));
  ASSERT_EQ(c.configuration["merged"].size(), 2u);
  EXPECT_EQ(c.configuration["merged"][0]["configuration_id"], trial::configuration_id(sweep_.configuration()));
  EXPECT_EQ(c.configuration["merged"][1]["configuration_id"], trial::configuration_id(other.configuration()));
  EXPECT_EQ(c.configuration["merged"][1]["folders"], nlohmann::json::array({dir("b")}));
  // The report's experiments.json holds both; the logs name the merged configuration.
  const io::OutputSet out = bench::report_files(c.plan, c.runs, c.configuration);
  std::string experiments, csv;
  for (const auto& [name, bytes] : out.files()) {
    if (name == "experiments.json") experiments.assign(bytes.begin(), bytes.end());
    if (name == "attempts.csv") csv.assign(bytes.begin(), bytes.end());
  }
  EXPECT_EQ(nlohmann::json::parse(experiments)["configuration"], c.configuration);
  EXPECT_NE(csv.find(trial::configuration_id(c.configuration)), std::string::npos);
  // The same folders, one plan: no "merged".
  EXPECT_FALSE(bench::collect_runs(sweep_, {dir("a"), dir("a")}, true).configuration.contains("merged"));
}

TEST_F(SweepDir, TheResultsPageShowsEveryTablePlotPictureAndVideoFromTheFolderOnly) {
  std::vector<trial::RunRecord> runs;
  for (const auto& job : sweep_.jobs()) runs.push_back(sample_run(job.experiment->name, job.planner.name, job.repeat));
  sweep_.experiments[0].title = "Separated <8> & \"quoted\"";
  const io::OutputSet files = bench::report_files(sweep_, runs);
  const std::string e = sweep_.experiments[0].name;
  const std::vector<std::string> present = {"pictures/" + e + "__scene.png", "pictures/" + e + "__gdi.png",
                                            "pictures/stray.png", "first_run.mp4"};
  const std::string page = bench::results_page(sweep_, files, present);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  // Every picture, plot and video it names is one the folder has, by a relative path: nothing from the network.
  std::set<std::string> names(present.begin(), present.end());
  for (const auto& f : files.files()) names.insert(f.first);
  names.insert("sweep.json");
  names.insert("runs/");
  std::set<std::string> sources;
  const std::regex attribute(R"re((src|href|poster)="([^"]*)")re");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), attribute); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[2];
    if (!target.empty() && target[0] == '#') continue;  // the page's own sections
    EXPECT_TRUE(names.count(target)) << target;
    if ((*it)[1] != "href") sources.insert(target);
  }
  EXPECT_EQ(page.find("http"), std::string::npos);
  int plots = 0;
  for (const auto& f : files.files())
    if (f.first.rfind("plots/", 0) == 0 && f.first.size() > 4 && f.first.substr(f.first.size() - 4) == ".png") {
      ++plots;
      EXPECT_TRUE(sources.count(f.first)) << f.first;
      EXPECT_NE(page.find("href=\"" + f.first.substr(0, f.first.size() - 4) + ".svg\""), std::string::npos);
    }
  EXPECT_GT(plots, 2);
  for (const auto& p : present) EXPECT_TRUE(sources.count(p)) << p;
  EXPECT_NE(page.find("<video controls preload=\"metadata\" poster=\"pictures/" + e + "__scene.png\" src=\"first_run.mp4\">"),
            std::string::npos);
  // The tables as tables, the provenance, the logs linked, the title escaped.
  EXPECT_NE(page.find("<section id=\"tables\">"), std::string::npos);
  EXPECT_NE(page.find("<table>"), std::string::npos);
  EXPECT_NE(page.find(trial::configuration_id(sweep_.configuration())), std::string::npos);
  EXPECT_NE(page.find("<a href=\"attempts.csv\">"), std::string::npos);
  EXPECT_NE(page.find("Separated &lt;8&gt; &amp; &quot;quoted&quot;"), std::string::npos);
  EXPECT_EQ(page.find("<8>"), std::string::npos);
  // The same inputs, the same bytes.
  EXPECT_EQ(page, bench::results_page(sweep_, files, present));
}

TEST_F(SweepDir, StartingAfreshDropsTheOldRunsAndBadFilesAreNamed) {
  bench::start_sweep(dir("a"), sweep_);
  const auto job = sweep_.jobs()[0];
  bench::write_run(dir("a"), sample_run(job.experiment->name, job.planner.name, job.repeat));
  EXPECT_EQ(bench::finished_runs(dir("a")).size(), 1u);
  bench::start_sweep(dir("a"), sweep_);
  EXPECT_TRUE(bench::finished_runs(dir("a")).empty());
  // The refusal of a record holding `text`, or "read it" when there is none.
  const auto refusal_of = [&](const std::string& text) -> std::string {
    std::ofstream(dir_ / "a" / "runs" / "broken__gdi__r0000.json") << text;
    try {
      bench::finished_runs(dir("a"));
    } catch (const io::InputError& e) {
      return e.what();
    }
    return "read it";
  };
  EXPECT_NE(refusal_of("{\"experiment\": ").find("broken__gdi__r0000.json"), std::string::npos);
  // A number past a double's range is a refusal naming the file too (it was
  // nlohmann's out_of_range, past the catch; found by fuzz_sweep_files).
  EXPECT_NE(refusal_of("{\"experiment\": 1e999}").find("broken__gdi__r0000.json: not JSON"), std::string::npos);
  EXPECT_THROW(bench::open_sweep(dir("nowhere")), io::InputError);
  std::ofstream(dir_ / "a" / "sweep.json") << "{}";
  EXPECT_THROW(bench::open_sweep(dir("a")), io::InputError);
}

TEST(SlurmScripts, TheArrayResumesItsShardAndTheReportReadsTheFolder) {
  bench::SlurmJob job;
  job.binpick = "/opt/bin/binpick";
  job.dir = "/shared/it's here";
  job.tasks = 8;
  job.cpus_per_task = 2;
  job.partition = "batch";
  job.time_limit = "01:00:00";
  const std::string array = bench::slurm_array_script(job);
  EXPECT_NE(array.find("#SBATCH --array=0-7\n"), std::string::npos) << array;
  EXPECT_NE(array.find("#SBATCH --cpus-per-task=2\n"), std::string::npos);
  EXPECT_NE(array.find("#SBATCH --partition=batch\n"), std::string::npos);
  EXPECT_NE(array.find("#SBATCH --time=01:00:00\n"), std::string::npos);
  EXPECT_NE(array.find("exec '/opt/bin/binpick' sweep --resume '/shared/it'\\''s here' --shard \"${SLURM_ARRAY_TASK_ID}/8\""),
            std::string::npos)
      << array;
  const std::string report = bench::slurm_report_script(job);
  EXPECT_NE(report.find("exec '/opt/bin/binpick' report '/shared/it'\\''s here'\n"), std::string::npos) << report;
  EXPECT_EQ(report.find("--array"), std::string::npos);
}

}  // namespace
}  // namespace binpick
