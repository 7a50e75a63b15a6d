// The numbers behind tables.md, for what draws them (the plots): computed by
// the same code as the tables, so a plot and its table always agree.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "binpick/trial/record.hpp"
#include "binpick/trial/report.hpp"

namespace binpick::trial {

/// One planner's runs of an experiment (or of a table), those that ended in
/// a simulation error left out as the tables leave them out.
struct PlannerStats {
  std::string planner;
  MeanCi alpha;  ///< fraction, over runs
  MeanCi beta;   ///< fraction, over runs
  int runs = 0;  ///< counted
  int errors = 0;
};

/// A row group of Table I or II: the paper's row and each planner's.
struct ExperimentStats {
  std::string name;
  std::string label;  ///< the paper's environment column (the name when empty)
  std::optional<PaperRow> paper;
  std::vector<PlannerStats> planners;  ///< in the tables' order
};

/// Table I ("I") or II ("II"): its experiments in the order given.
std::vector<ExperimentStats> table_stats(const std::vector<ExperimentSummaryInput>& experiments,
                                         const std::string& table);

/// A row of Table III: alpha in clutter and separated (a GDI or oracle form
/// without Table III runs of an arrangement takes its Table I/II runs,
/// `*_fallback`), GSR and DR over both.
struct Table3Stats {
  std::string planner;
  MeanCi alpha_clutter, alpha_separated, gsr, dr;
  bool clutter_fallback = false;
  bool separated_fallback = false;
  int runs = 0;
  int errors = 0;
};
std::vector<Table3Stats> table3_stats(const std::vector<ExperimentSummaryInput>& experiments);

/// The paper's Table III figure of a planner as a fraction (random 0.15,
/// heuristics 0.40 in clutter and 0.92 separated, GDI 0.8818 and 0.955), or
/// nothing for planners it has none for.
struct PaperTable3 {
  double clutter = 0.0;
  double separated = 0.0;
};
std::optional<PaperTable3> paper_table3_value(const std::string& planner);

/// How the attempts of a planner in an arrangement ended.
struct OutcomeStats {
  std::string planner;
  std::string arrangement;
  int runs = 0;
  int attempts = 0;
  int not_trials = 0;      ///< plans with no executable grasp
  int landed_outside = 0;  ///< successes that bounced out of the drop box
  std::map<Outcome, int> outcomes;
};
/// In the failure table's order (planners as Table III orders them, then
/// clutter before separated).
std::vector<OutcomeStats> outcome_stats(const std::vector<ExperimentSummaryInput>& experiments);

/// A method's alpha under the cell's uncertainty (issue 39 item 6), on an
/// experiment or a whole table: in the nominal cell (every nominal run), and
/// in each drawn cell as the nominal value plus the draw's paired shift (the
/// mean over the scenes both have of the drawn run's alpha less the nominal
/// run's), so that the band shows the cell's variation rather than which
/// scenes the draws ran on. Over the draws: the median and the 5th and 95th
/// percentiles (linear interpolation between order statistics).
struct BandStats {
  std::string table;       ///< "I", "II", "III" or "extra"
  std::string experiment;  ///< "" for the table's pooled runs
  std::string label;
  std::string planner;
  double nominal = 0.0;    ///< fraction
  int nominal_runs = 0;
  int draws = 0;
  int band_runs = 0;       ///< paired runs over every draw
  double median = 0.0, low = 0.0, high = 0.0;  ///< fractions
  std::optional<double> paper;  ///< the paper's alpha (the table's: the mean of its rows), fraction
};
/// Every (experiment, planner) with band runs, by table (I, II, III, the
/// others), each table's pooled rows after its experiments.
std::vector<BandStats> band_stats(const std::vector<ExperimentSummaryInput>& experiments);
/// The p-quantile (p in [0, 1]) of `values` by linear interpolation between
/// order statistics (R's type 7); NaN for none.
double quantile(std::vector<double> values, double p);

}  // namespace binpick::trial
