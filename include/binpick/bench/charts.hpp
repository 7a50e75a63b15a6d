// The plots of a results folder (plots/*.png and *.svg), from the same
// numbers as its tables (trial/table_stats.hpp) and drawn by binpick::plot.
#pragma once

#include <string>
#include <vector>

#include "binpick/plot/chart.hpp"
#include "binpick/trial/report.hpp"

namespace binpick::bench {

struct NamedChart {
  std::string stem;  ///< file name without extension, e.g. "table1_alpha"
  plot::Chart chart;
  int width_px = 1100;
  bool timing = false;  ///< drawn from wall times: differs between machines and runs
};

/// Table I and II's alpha and beta per experiment and planner beside the
/// paper's (table1_alpha, table1_beta, table2_alpha, table2_beta), Table
/// III's alpha per planner in clutter and separated (table3_alpha), how the
/// attempts ended per planner (outcomes_clutter, outcomes_separated), the wall time of
/// an attempt split into render, plan and the rest (attempt_time), and each
/// object's share of successes alone (objects, when `isolation` has runs).
/// Charts without data (a table with no experiment) are left out.
std::vector<NamedChart> result_charts(const std::vector<trial::ExperimentSummaryInput>& experiments,
                                      const std::vector<trial::IsolationInput>& isolation);

}  // namespace binpick::bench
