// The plots' numbers are the tables' numbers: the charts of a few known runs.
#include "binpick/bench/charts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "binpick/trial/report.hpp"

namespace binpick {
namespace {

/// A run of `objects` objects whose attempts end as `outcomes` say.
trial::RunRecord run_of(const std::string& planner, int repeat, int objects, const std::vector<trial::Outcome>& outcomes) {
  trial::RunRecord run;
  run.experiment = "e";
  run.planner = planner;
  run.repeat = repeat;
  run.objects = objects;
  run.end = trial::RunEnd::kCleared;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    trial::AttemptRecord a;
    a.attempt = static_cast<int>(i) + 1;
    a.planner = planner;
    a.outcome = outcomes[i];
    a.render_ms = 10.0;
    a.plan_ms = 30.0;
    a.attempt_ms = 100.0;
    run.attempts.push_back(a);
  }
  return run;
}

const bench::NamedChart* find(const std::vector<bench::NamedChart>& charts, const std::string& stem) {
  for (const auto& c : charts) {
    if (c.stem == stem) return &c;
  }
  return nullptr;
}

TEST(Charts, TableOneAlphaIsTheTablesMeanAndCi) {
  using trial::Outcome;
  trial::ExperimentSummaryInput e;
  e.name = "table1_1_clutter_red_11";
  e.table = "I";
  e.label = "Clutter(Red)";
  e.arrangement = "clutter";
  e.paper = trial::PaperRow{11, 10, 11, 90.91, 100.0};
  // alpha 3/4 and 4/4: mean 87.5 %; beta 4/5 and 4/4.
  e.runs = {run_of("gdi", 0, 4, {Outcome::kSuccess, Outcome::kSlipped, Outcome::kSuccess, Outcome::kSuccess, Outcome::kSuccess}),
            run_of("gdi", 1, 4, {Outcome::kSuccess, Outcome::kSuccess, Outcome::kSuccess, Outcome::kSuccess})};
  const std::vector<bench::NamedChart> charts = bench::result_charts({e}, {});

  const bench::NamedChart* alpha = find(charts, "table1_alpha");
  ASSERT_NE(alpha, nullptr);
  ASSERT_EQ(alpha->chart.groups, std::vector<std::string>{"1: Clutter(Red)"});
  ASSERT_EQ(alpha->chart.bars.size(), 1u);
  EXPECT_EQ(alpha->chart.bars[0].name, "gdi");
  const trial::MeanCi expected = trial::mean_ci95({0.75, 1.0});
  EXPECT_DOUBLE_EQ(alpha->chart.bars[0].values[0], 100.0 * expected.mean);
  EXPECT_DOUBLE_EQ(alpha->chart.bars[0].ci_half[0], 100.0 * expected.half_width);
  ASSERT_EQ(alpha->chart.references.size(), 1u);
  EXPECT_DOUBLE_EQ(alpha->chart.references[0].values[0], 90.91);
  // tables.md prints the same mean and CI.
  char text[64];
  std::snprintf(text, sizeof text, "%.2f ± %.2f", 100.0 * expected.mean, 100.0 * expected.half_width);
  EXPECT_NE(trial::tables_markdown({}, {e}).find(text), std::string::npos) << text;

  const bench::NamedChart* beta = find(charts, "table1_beta");
  ASSERT_NE(beta, nullptr);
  EXPECT_DOUBLE_EQ(beta->chart.bars[0].values[0], 100.0 * trial::mean_ci95({0.8, 1.0}).mean);
  EXPECT_EQ(find(charts, "table2_alpha"), nullptr) << "no Table II experiment, no Table II chart";
  EXPECT_EQ(find(charts, "objects"), nullptr) << "no isolation runs, no object chart";

  // The outcomes: 8 of 9 attempts succeeded, 1 slipped, stacked to 100 %.
  const bench::NamedChart* outcomes = find(charts, "outcomes_clutter");
  ASSERT_NE(outcomes, nullptr);
  EXPECT_EQ(outcomes->chart.layout, plot::Layout::kStacked);
  double total = 0.0;
  for (const auto& s : outcomes->chart.bars) {
    total += s.values[0];
    if (s.name == "success") {
      EXPECT_DOUBLE_EQ(s.values[0], 800.0 / 9.0);
    }
    if (s.name == "slipped") {
      EXPECT_DOUBLE_EQ(s.values[0], 100.0 / 9.0);
    }
  }
  EXPECT_DOUBLE_EQ(total, 100.0);

  // Time: 10 ms render, 30 ms plan, 60 ms the rest, flagged as wall time.
  const bench::NamedChart* time = find(charts, "attempt_time");
  ASSERT_NE(time, nullptr);
  EXPECT_TRUE(time->timing);
  ASSERT_EQ(time->chart.bars.size(), 3u);
  EXPECT_DOUBLE_EQ(time->chart.bars[0].values[0], 10.0);
  EXPECT_DOUBLE_EQ(time->chart.bars[1].values[0], 30.0);
  EXPECT_DOUBLE_EQ(time->chart.bars[2].values[0], 60.0);
  // Every chart draws.
  for (const auto& c : charts) EXPECT_NO_THROW(c.chart.validate()) << c.stem;
}

TEST(Charts, TableThreeTakesTheGdiRowFromTableOneAndThePapersFigures) {
  using trial::Outcome;
  trial::ExperimentSummaryInput t1;
  t1.name = "t1";
  t1.table = "I";
  t1.arrangement = "clutter";
  t1.runs = {run_of("gdi", 0, 2, {Outcome::kSuccess, Outcome::kSlipped, Outcome::kSuccess})};
  trial::ExperimentSummaryInput t3;
  t3.name = "t3";
  t3.table = "III";
  t3.arrangement = "clutter";
  t3.runs = {run_of("random", 0, 2, {Outcome::kSlipped, Outcome::kSlipped, Outcome::kSuccess})};
  const std::vector<bench::NamedChart> charts = bench::result_charts({t1, t3}, {});
  const bench::NamedChart* c = find(charts, "table3_alpha");
  ASSERT_NE(c, nullptr);
  // The baselines first (as tables.md lists them), then gdi, marked as from Table I.
  const auto& g = c->chart.groups;
  ASSERT_GE(g.size(), 5u);
  EXPECT_EQ(g[0], "random");
  EXPECT_EQ(g[4], "gdi †");
  EXPECT_DOUBLE_EQ(c->chart.bars[0].values[0], 0.0);   // random: OP 0 in the first 2 trials
  EXPECT_DOUBLE_EQ(c->chart.bars[0].values[4], 50.0);  // gdi: 1 of 2
  EXPECT_TRUE(std::isnan(c->chart.bars[1].values[0])) << "no separated runs";
  EXPECT_DOUBLE_EQ(c->chart.references[0].values[0], 15.0);
  EXPECT_DOUBLE_EQ(c->chart.references[0].values[4], 88.18);
  EXPECT_DOUBLE_EQ(c->chart.references[1].values[1], 92.0);  // the heuristics, separated
}

}  // namespace
}  // namespace binpick
