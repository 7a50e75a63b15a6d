// bench/grade: the graded set's cells from the names, the experiments a grade
// runs, and the tallies, tables and heat maps from its runs.
#include "binpick/bench/grade.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "binpick/sim/cell.hpp"

namespace binpick::bench {
namespace {

TEST(GradeCell, ReadsComplexityAndDifficultyFromTheName) {
  const auto cell = grade_cell("c3_d1_comb_narrow");
  ASSERT_TRUE(cell.has_value());
  EXPECT_EQ(cell->complexity, 3);
  EXPECT_EQ(cell->difficulty, 1);
  for (const std::string bad : {"c5_d1_comb", "c3_d9_comb", "banana", "c3d1_comb", "c3_e1_comb", "c3_d1", ""})
    EXPECT_FALSE(grade_cell(bad).has_value()) << bad;
}

TEST(GradeExperiments, AloneOneTrialAPoseAndInClutterWithTheObjectAlwaysDrawn) {
  GradeConfig config;
  config.repeats = 4;
  config.clutter_objects = 6;
  config.seed = 11;
  const std::vector<trial::Method> planners = {*trial::method_from_string("gdi_plus"),
                                               *trial::method_from_string("oracle")};
  const auto e = grade_experiments("c0_d0_bar_easy", {"banana", "c0_d0_bar_easy", "stapler"}, planners, config);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].name, "grade_alone_c0_d0_bar_easy");
  EXPECT_EQ(e[0].scene.objects, 1);
  EXPECT_EQ(e[0].scene.pool, std::vector<std::string>{"c0_d0_bar_easy"});
  EXPECT_EQ(e[0].limits.max_attempts, 1);
  EXPECT_EQ(e[1].name, "grade_clutter_c0_d0_bar_easy");
  EXPECT_EQ(e[1].scene.objects, 6);
  // The graded object first and always drawn; itself not again as a companion.
  EXPECT_EQ(e[1].scene.pool, (std::vector<std::string>{"c0_d0_bar_easy", "banana", "stapler"}));
  EXPECT_TRUE(e[1].scene.keep_first);
  for (const auto& x : e) {
    EXPECT_EQ(x.repeats, 4);
    EXPECT_EQ(x.seed, 11u);
    ASSERT_EQ(x.planners.size(), 2u);
    EXPECT_EQ(x.planners[0].name, "gdi_plus");
    EXPECT_NO_THROW(x.validate());
  }
  EXPECT_TRUE(is_grade(e));
  Experiment other;
  other.name = "table1_1_clutter_red_11";
  EXPECT_FALSE(is_grade({other}));
  config.repeats = 0;
  EXPECT_THROW(grade_experiments("c0_d0_bar_easy", {}, planners, config), std::invalid_argument);
}

TEST(ClutterCompanions, BuiltInObjectsThatFitTheGripperAboveTheDepthMargin) {
  const auto builtin = objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  const auto names = clutter_companions(builtin);
  EXPECT_GT(names.size(), 20u);
  for (const auto& n : names) {
    const auto* e = builtin.find(n);
    ASSERT_NE(e, nullptr);
    Eigen::Vector3d d = e->dimensions_m;
    std::sort(d.data(), d.data() + 3);
    EXPECT_LE(d[1], 0.08) << n;
    EXPECT_GE(d[0], 0.025) << n;
  }
  // The marker (thinner than 25 mm) is not among them; the banana is.
  EXPECT_EQ(std::count(names.begin(), names.end(), "marker"), 0);
  EXPECT_EQ(std::count(names.begin(), names.end(), "banana"), 1);
}

trial::RunRecord run(const std::string& experiment, const std::string& planner, int repeat,
                     std::vector<std::pair<trial::Outcome, std::string>> attempts) {
  trial::RunRecord r;
  r.experiment = experiment;
  r.planner = planner;
  r.repeat = repeat;
  for (const auto& [outcome, object] : attempts) {
    trial::AttemptRecord a;
    a.outcome = outcome;
    (outcome == trial::Outcome::kSuccess ? a.object : a.target) = object;
    r.attempts.push_back(a);
  }
  return r;
}

TEST(GradeTable, CountsTheRunsThatPickedTheGradedObjectAndWhyItsTrialsFailed) {
  GradeConfig config;
  config.repeats = 2;
  const std::vector<trial::Method> planners = {*trial::method_from_string("gdi_share"),
                                               *trial::method_from_string("oracle")};
  auto experiments = grade_experiments("c1_d4_lshape_heavy", {"banana"}, planners, config);
  const auto more = grade_experiments("c4_d2_arc_thin", {"banana"}, planners, config);
  experiments.insert(experiments.end(), more.begin(), more.end());
  using trial::Outcome;
  const std::vector<trial::RunRecord> runs = {
      run("grade_alone_c1_d4_lshape_heavy", "oracle", 0, {{Outcome::kSuccess, "c1_d4_lshape_heavy_0"}}),
      run("grade_alone_c1_d4_lshape_heavy", "oracle", 1, {{Outcome::kSlipped, "c1_d4_lshape_heavy_0"}}),
      run("grade_alone_c1_d4_lshape_heavy", "gdi_share", 0, {{Outcome::kSlipped, "c1_d4_lshape_heavy_0"}}),
      run("grade_alone_c1_d4_lshape_heavy", "gdi_share", 1, {}),
      // In clutter: a banana picked is not the graded object; then it is.
      run("grade_clutter_c1_d4_lshape_heavy", "oracle", 0,
          {{Outcome::kSuccess, "banana_1"}, {Outcome::kSuccess, "c1_d4_lshape_heavy_0"}}),
      run("grade_clutter_c1_d4_lshape_heavy", "gdi_share", 0,
          {{Outcome::kSuccess, "banana_1"}, {Outcome::kCollision, "c1_d4_lshape_heavy_0"}}),
      run("grade_alone_c4_d2_arc_thin", "oracle", 0, {{Outcome::kSuccess, "c4_d2_arc_thin_0"}}),
      run("table1_1_clutter_red_11", "oracle", 0, {{Outcome::kSuccess, "c4_d2_arc_thin_0"}}),  // not a grade's
  };
  const GradeTable t = grade_table(experiments, runs);
  EXPECT_EQ(t.planners, (std::vector<std::string>{"gdi_share", "oracle"}));
  ASSERT_EQ(t.objects.size(), 2u);
  EXPECT_EQ(t.objects[0].first, "c1_d4_lshape_heavy");
  EXPECT_EQ(t.objects[0].second.complexity, 1);
  EXPECT_EQ(t.objects[0].second.difficulty, 4);
  const GradeTally* oracle_alone = t.find("oracle", "c1_d4_lshape_heavy", "alone");
  ASSERT_NE(oracle_alone, nullptr);
  EXPECT_EQ(oracle_alone->runs, 2);
  EXPECT_EQ(oracle_alone->picked, 1);
  EXPECT_DOUBLE_EQ(oracle_alone->percent(), 50.0);
  EXPECT_EQ(oracle_alone->failures.at("slipped"), 1);
  const GradeTally* share_clutter = t.find("gdi_share", "c1_d4_lshape_heavy", "clutter");
  ASSERT_NE(share_clutter, nullptr);
  EXPECT_EQ(share_clutter->picked, 0);
  EXPECT_EQ(share_clutter->failures.at("collision"), 1);
  EXPECT_EQ(t.find("oracle", "c4_d2_arc_thin", "alone")->runs, 1);  // the table's run not counted
  EXPECT_EQ(t.find("oracle", "c4_d2_arc_thin", "clutter"), nullptr);

  trial::ReportProvenance prov;
  prov.version = "0.1.0";
  prov.git_commit = "abc";
  prov.command = "binpick objects grade";
  const std::string md = grade_markdown(prov, t);
  // The oracle's grid: d4 heavy row, c1 column: 50 alone, 100 in clutter.
  EXPECT_NE(md.find("## oracle"), std::string::npos);
  const std::size_t oracle = md.find("## oracle");
  const std::size_t heavy = md.find("| d4 heavy", oracle);
  ASSERT_NE(heavy, std::string::npos);
  const std::string row = md.substr(heavy, md.find('\n', heavy) - heavy);
  EXPECT_NE(row.find("|           — / — |       50 / 100 |           — / — |"), std::string::npos) << row;
  // gdi_share's trials at it: one slipped alone, one collided in clutter;
  // its second pose alone had no trial at it.
  EXPECT_EQ(t.find("gdi_share", "c1_d4_lshape_heavy", "alone")->never_aimed, 1);
  EXPECT_EQ(oracle_alone->never_aimed, 0);
  EXPECT_NE(md.find("alone slipped 1, clutter collision 1, alone never aimed at in 1 run"), std::string::npos) << md;

  io::OutputSet out;
  add_grade_files(out, prov, t);
  std::vector<std::string> written;
  for (const auto& [path, bytes] : out.files()) written.push_back(path);
  EXPECT_EQ(written, (std::vector<std::string>{"grade.md", "plots/grade_alone.png", "plots/grade_alone.svg",
                                               "plots/grade_clutter.png", "plots/grade_clutter.svg"}));
}

}  // namespace
}  // namespace binpick::bench
