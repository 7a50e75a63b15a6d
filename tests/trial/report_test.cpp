#include "binpick/trial/report.hpp"
#include "binpick/trial/method.hpp"
#include "binpick/trial/table_stats.hpp"

#include <algorithm>
#include <clocale>
#include <cmath>
#include <map>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace binpick::trial {
namespace {

using nlohmann::json;

ReportProvenance provenance() {
  ReportProvenance p;
  p.version = "0.1.0";
  p.git_commit = "abc1234";
  p.command = "binpick trial --experiments paper.yaml";
  p.configuration = {{"experiments", json::array({{{"name", "t1"}, {"seed", 42}}})}};
  return p;
}

RunRecord run_of(const std::string& experiment, const std::string& planner, int repeat, int objects,
                 const std::string& pattern, RunEnd end, Outcome failure = Outcome::kSlipped) {
  RunRecord run;
  run.experiment = experiment;
  run.planner = planner;
  run.repeat = repeat;
  run.scene_seed = 1000u + static_cast<unsigned>(repeat);
  run.objects = objects;
  run.end = end;
  run.wall_s = 12.5;
  int n = 0;
  for (char c : pattern) {
    AttemptRecord a;
    a.attempt = ++n;
    a.seed = 77u + static_cast<unsigned>(n);
    a.planner = planner;
    const bool picked = c == 'S' || c == 'L';  // L: picked, landed outside the drop box
    a.outcome = picked ? Outcome::kSuccess : failure;
    a.reason = c == 'L' ? kLandedOutside : picked ? "" : "lost while lifting";
    a.object = picked ? "box_" + std::to_string(n) : "";
    a.score = 0.98765;
    a.grasp_position_m = Eigen::Vector3d(0.123456789, -0.0000001, 0.05);
    a.grasp_yaw_rad = 1.5707963;
    a.opening_m = 0.085;
    a.remaining = objects - n;
    a.plan_ms = 12.34;
    a.render_ms = 9.5;
    a.attempt_ms = 1500.06;
    a.sim_time_s = 4.25;
    run.attempts.push_back(a);
  }
  return run;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' ');
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(' ') - a + 1);
}

/// The cells of every Markdown table row under `section` (up to the next
/// "## " heading), separator rows left out.
std::vector<std::vector<std::string>> table_rows(const std::string& markdown, const std::string& section) {
  std::vector<std::vector<std::string>> rows;
  bool inside = false;
  for (const auto& line : lines_of(markdown)) {
    if (line.rfind("## ", 0) == 0) {
      inside = line == section;
      continue;
    }
    if (!inside || line.empty() || line[0] != '|' || line.find("---") != std::string::npos) continue;
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '|') {
        cells.push_back(trim(cell));
        cell.clear();
      } else {
        cell += line[i];
      }
    }
    rows.push_back(cells);
  }
  return rows;
}

/// The row whose first cells are `key` (first and second column).
std::vector<std::string> find_row(const std::vector<std::vector<std::string>>& rows, const std::string& first,
                                  const std::string& second) {
  for (const auto& r : rows) {
    if (r.size() >= 2 && r[0] == first && r[1] == second) return r;
  }
  return {};
}

// ----------------------------------------------------------------- CSV

TEST(AttemptsCsv, StartsWithProvenanceThenTheColumns) {
  const auto lines = lines_of(attempts_csv(provenance(), {run_of("t1", "gdi", 0, 2, "SS", RunEnd::kCleared)}));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], "# binpick 0.1.0 commit abc1234 command binpick trial --experiments paper.yaml");
  // The configuration by its SHA-256 (that of its compact JSON, as `sha256sum` gives it); experiments.json holds it.
  EXPECT_EQ(lines[1],
            "# configuration: sha256:74eb42a25f082f62a665a70b420ef0368ab6a62bc97984c9d7e7bf81b018d6aa (experiments.json)");
  EXPECT_EQ(lines[2],
            "experiment,planner,repeat,scene_seed,cell_draw,attempt,seed,outcome,reason,target,object,rank,score,grasp_x_m,grasp_y_m,"
            "grasp_z_m,yaw_rad,opening_m,knocked_out,remaining,moved_m,trial,push,plan_ms,render_ms,attempt_ms,sim_time_s");
  // moved_m is empty where the referee cannot see the objects.
  EXPECT_EQ(lines[3], "t1,gdi,0,1000,0,1,78,success,,,box_1,0,0.9877,0.123457,0.000000,0.050000,1.570796,0.085000,0,1,,1,0,"
                      "12.3,9.5,1500.1,4.250");
}

TEST(ConfigurationId, IsTheSha256OfTheCompactJsonAndTellsConfigurationsApart) {
  EXPECT_EQ(configuration_id(json::object()), "sha256:44136fa355b3678a1146ad16f7e8649e94fb4fc21fe77e8310c060f61caaff8a");
  json a = provenance().configuration, b = a;
  EXPECT_EQ(configuration_id(a), configuration_id(b));
  b["experiments"][0]["seed"] = 43;
  EXPECT_NE(configuration_id(a), configuration_id(b));
}

TEST(ExperimentsJson, HoldsTheConfigurationOnceWithItsId) {
  const json j = json::parse(experiments_json(provenance(), "binpick"));
  EXPECT_EQ(j["tool"], "binpick");
  EXPECT_EQ(j["git_commit"], "abc1234");
  EXPECT_EQ(j["configuration"], provenance().configuration);
  EXPECT_EQ(j["configuration_id"], configuration_id(provenance().configuration));
  // The other files carry the id, not the configuration.
  const std::string csv = attempts_csv(provenance(), {run_of("t1", "gdi", 0, 2, "SS", RunEnd::kCleared)});
  EXPECT_EQ(csv.find("\"seed\":42"), std::string::npos);
  EXPECT_NE(csv.find(j["configuration_id"].get<std::string>()), std::string::npos);
}

TEST(AttemptsCsv, QuotesFieldsWithCommasQuotesAndLineBreaks) {
  RunRecord run = run_of("t1", "gdi", 0, 1, "F", RunEnd::kFailureCap, Outcome::kUnreachable);
  run.attempts[0].reason = "no IK for \"pre-grasp\", waypoint 2";
  run.attempts[0].object = "line\nbreak";
  run.experiment = "#hash";
  const auto lines = lines_of(attempts_csv(provenance(), {run}));
  ASSERT_GE(lines.size(), 5u);
  EXPECT_EQ(lines[3].rfind("\"#hash\",gdi,0,1000,0,1,78,unreachable,\"no IK for \"\"pre-grasp\"\", waypoint 2\",,"
                           "\"line",
                           0),
            0u)
      << lines[3];
  EXPECT_EQ(lines[4].rfind("break\",0,0.9877,", 0), 0u) << lines[4];
}

TEST(AttemptsCsv, ProvenanceCommentsStayOnOneLine) {
  ReportProvenance p = provenance();
  p.command = "binpick trial\n--repeat 3";
  const auto lines = lines_of(attempts_csv(p, {}));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "# binpick 0.1.0 commit abc1234 command binpick trial --repeat 3");
  EXPECT_EQ(lines[2].rfind("experiment,planner,", 0), 0u);
}

TEST(AttemptsCsv, SameRecordsGiveTheSameBytes) {
  const std::vector<RunRecord> runs = {run_of("t1", "gdi", 0, 5, "SFSSFSS", RunEnd::kCleared),
                                       run_of("t1", "gdi", 1, 3, "SSS", RunEnd::kCleared)};
  const std::vector<RunRecord> copy = runs;
  EXPECT_EQ(attempts_csv(provenance(), runs), attempts_csv(provenance(), copy));
  EXPECT_EQ(attempts_jsonl(provenance(), runs), attempts_jsonl(provenance(), copy));
  EXPECT_EQ(runs_csv(provenance(), runs), runs_csv(provenance(), copy));
  EXPECT_EQ(tables_markdown(provenance(), {{"t1", "I", "Clutter(Red)", "clutter", std::nullopt, runs, {}, ""}}),
            tables_markdown(provenance(), {{"t1", "I", "Clutter(Red)", "clutter", std::nullopt, copy, {}, ""}}));
}

/// A C++ locale that writes 1.234,5 (decimal comma, grouped thousands).
struct CommaDecimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(AttemptsCsv, NumbersIgnoreTheGlobalCppLocale) {
  const std::vector<RunRecord> runs = {run_of("t1", "gdi", 0, 2, "SF", RunEnd::kFailureCap)};
  const std::string before = attempts_csv(provenance(), runs) + runs_csv(provenance(), runs) +
                             tables_markdown(provenance(), {{"t1", "I", "C", "clutter", std::nullopt, runs, {}, ""}});
  const std::locale saved = std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
  const std::string after = attempts_csv(provenance(), runs) + runs_csv(provenance(), runs) +
                            tables_markdown(provenance(), {{"t1", "I", "C", "clutter", std::nullopt, runs, {}, ""}});
  std::locale::global(saved);
  EXPECT_EQ(before, after);
  EXPECT_NE(before.find(",1500.1,"), std::string::npos);
}

TEST(AttemptsCsv, NumbersIgnoreTheCLocale) {
  const std::vector<RunRecord> runs = {run_of("t1", "gdi", 0, 2, "SF", RunEnd::kFailureCap)};
  const std::string before = attempts_csv(provenance(), runs) + attempts_jsonl(provenance(), runs);
  const std::string saved = std::setlocale(LC_ALL, nullptr);
  const char* comma_locale = nullptr;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"}) {
    if (std::setlocale(LC_ALL, name) != nullptr) {
      comma_locale = name;
      break;
    }
  }
  if (comma_locale == nullptr) GTEST_SKIP() << "no C locale with a decimal comma installed";
  const std::string after = attempts_csv(provenance(), runs) + attempts_jsonl(provenance(), runs);
  std::setlocale(LC_ALL, saved.c_str());
  EXPECT_EQ(before, after);
}

TEST(Fingerprint, LeavesOutTimingAndProvenance) {
  RunRecord a = run_of("t1", "gdi", 0, 3, "SFS", RunEnd::kAttemptCap);
  RunRecord b = a;
  for (auto& attempt : b.attempts) {
    attempt.plan_ms *= 3;
    attempt.render_ms += 1;
    attempt.attempt_ms = 99;
  }
  EXPECT_EQ(attempts_fingerprint({a}), attempts_fingerprint({b}));
  EXPECT_NE(attempts_csv(provenance(), {a}), attempts_csv(provenance(), {b}));
  const auto lines = lines_of(attempts_fingerprint({a}));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0],
            "experiment,planner,repeat,scene_seed,cell_draw,attempt,seed,outcome,reason,target,object,rank,score,grasp_x_m,grasp_y_m,"
            "grasp_z_m,yaw_rad,opening_m,knocked_out,remaining,moved_m,trial,push,sim_time_s");
  EXPECT_EQ(lines[2], "t1,gdi,0,1000,0,2,79,slipped,lost while lifting,,,0,0.9877,0.123457,0.000000,0.050000,1.570796,"
                      "0.085000,0,1,,1,0,4.250");
  // A different outcome changes it.
  b.attempts[1].outcome = Outcome::kCollision;
  EXPECT_NE(attempts_fingerprint({a}), attempts_fingerprint({b}));
}

// ----------------------------------------------------------------- JSON lines

TEST(AttemptsJsonl, ProvenanceFirstThenOneObjectPerAttempt) {
  const std::string text = attempts_jsonl(provenance(), {run_of("t1", "gdi", 2, 4, "SFS", RunEnd::kError)});
  const auto lines = lines_of(text);
  ASSERT_EQ(lines.size(), 4u);
  const json head = json::parse(lines[0]);
  ASSERT_TRUE(head.contains("provenance"));
  EXPECT_EQ(head["provenance"]["version"], "0.1.0");
  EXPECT_EQ(head["provenance"]["git_commit"], "abc1234");
  EXPECT_EQ(head["provenance"]["configuration"], configuration_id(provenance().configuration));
  EXPECT_EQ(head["provenance"]["configuration_file"], "experiments.json");
  const json second = json::parse(lines[2]);
  EXPECT_EQ(second["experiment"], "t1");
  EXPECT_EQ(second["repeat"], 2);
  EXPECT_EQ(second["attempt"], 2);
  EXPECT_EQ(second["outcome"], "slipped");
  EXPECT_EQ(second["reason"], "lost while lifting");
  EXPECT_DOUBLE_EQ(second["grasp_position_m"][0].get<double>(), 0.123456789);
  EXPECT_DOUBLE_EQ(second["plan_ms"].get<double>(), 12.34);
  EXPECT_EQ(json::parse(lines[3])["object"], "box_3");
}

TEST(AttemptsJsonl, NonFiniteNumbersAreNullAndBadUtf8IsReplaced) {
  RunRecord run = run_of("t1", "gdi", 0, 1, "F", RunEnd::kError, Outcome::kError);
  run.attempts[0].score = std::numeric_limits<double>::quiet_NaN();
  run.attempts[0].reason = std::string("bad \xff byte");
  const auto lines = lines_of(attempts_jsonl(provenance(), {run}));
  ASSERT_EQ(lines.size(), 2u);
  const json j = json::parse(lines[1]);
  EXPECT_TRUE(j["score"].is_null());
  EXPECT_EQ(j["reason"], "bad \xef\xbf\xbd byte");
  EXPECT_EQ(j["outcome"], "error");
}

// ----------------------------------------------------------------- runs.csv

TEST(RunsCsv, OneLinePerRunWithItsMetrics) {
  const auto lines = lines_of(runs_csv(provenance(), {run_of("t1", "gdi", 0, 5, "SFSSFSS", RunEnd::kCleared),
                                                      run_of("t1", "gdi", 1, 3, "SFFFFFFF", RunEnd::kAttemptCap)}));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("# binpick 0.1.0 commit abc1234", 0), 0u);
  EXPECT_EQ(lines[2],
            "experiment,planner,repeat,scene_seed,cell_draw,objects,NoT,OP,MT,cleared,alpha,beta,attempts,successes,GSR,"
            "DR,end,error,wall_s");
  EXPECT_EQ(lines[3], "t1,gdi,0,1000,0,5,5,3,7,true,0.600000,0.714286,7,5,0.714286,1.000000,cleared,,12.500");
  EXPECT_EQ(lines[4], "t1,gdi,1,1001,0,3,3,1,9,false,0.333333,0.333333,8,1,0.125000,0.333333,attempt_cap,,12.500");
}

// ----------------------------------------------------------------- tables

std::vector<ExperimentSummaryInput> paper_experiments() {
  ExperimentSummaryInput red;
  red.name = "table1_clutter_red_5";
  red.table = "I";
  red.label = "Clutter(Red)";
  red.arrangement = "clutter";
  red.paper = PaperRow{11, 10, 12, 90.90, 91.67};
  // OP 5, 3, 4; MT 5, 7, 6; one run that failed in simulation.
  red.runs = {run_of(red.name, "gdi", 0, 5, "SSSSS", RunEnd::kCleared),
              run_of(red.name, "gdi", 1, 5, "SFSSFSS", RunEnd::kCleared),
              run_of(red.name, "gdi", 2, 5, "SSFSSS", RunEnd::kCleared),
              run_of(red.name, "gdi", 3, 5, "SF", RunEnd::kError, Outcome::kError)};

  ExperimentSummaryInput red2;
  red2.name = "table1_clutter_red_10";
  red2.table = "I";
  red2.label = "Clutter(Red)";
  red2.arrangement = "clutter";
  red2.paper = PaperRow{10, 8, 13, 80, 76.92};

  ExperimentSummaryInput wood;
  wood.name = "table2_separated_wood";
  wood.table = "II";
  wood.label = "Seperated(Wood)";
  wood.arrangement = "separated";
  wood.paper = PaperRow{15, 15, 15, 100, 100};
  wood.runs = {run_of(wood.name, "gdi", 0, 3, "SSS", RunEnd::kCleared)};

  ExperimentSummaryInput t3c;
  t3c.name = "table3_clutter";
  t3c.table = "III";
  t3c.label = "Clutter";
  t3c.arrangement = "clutter";
  t3c.runs = {run_of(t3c.name, "random", 0, 4, "SFFFF", RunEnd::kFailureCap, Outcome::kNoGrasp),
              run_of(t3c.name, "gdi", 0, 4, "SSSS", RunEnd::kCleared)};

  ExperimentSummaryInput t3s;
  t3s.name = "table3_separated";
  t3s.table = "III";
  t3s.label = "Separated";
  t3s.arrangement = "separated";
  t3s.runs = {run_of(t3s.name, "random", 0, 4, "SLFSS", RunEnd::kCleared, Outcome::kClosedOnNothing)};
  return {red, red2, wood, t3c, t3s};
}

TEST(TablesMarkdown, HasTheSectionsAndTheProvenance) {
  const std::string md = tables_markdown(provenance(), paper_experiments());
  EXPECT_EQ(md.rfind("# binpick results", 0), 0u);
  EXPECT_NE(md.find("_binpick 0.1.0, commit abc1234_"), std::string::npos);
  EXPECT_NE(md.find("`binpick trial --experiments paper.yaml`"), std::string::npos);
  EXPECT_NE(md.find("<!-- configuration: " + configuration_id(provenance().configuration) + " (experiments.json) -->"),
            std::string::npos);
  const auto i = md.find("## Table I — cluttered environment");
  const auto ii = md.find("## Table II — no clutter");
  const auto iii = md.find("## Table III — comparison of strategies");
  const auto f = md.find("## Failure reasons");
  ASSERT_NE(i, std::string::npos);
  ASSERT_NE(ii, std::string::npos);
  ASSERT_NE(iii, std::string::npos);
  ASSERT_NE(f, std::string::npos);
  EXPECT_LT(i, ii);
  EXPECT_LT(ii, iii);
  EXPECT_LT(iii, f);
}

// How the trials went, counted by hand: run 0 "FSFS" (its first trial
// failed; the failure moved nothing), run 1 "SFF" aiming twice at the same
// object, the second at rank 2, and the scenes' layout once per repeat.
TEST(TablesMarkdown, HowTheTrialsWentAndTheScenesCountByHand) {
  ExperimentSummaryInput e;
  e.name = "t1";
  e.table = "I";
  e.arrangement = "separated";
  RunRecord a = run_of("t1", "gdi", 0, 2, "FSFS", RunEnd::kCleared);
  RunRecord b = run_of("t1", "gdi", 1, 3, "SFF", RunEnd::kFailureCap);
  for (auto& x : a.attempts) x.rank = 1, x.moved_m = 0.0;
  for (auto& x : b.attempts) x.rank = 1;
  a.attempts[2].moved_m = 0.02;
  b.attempts[1].target = b.attempts[2].target = "box_9";
  b.attempts[2].rank = 2;
  a.layout = {0.040, 0.050, 0.035};
  b.layout = {0.030, 0.070, 0.033};
  RunRecord b2 = b;  // another planner on repeat 1's scene: counted once
  b2.planner = "oracle";
  e.runs = {a, b, b2};
  const std::string md = tables_markdown(provenance(), {e});
  const auto trials = table_rows(md, "## How the trials went");
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0][3], "first trial (%)");
  EXPECT_EQ(find_row(trials, "t1", "gdi"),
            (std::vector<std::string>{"t1", "gdi", "2", "50 (1/2)", "43 (3/7)", "50 (3/6)", "0 (0/1)", "50 (1/2)",
                                      "25 (1/4)", "1", "0", "1", "0", "0"}));
  const auto scenes = table_rows(md, "## The scenes");
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(scenes[1], (std::vector<std::string>{"t1", "separated", "2", "3", "30.0", "60.0", "33.0"}));
}

TEST(TablesMarkdown, TableOnePutsThePaperRowBesideBinpicksMeanAndCi) {
  const auto rows = table_rows(tables_markdown(provenance(), paper_experiments()),
                               "## Table I — cluttered environment");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"Environment", "Source", "NoT", "OP", "MT", "alpha (%)", "beta (%)"}));
  EXPECT_EQ(find_row(rows, "Clutter(Red)", "paper"),
            (std::vector<std::string>{"Clutter(Red)", "paper", "11", "10", "12", "90.90", "91.67"}));
  // Hand-computed: OP {5,3,4}, MT {5,7,6}, alpha {1, .6, .8}, beta {1, 5/7, 5/6};
  // half width t(0.975, 2) s / sqrt(3) = 2.484138 s.
  EXPECT_EQ(find_row(rows, "Clutter(Red)", "binpick gdi (n=3, 1 error left out)"),
            (std::vector<std::string>{"Clutter(Red)", "binpick gdi (n=3, 1 error left out)", "5", "4.0 ± 2.5",
                                      "6.0 ± 2.5", "80.00 ± 49.68", "84.92 ± 35.65"}));
  // The second experiment has a paper row and no runs.
  EXPECT_EQ(find_row(rows, "Clutter(Red)", "binpick (no runs)").size(), 7u);
  // Paper average: (90.90 + 80) / 2 and the pooled binpick runs.
  const auto paper_avg = find_row(rows, "**average**", "paper (2 experiments)");
  ASSERT_EQ(paper_avg.size(), 7u);
  EXPECT_EQ(paper_avg[5], "85.45");
  const auto binpick_avg = find_row(rows, "**average**", "binpick gdi (n=3, 1 error left out)");
  ASSERT_EQ(binpick_avg.size(), 7u);
  EXPECT_EQ(binpick_avg[5], "80.00 ± 49.68");
}

TEST(TablesMarkdown, TableTwoUsesItsOwnExperiments) {
  const auto rows = table_rows(tables_markdown(provenance(), paper_experiments()), "## Table II — no clutter");
  EXPECT_EQ(find_row(rows, "Seperated(Wood)", "paper"),
            (std::vector<std::string>{"Seperated(Wood)", "paper", "15", "15", "15", "100.00", "100.00"}));
  EXPECT_EQ(find_row(rows, "Seperated(Wood)", "binpick gdi (n=1)"),
            (std::vector<std::string>{"Seperated(Wood)", "binpick gdi (n=1)", "3", "3.0", "3.0", "100.00",
                                      "100.00"}));
  EXPECT_TRUE(find_row(rows, "Clutter(Red)", "paper").empty());
}

TEST(TablesMarkdown, TableThreeComparesPlannersWithThePaper) {
  const auto rows =
      table_rows(tables_markdown(provenance(), paper_experiments()), "## Table III — comparison of strategies");
  ASSERT_GE(rows.size(), 7u);
  EXPECT_EQ(rows[0][0], "Planner");
  EXPECT_EQ(rows[1][0], "random");
  EXPECT_EQ(rows[2][0], "centroid");
  EXPECT_EQ(rows[3][0], "min_eigen_axis");
  EXPECT_EQ(rows[4][0], "highest_point");
  EXPECT_EQ(rows[5][0], "gdi");
  EXPECT_EQ(rows[6][0], "learning (Pinto & Gupta)");
  // random: clutter SFFF.. -> OP 1 of 4; separated SSFS -> 3 of 4.
  // GSR {1/5, 4/5}: 50 ± 12.706205 * 0.424264 / sqrt(2) = 381.19.
  EXPECT_EQ(rows[1], (std::vector<std::string>{"random", "25.00", "75.00", "50.00 ± 381.19", "62.50 ± 476.48", "2",
                                               "15% (random strategy)"}));
  EXPECT_EQ(rows[2][1], "—");
  EXPECT_NE(rows[2][6].find("92% no clutter, 40% clutter"), std::string::npos);
  // gdi: Table III clutter run, separated from Table II (marked).
  EXPECT_EQ(rows[5][1], "100.00");
  EXPECT_EQ(rows[5][2], "100.00 †");
  EXPECT_EQ(rows[5][5], "2");
  EXPECT_NE(rows[5][6].find("95.5% no clutter, 88.18% clutter"), std::string::npos);
  EXPECT_NE(rows[6][6].find("86.3%"), std::string::npos);
}

TEST(TablesMarkdown, FailureReasonsCountOutcomesPerPlannerAndArrangement) {
  const auto rows = table_rows(tables_markdown(provenance(), paper_experiments()), "## Failure reasons");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"Planner", "Arrangement", "runs", "attempts", "(not trials)", "success",
                                               "(landed outside)", "no_grasp", "unreachable", "wall_collision", "collision", "closed_on_nothing",
                                               "slipped", "dropped_outside", "error"}));
  EXPECT_EQ(find_row(rows, "random", "clutter"),
            (std::vector<std::string>{"random", "clutter", "1", "5", "0", "1", "0", "4", "0", "0", "0", "0", "0", "0", "0"}));
  EXPECT_EQ(find_row(rows, "random", "separated"),
            (std::vector<std::string>{"random", "separated", "1", "5", "0", "4", "1", "0", "0", "0", "0", "1", "0", "0", "0"}));
  // gdi in clutter: Table I's 4 runs (5 + 7 + 6 + 2 attempts: 16 successes,
  // 3 slips, 1 error) and Table III's run (4 successes).
  EXPECT_EQ(find_row(rows, "gdi", "clutter"),
            (std::vector<std::string>{"gdi", "clutter", "5", "24", "0", "20", "0", "0", "0", "0", "0", "0", "3", "0", "1"}));

  // Plans with no executable grasp are counted apart (and are not trials
  // unless the run's limits count them).
  auto experiments = paper_experiments();
  int idle = 0;
  for (auto& e : experiments)
    for (auto& run : e.runs)
      if (run.planner == "random" && e.arrangement == "clutter")
        for (auto& a : run.attempts)
          if (a.outcome == Outcome::kNoGrasp) {
            a.executed = false;
            ++idle;
          }
  ASSERT_EQ(idle, 4);
  const auto marked = table_rows(tables_markdown(provenance(), experiments), "## Failure reasons");
  EXPECT_EQ(find_row(marked, "random", "clutter")[4], "4");
}

TEST(TablesMarkdown, ColumnsArePaddedToOneWidth) {
  const std::string md = tables_markdown(provenance(), paper_experiments());
  std::vector<std::size_t> widths;
  bool inside = false;
  for (const auto& line : lines_of(md)) {
    if (line.rfind("## Table I ", 0) == 0) inside = true;
    else if (line.rfind("## ", 0) == 0) inside = false;
    if (!inside || line.empty() || line[0] != '|') continue;
    std::size_t w = 0;
    for (unsigned char c : line) w += (c & 0xC0) != 0x80;
    widths.push_back(w);
  }
  ASSERT_GT(widths.size(), 3u);
  for (std::size_t w : widths) EXPECT_EQ(w, widths.front());
}

TEST(TablesMarkdown, EmptyInputSaysSo) {
  const std::string md = tables_markdown(provenance(), {});
  EXPECT_NE(md.find("## Table I — cluttered environment\n\n_No experiments for this table._"), std::string::npos);
  EXPECT_NE(md.find("## Failure reasons\n\n_No runs._"), std::string::npos);
}

}  // namespace
}  // namespace binpick::trial

namespace binpick::trial {
namespace {

// Table I with the oracle and both GDI readings on the same two scenes.
std::vector<ExperimentSummaryInput> ledger_experiments() {
  ExperimentSummaryInput e;
  e.name = "table1_clutter";
  e.table = "I";
  e.label = "Clutter(Red)";
  e.arrangement = "clutter";
  e.paper = PaperRow{4, 4, 4, 100, 100};
  e.runs = {run_of(e.name, "oracle", 0, 4, "SSSS", RunEnd::kCleared),
            run_of(e.name, "oracle", 1, 4, "SSFSS", RunEnd::kCleared),
            run_of(e.name, "gdi_share_true_segmentation", 0, 4, "SFSSS", RunEnd::kCleared),
            run_of(e.name, "gdi_share_true_segmentation", 1, 4, "SSSS", RunEnd::kCleared),
            run_of(e.name, "gdi_share", 0, 4, "SSFSS", RunEnd::kCleared),
            run_of(e.name, "gdi_share", 1, 4, "SFFSS", RunEnd::kCleared),
            run_of(e.name, "gdi_max", 0, 4, "SFFFFF", RunEnd::kFailureCap),
            run_of(e.name, "gdi_max", 1, 4, "FSFFFFF", RunEnd::kFailureCap),
            run_of(e.name, "gdi_share_memory", 0, 4, "SSSS", RunEnd::kCleared),
            run_of(e.name, "gdi_share_memory", 1, 4, "SSFSS", RunEnd::kCleared),
            run_of(e.name, "oracle_memory", 1, 4, "SSSS", RunEnd::kCleared),
            run_of(e.name, "gdi_plus", 0, 4, "SSSS", RunEnd::kCleared),
            run_of(e.name, "gdi_plus", 1, 4, "SSFF", RunEnd::kFailureCap)};
  // The oracle's second run: its failed trial and the success after it were pushes.
  e.runs[1].attempts[2].push = true;
  e.runs[1].attempts[3].push = true;
  return {e};
}

TEST(GapMarkdown, StepsFromThePaperToGdiInOrderWithPairedChanges) {
  const std::string md = gap_markdown(provenance(), ledger_experiments());
  EXPECT_EQ(md.rfind("# binpick: the gap to the paper", 0), 0u);
  const auto rows = table_rows(md, "## Table I (clutter)");
  ASSERT_EQ(rows.size(), 13u);  // header + 12 steps
  EXPECT_EQ(rows[1][0], "paper (the real cell)");
  EXPECT_EQ(rows[1][2], "100.00");
  EXPECT_EQ(rows[2][0], "oracle, this cell (`oracle`)");
  // OP 4 and 3 of 4: alpha 100, 75 -> 87.5; from the paper's 100: -12.5.
  EXPECT_EQ(rows[2][2].substr(0, 5), "87.50");
  EXPECT_EQ(rows[2][3], "-12.5");
  // 8 of its 9 trials picked (pooled over both runs).
  EXPECT_EQ(rows[2][5], "88.9 (8 of 9)");
  // Its grasps and its pushes, apart; no other planner pushed.
  EXPECT_NE(md.find("- `oracle`: 8 of 9 (88.9 %) of its trials succeeded: 7 of 7 (100.0 %) of its grasps, 1 of 2 "
                    "(50.0 %) of its pushes.\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("- `gdi_share`:"), std::string::npos);
  EXPECT_EQ(rows[3][0], "GDI's stage 5 on the true segmentation, noise-free depth (`gdi_share_true_segmentation`)");
  // OP 3, 4 (75, 100) against the oracle's 100, 75: -25 and +25.
  EXPECT_EQ(rows[3][2].substr(0, 5), "87.50");
  EXPECT_EQ(rows[3][3].rfind("0.0 ±", 0), 0u) << rows[3][3];
  EXPECT_EQ(rows[3][6], "2");
  EXPECT_EQ(rows[4][6], "0");  // no noise-free runs here
  EXPECT_EQ(rows[4][5], "—");
  EXPECT_EQ(rows[5][0], "GDI, share of positive deviations, Kinect V1 noise (`gdi_share`)");
  // gdi_share OP 3, 2 (75, 50) against the true segmentation's 75, 100:
  // 0 and -50 (the last measured row above, past the unmeasured one).
  EXPECT_EQ(rows[5][3].rfind("-25.0 ±", 0), 0u) << rows[5][3];
  EXPECT_NE(rows[5][3].find("(n=2)"), std::string::npos);
  // gdi_max OP 1, 1 (25, 25) against gdi_share's 75, 50: -50, -25.
  EXPECT_EQ(rows[6][3].substr(0, 5), "-37.5");
  // The protocol rows are paired with the row they change, not the row above:
  // gdi_share_memory OP 4, 3 (100, 75) against gdi_share's 75, 50.
  EXPECT_EQ(rows[7][0], "protocol: gdi_share with a failure memory (`gdi_share_memory`)");
  EXPECT_EQ(rows[7][3].rfind("25.0 ±", 0), 0u) << rows[7][3];
  // oracle_memory has repeat 1 only: 100 against the oracle's 75.
  EXPECT_EQ(rows[8][0], "protocol: the oracle with a failure memory (`oracle_memory`)");
  EXPECT_EQ(rows[8][3], "25.0 (n=1)");
  EXPECT_EQ(rows[8][6], "1");
  // The failure-cap row is not in these runs: a row that says so.
  EXPECT_EQ(rows[9][0], "protocol: gdi_share under the failure cap (`gdi_share_failure_cap`)");
  EXPECT_EQ(rows[9][6], "0");
  // GDI+ is paired with gdi_share, the index it replaces: OP 4, 2 (100, 50)
  // against 75, 50: +25 and 0.
  // Nor are the rank-1 and l_v rows.
  EXPECT_EQ(rows[10][0], "protocol: gdi_share executing rank 1 only (`gdi_share_rank1`)");
  EXPECT_EQ(rows[11][0], "execution: gdi_share opening to l_v (`gdi_share_lv_opening`)");
  EXPECT_EQ(rows[11][6], "0");
  EXPECT_EQ(rows[12][0], "beyond the paper: GDI+ (the metric gripper), Kinect V1 noise (`gdi_plus`)");
  EXPECT_EQ(rows[12][3].rfind("12.5 ±", 0), 0u) << rows[12][3];
  // Its targets: against the better reading (gdi_share's 62.5 beats
  // gdi_max's 25) and the oracle (100, 75: 0 and -25), and its failures
  // (2 of its 8 trials slipped).
  EXPECT_NE(md.find("GDI+ against its targets (README: GDI+; clutter: at least 10 pp above the better reading of "
                    "GDI, within 10 pp of the oracle)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- alpha 75.00 %\n- change from `gdi_share` (the better reading of GDI): 12.5 ±"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- change from `oracle`: -12.5 ±"), std::string::npos) << md;
  EXPECT_NE(md.find("pp (n=2)\n- its trials that failed, by how they ended (share of all its trials): slipped "
                    "25.0 %\n"),
            std::string::npos)
      << md;
  // Table II has no runs: its steps are there, unmeasured, and no GDI+ targets.
  // Without the cross rows there is no both-order ledger.
  EXPECT_EQ(md.find("in steps measured in both orders"), std::string::npos);
  const auto ii = table_rows(md, "## Table II (separated)");
  ASSERT_EQ(ii.size(), 13u);
  EXPECT_EQ(ii[2][6], "0");
  EXPECT_EQ(md.find("separated: at least 95 %"), std::string::npos);
}

TEST(TablesMarkdown, ListsBothGdiReadingsAndTheOracleWithTheirMeaning) {
  const std::string md = tables_markdown(provenance(), ledger_experiments());
  const auto rows = table_rows(md, "## Table I — cluttered environment");
  EXPECT_FALSE(find_row(rows, "Clutter(Red)", "binpick gdi_max (n=2)").empty());
  EXPECT_FALSE(find_row(rows, "Clutter(Red)", "binpick gdi_share (n=2)").empty());
  EXPECT_FALSE(find_row(rows, "Clutter(Red)", "binpick oracle (n=2)").empty());
  EXPECT_NE(md.find("- `gdi_max`: GDI, eq. 2 as printed (max deviation)"), std::string::npos);
  EXPECT_NE(md.find("- `gdi_share`: GDI, as the text describes (share of positive deviations)"), std::string::npos);
  EXPECT_NE(md.find("- `oracle`: oracle"), std::string::npos);
  // Table III falls back to their Table I runs (marked), after the baselines.
  const auto iii = table_rows(md, "## Table III — comparison of strategies");
  ASSERT_GE(iii.size(), 12u);
  EXPECT_EQ(iii[5][0], "gdi_max");
  EXPECT_EQ(iii[6][0], "gdi_share");
  EXPECT_EQ(iii[7][0], "gdi_share_true_segmentation");
  EXPECT_EQ(iii[8][0], "gdi_share_memory");
  // GDI+ is binpick's, not the paper's: no paper figure beside it.
  EXPECT_EQ(iii[9][0], "gdi_plus");
  EXPECT_EQ(iii[9][6], "— (beyond the paper)");
  EXPECT_EQ(iii[10][0], "oracle");
  EXPECT_EQ(iii[10][1], "87.50 ± 158.83 †");
  EXPECT_EQ(iii[11][0], "oracle_memory");
}

TEST(IsolationMarkdown, CountsEachMethodPerEnvironmentAndNamesPoolObjectsBelowTarget) {
  IsolationInput soap_table{"soap", "table", true, {run_of("alone_soap_table", "oracle", 0, 1, "S", RunEnd::kCleared),
                                                    run_of("alone_soap_table", "oracle", 1, 1, "F", RunEnd::kAttemptCap),
                                                    run_of("alone_soap_table", "gdi_max", 0, 1, "S", RunEnd::kCleared)}};
  IsolationInput soap_bin{"soap", "bin", true, {run_of("alone_soap_bin", "oracle", 0, 1, "S", RunEnd::kCleared)}};
  IsolationInput ball{"ball", "table", false, {run_of("alone_ball_table", "oracle", 0, 1, "F", RunEnd::kAttemptCap)}};
  const std::string md = isolation_markdown(provenance(), {soap_table, soap_bin, ball}, 0.97);
  const auto rows = table_rows("## all\n" + md, "## all");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][2], "oracle table");
  EXPECT_EQ(rows[1], (std::vector<std::string>{"soap", "yes", "1/2", "1/1", "67", "1/1", "—", "100", "slipped 1"}));
  EXPECT_EQ(rows[2][1], "");
  // Only pool objects are held to the target.
  EXPECT_NE(md.find("fewer than 97 % of its attempts: `soap` (1 of 1)"), std::string::npos);
}

TEST(Methods, NamesReadingsAndStreams) {
  EXPECT_EQ(method_names(),
            "random, centroid, min_eigen_axis, highest_point, gdi, gdi_plus, gdi_max, gdi_share, gdi_share_noise_free, "
            "gdi_share_true_segmentation, gdi_share_true_segmentation_noisy, gdi_share_memory, gdi_share_failure_cap, "
            "gdi_share_rank1, gdi_share_lv_opening, gdi_share_oracle_execution, oracle, oracle_memory, "
            "oracle_gdi_execution");
  // GDI+ plans the opening, as the oracle: the gripper opens to it, on its own stream.
  const Method plus = *method_from_string("gdi_plus");
  EXPECT_EQ(plus.planner, PlannerKind::kGdiPlus);
  EXPECT_FALSE(plus.configure(AttemptConfig{}).open_fully);
  EXPECT_TRUE(method_from_string("gdi_share")->configure(AttemptConfig{}).open_fully);
  EXPECT_NE(plus.stream(), method_from_string("gdi")->stream());
  EXPECT_NE(plus.stream(), method_from_string("oracle")->stream());
  // Its margin is the attempt's: the fingers open where GDI+ measured them.
  EXPECT_DOUBLE_EQ(PlanConfig{}.gdi_plus.opening_margin_m, AttemptConfig{}.opening_margin_m);
  EXPECT_FALSE(method_from_string("gdi_mean"));
  // The memory rows differ from their base rows by the memory only, on the same stream.
  const Method share_memory = *method_from_string("gdi_share_memory");
  EXPECT_TRUE(share_memory.memory.on());
  EXPECT_FALSE(method_from_string("gdi_share")->memory.on());
  EXPECT_EQ(share_memory.stream(), method_from_string("gdi_share")->stream());
  EXPECT_EQ(share_memory.gdi_score, method_from_string("gdi_share")->gdi_score);
  EXPECT_TRUE(method_from_string("oracle_memory")->oracle);
  EXPECT_EQ(method_from_string("oracle_memory")->stream(), method_from_string("oracle")->stream());
  const Method max = *method_from_string("gdi_max");
  const Method share = *method_from_string("gdi_share");
  EXPECT_EQ(max.configure(PlanConfig{}).gdi.score, GdiScore::kMaxDeviation);
  PlanConfig p;
  p.gdi.score = GdiScore::kMaxDeviation;
  EXPECT_EQ(share.configure(p).gdi.score, GdiScore::kFreeFraction);
  EXPECT_EQ(share.configure(p).planner, PlannerKind::kGdi);
  EXPECT_EQ(method_from_string("centroid")->configure(p).planner, PlannerKind::kCentroid);
  // The GDI forms share the scene's random stream (same K, same samples),
  // the oracle has its own; the old per-planner streams are kept.
  EXPECT_EQ(max.stream(), share.stream());
  EXPECT_EQ(max.stream(), method_for(PlannerKind::kGdi).stream());
  EXPECT_EQ(max.stream(), 0x100u + static_cast<unsigned>(PlannerKind::kGdi));
  EXPECT_NE(method_from_string("oracle")->stream(), max.stream());
  // Only the oracle opens just as wide as it needs.
  EXPECT_FALSE(method_from_string("oracle")->configure(AttemptConfig{}).open_fully);
  EXPECT_TRUE(share.configure(AttemptConfig{}).open_fully);
  EXPECT_TRUE(method_from_string("gdi_share_noise_free")->noise_free);
  // The true segmentation's ledger step: stage 5 of gdi_share on noise-free
  // depth, from the same random stream.
  const Method segmented = *method_from_string("gdi_share_true_segmentation");
  EXPECT_TRUE(segmented.true_segmentation && segmented.noise_free && !segmented.oracle);
  EXPECT_EQ(segmented.configure(p).gdi.score, GdiScore::kFreeFraction);
  EXPECT_EQ(segmented.stream(), share.stream());
}


// The value at the start of a cell ("-18.8 ± 3.1" -> -18.8).
double leading_number(const std::string& cell) { return std::stod(cell.substr(0, cell.find(' '))); }

TEST(GapMarkdown, BothOrderLedgerAddsUpAndAveragesEachStepOverItsOrders) {
  // Two scenes of four objects; OP of 4 gives alpha in quarters:
  //            oracle  oracle_gdi_exec  gdi_share_oracle_exec  gdi_share  true_seg  true_seg_noisy  noise_free
  // scene 0     100         75                 50                 25          75          50             50
  // scene 1     100        100                 75                 50         100          75             75
  const std::map<int, std::string> op = {{4, "SSSS"}, {3, "SSFSS"}, {2, "SFFSS"}, {1, "SFFFSSS"}};
  const std::vector<std::pair<std::string, std::vector<int>>> rows_op = {
      {"oracle", {4, 4}},
      {"oracle_gdi_execution", {3, 4}},
      {"gdi_share_oracle_execution", {2, 3}},
      {"gdi_share", {1, 2}},
      {"gdi_share_true_segmentation", {3, 4}},
      {"gdi_share_true_segmentation_noisy", {2, 3}},
      {"gdi_share_noise_free", {2, 3}}};
  ExperimentSummaryInput e;
  e.name = "table1_clutter";
  e.table = "I";
  e.arrangement = "clutter";
  e.paper = PaperRow{4, 4, 4, 90, 90};
  for (const auto& [planner, ops] : rows_op)
    for (int r = 0; r < 2; ++r) e.runs.push_back(run_of(e.name, planner, r, 4, op.at(ops[r]), RunEnd::kCleared));
  const std::string md = gap_markdown(provenance(), {e});
  const auto at = md.find("### The gap from the oracle to `gdi_share`, in steps measured in both orders");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string section = md.substr(at, md.find("## Table II") - at);
  const auto rows = table_rows("## x\n" + section.substr(section.find('\n')), "## x");
  ASSERT_EQ(rows.size(), 13u) << section;  // header + 12
  const auto value = [&](const std::string& step) {
    for (const auto& r : rows)
      if (r[0] == step) return leading_number(r[2]);
    ADD_FAILURE() << "no row " << step;
    return 0.0;
  };
  EXPECT_DOUBLE_EQ(value("the oracle on these runs"), 100.0);
  // Execution: scene 0 (-25 - 25) / 2, scene 1 (0 - 25) / 2: -18.75.
  EXPECT_NEAR(value("execution, the oracle's -> GDI's (mean of the two orders)"), -18.75, 0.051);
  EXPECT_NEAR(value("with the oracle's grasp"), -12.5, 1e-9);
  EXPECT_NEAR(value("with GDI's grasp"), -25.0, 1e-9);
  // Grasp choice: scene 0 (-50 - 50) / 2, scene 1 (-25 - 50) / 2: -43.75.
  EXPECT_NEAR(value("grasp choice, the oracle's -> GDI's (mean of the two orders)"), -43.75, 0.051);
  EXPECT_NEAR(value("under the oracle's execution"), -37.5, 1e-9);
  EXPECT_NEAR(value("under GDI's execution"), -50.0, 1e-9);
  // Under GDI's execution: stage 5 0, stages 1-4 -25, noise -25: -50.
  EXPECT_NEAR(value("of which stage 5 on the true segmentation, noise-free (one order: the oracle has no perception)"),
              0.0, 1e-9);
  EXPECT_NEAR(value("of which stages 1-4 instead of the true segmentation (mean over noise-free and noisy)"), -25.0,
              1e-9);
  EXPECT_NEAR(value("of which the Kinect V1's noise (mean over true and found segmentation)"), -25.0, 1e-9);
  // The total is the two steps' sum, whatever the order.
  EXPECT_NEAR(value("total, the oracle -> `gdi_share` (= execution + grasp choice)"), -62.5, 1e-9);
  EXPECT_NEAR(value("the two orders differ by (the interaction)"), -12.5, 1e-9);
  EXPECT_NE(section.find("from the oracle's 100.0 % to `gdi_share`'s 37.5 % (-62.5 pp)"), std::string::npos) << section;
  EXPECT_NE(section.find("The paper's alpha (the mean of its rows, 90.0 %) is 10.0 pp below this cell's oracle"),
            std::string::npos)
      << section;
  // A run that one of the four rows lacks is left out of every step.
  e.runs.erase(std::remove_if(e.runs.begin(), e.runs.end(),
                              [](const RunRecord& r) { return r.planner == "gdi_share" && r.repeat == 1; }),
               e.runs.end());
  const std::string one = gap_markdown(provenance(), {e});
  EXPECT_NE(one.find("Paired over the 1 runs that every row below has"), std::string::npos);
  EXPECT_NE(one.find("(-75.0 pp)"), std::string::npos);
}

TEST(BandStats, NominalPlusEachDrawsPairedShiftWithPercentiles) {
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0.05), 1.2);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0.95), 4.8);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
  // Nominal: OP 4 and 2 of 4 (100, 50: 75). Draws 1-3 on scene 0 only:
  // 75, 50, 100, shifts -25, -50, 0 from its nominal 100.
  ExperimentSummaryInput e;
  e.name = "table2_separated";
  e.table = "II";
  e.label = "Seperated(Red)";
  e.arrangement = "separated";
  e.paper = PaperRow{4, 4, 4, 60, 60};
  e.band = "friction x U(0.70, 1.30)";
  e.runs = {run_of(e.name, "gdi_share", 0, 4, "SSSS", RunEnd::kCleared),
            run_of(e.name, "gdi_share", 1, 4, "SFFSS", RunEnd::kCleared)};
  const std::vector<std::string> draws = {"SSFSS", "SFFSS", "SSSS"};
  for (int k = 0; k < 3; ++k) {
    RunRecord r = run_of(e.name, "gdi_share", 0, 4, draws[static_cast<std::size_t>(k)], RunEnd::kCleared);
    r.cell_draw = k + 1;
    e.band_runs.push_back(r);
  }
  // A band run in a simulation error counts nowhere.
  RunRecord broken = run_of(e.name, "gdi_share", 1, 4, "S", RunEnd::kError);
  broken.cell_draw = 1;
  e.band_runs.push_back(broken);
  const std::vector<BandStats> b = band_stats({e});
  ASSERT_EQ(b.size(), 2u);  // the experiment, Table II pooled
  EXPECT_EQ(b[0].experiment, e.name);
  EXPECT_DOUBLE_EQ(b[0].nominal, 0.75);
  EXPECT_EQ(b[0].draws, 3);
  EXPECT_EQ(b[0].band_runs, 3);
  // 0.75 + {-0.25, -0.5, 0}: median 0.5, 5 % 0.275, 95 % 0.725.
  EXPECT_DOUBLE_EQ(b[0].median, 0.5);
  EXPECT_NEAR(b[0].low, 0.275, 1e-12);
  EXPECT_NEAR(b[0].high, 0.725, 1e-12);
  EXPECT_DOUBLE_EQ(*b[0].paper, 0.6);
  EXPECT_TRUE(b[1].experiment.empty());
  EXPECT_DOUBLE_EQ(b[1].median, 0.5);
  // In tables.md, beside the point value, with where the paper falls; the
  // other tables count the nominal runs only.
  const std::string md = tables_markdown(provenance(), {e});
  const auto rows = table_rows(md, "## The cell's uncertainty");
  ASSERT_EQ(rows.size(), 3u) << md;
  EXPECT_EQ(rows[1], (std::vector<std::string>{"table2_separated", "gdi_share", "75.0 (n=2)", "50.0", "27.5 – 72.5",
                                               "3 draws, 3 runs", "60.00", "inside the band"}));
  EXPECT_NE(md.find("declared distribution (friction x U(0.70, 1.30);"), std::string::npos);
  EXPECT_FALSE(find_row(table_rows(md, "## Table II — no clutter"), "Seperated(Red)", "binpick gdi_share (n=2)").empty());
  // Without band runs, no section.
  e.band_runs.clear();
  EXPECT_EQ(tables_markdown(provenance(), {e}).find("## The cell's uncertainty"), std::string::npos);
}

TEST(TablesMarkdown, WhereTheSampledPosesWentPoolsStandingAndLowObjects) {
  ExperimentSummaryInput e;
  e.name = "table2_separated";
  e.table = "II";
  e.label = "Seperated(Red)";
  e.arrangement = "separated";
  RunRecord run = run_of(e.name, "gdi_share", 0, 2, "SS", RunEnd::kCleared);
  run.first_samples = {{"bottle", 0.21, 500, 40, 4, 0, 6, 20, 10, 0}, {"soap", 0.033, 900, 60, 54, 0, 0, 2, 4, 2}};
  RunRecord other = run;
  other.planner = "gdi_max";  // gdi_share's only
  e.runs = {run, other};
  const std::string md = tables_markdown(provenance(), {e});
  const auto rows = table_rows(md, "## Where the sampled poses went");
  ASSERT_EQ(rows.size(), 3u) << md;
  EXPECT_EQ(rows[1], (std::vector<std::string>{"separated", "lower", "1", "60", "90.0", "0.0", "0.0", "3.3", "6.7",
                                               "0 (0.0 %)", "0 (0.0 %)"}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"separated", "standing (top >= 80 mm)", "1", "40", "10.0", "0.0",
                                               "15.0", "50.0", "25.0", "0 (0.0 %)", "1 (100.0 %)"}));
  const auto lines = lines_of(samples_csv(provenance(), {run}));
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[2], "experiment,planner,repeat,scene_seed,object,top_m,pixels,sampled,kept,centre_invalid,"
                      "below_margin,end_invalid,ends_differ,grasps");
  EXPECT_EQ(lines[3], "table2_separated,gdi_share,0,1000,bottle,0.2100,500,40,4,0,6,20,10,0");
}

TEST(Methods, CrossRowsExecuteOneMethodsGraspTheOthersWay) {
  AttemptConfig a;
  a.opening_margin_m = 0.02;
  const Method og = *method_from_string("oracle_gdi_execution");
  EXPECT_TRUE(og.oracle);
  EXPECT_EQ(og.execution, Execution::kGdi);
  EXPECT_TRUE(og.configure(a).open_fully);
  EXPECT_FALSE(og.pads_at_centre_of_mass());
  EXPECT_TRUE(method_from_string("oracle")->pads_at_centre_of_mass());
  EXPECT_EQ(og.stream(), method_from_string("oracle")->stream());
  const Method go = *method_from_string("gdi_share_oracle_execution");
  EXPECT_FALSE(go.oracle);
  EXPECT_FALSE(go.configure(a).open_fully);
  EXPECT_DOUBLE_EQ(go.configure(a).opening_margin_m, 0.02);
  EXPECT_TRUE(go.pads_at_centre_of_mass());
  EXPECT_TRUE(go.simulation_only());
  EXPECT_EQ(go.stream(), method_from_string("gdi_share")->stream());
  // l_v: the planned line, no margin; GDI's depth; runs on a real cell.
  const Method lv = *method_from_string("gdi_share_lv_opening");
  EXPECT_FALSE(lv.configure(a).open_fully);
  EXPECT_DOUBLE_EQ(lv.configure(a).opening_margin_m, 0.0);
  EXPECT_FALSE(lv.pads_at_centre_of_mass());
  EXPECT_FALSE(lv.simulation_only());
  // Rank 1 only: one ranked grasp offered; the rest as gdi_share.
  const Method rank1 = *method_from_string("gdi_share_rank1");
  EXPECT_EQ(rank1.top_n, std::optional<int>(1));
  EXPECT_FALSE(method_from_string("gdi_share")->top_n);
  EXPECT_TRUE(rank1.configure(a).open_fully);
  // The true segmentation on noisy depth.
  const Method tn = *method_from_string("gdi_share_true_segmentation_noisy");
  EXPECT_TRUE(tn.true_segmentation && !tn.noise_free);
  EXPECT_TRUE(tn.simulation_only());
  EXPECT_FALSE(method_from_string("gdi_share")->simulation_only());
}

}  // namespace
}  // namespace binpick::trial
