#include "binpick/bench/charts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "binpick/trial/table_stats.hpp"

namespace binpick::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kCiNote = "bars: binpick's mean over runs, whiskers its 95% CI (Student t); lines: the paper";

void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

double pct(double fraction) { return 100.0 * fraction; }
/// A CI half-width, NaN for a single run (no interval).
double half_pct(const trial::MeanCi& ci) { return ci.n > 1 ? 100.0 * ci.half_width : kNaN; }

/// Alpha or beta of Table I or II: a group per experiment, a bar per planner.
void add_table_chart(std::vector<NamedChart>& out, const std::vector<trial::ExperimentSummaryInput>& experiments,
                     const std::string& table, bool alpha) {
  const std::vector<trial::ExperimentStats> stats = trial::table_stats(experiments, table);
  if (stats.empty()) return;
  std::vector<std::string> planners;
  for (const auto& e : stats) {
    for (const auto& p : e.planners) add_unique(planners, p.planner);
  }
  plot::Chart c;
  const std::string measure = alpha ? "alpha" : "beta";
  c.title = "Table " + table + " (" + (table == "I" ? "clutter" : "separated") + "): " + measure + " per experiment";
  c.y_label = measure + (alpha ? " = OP/NoT [%]" : " = NoT/MT [%]");
  c.note = kCiNote;
  // Labels repeat (three Clutter(Wood) rows): numbered as the table's rows.
  for (std::size_t i = 0; i < stats.size(); ++i) c.groups.push_back(std::to_string(i + 1) + ": " + stats[i].label);
  for (const auto& planner : planners) {
    plot::Series s{planner, {}, {}};
    for (const auto& e : stats) {
      const auto it = std::find_if(e.planners.begin(), e.planners.end(),
                                   [&](const trial::PlannerStats& p) { return p.planner == planner; });
      const bool counted = it != e.planners.end() && it->runs > 0;
      const trial::MeanCi& ci = counted ? (alpha ? it->alpha : it->beta) : trial::MeanCi{};
      s.values.push_back(counted ? pct(ci.mean) : kNaN);
      s.ci_half.push_back(counted ? half_pct(ci) : kNaN);
    }
    c.bars.push_back(std::move(s));
  }
  plot::Series paper{"paper", {}, {}};
  bool any_paper = false;
  for (const auto& e : stats) {
    any_paper = any_paper || e.paper.has_value();
    paper.values.push_back(e.paper ? (alpha ? e.paper->alpha_pct : e.paper->beta_pct) : kNaN);
  }
  if (any_paper) c.references.push_back(std::move(paper));
  if (c.bars.empty() && c.references.empty()) return;
  out.push_back({"table" + std::string(table == "I" ? "1" : "2") + "_" + measure, std::move(c), 1100, false});
}

void add_table3_chart(std::vector<NamedChart>& out, const std::vector<trial::ExperimentSummaryInput>& experiments) {
  const std::vector<trial::Table3Stats> rows = trial::table3_stats(experiments);
  plot::Chart c;
  c.title = "Table III: alpha per planner on the same scenes († a GDI or oracle row from Tables I/II)";
  c.y_label = "alpha = OP/NoT [%]";
  c.note = kCiNote;
  plot::Series clutter{"clutter", {}, {}}, separated{"separated", {}, {}};
  plot::Series paper_clutter{"paper, clutter", {}, {}}, paper_separated{"paper, separated", {}, {}};
  bool any_run = false;
  for (const auto& r : rows) {
    std::string label = r.planner;
    if (r.clutter_fallback || r.separated_fallback) label += " †";
    c.groups.push_back(label);
    clutter.values.push_back(r.alpha_clutter.n > 0 ? pct(r.alpha_clutter.mean) : kNaN);
    clutter.ci_half.push_back(half_pct(r.alpha_clutter));
    separated.values.push_back(r.alpha_separated.n > 0 ? pct(r.alpha_separated.mean) : kNaN);
    separated.ci_half.push_back(half_pct(r.alpha_separated));
    any_run = any_run || r.alpha_clutter.n > 0 || r.alpha_separated.n > 0;
    const auto paper = trial::paper_table3_value(r.planner);
    paper_clutter.values.push_back(paper ? pct(paper->clutter) : kNaN);
    paper_separated.values.push_back(paper ? pct(paper->separated) : kNaN);
  }
  if (!any_run) return;
  c.bars = {std::move(clutter), std::move(separated)};
  c.references = {std::move(paper_clutter), std::move(paper_separated)};
  c.y_max = 100.0;
  out.push_back({"table3_alpha", std::move(c), 1100, false});
}

/// One chart per arrangement: a planner's bar holds its attempts' outcomes.
void add_outcome_charts(std::vector<NamedChart>& out, const std::vector<trial::ExperimentSummaryInput>& experiments) {
  const std::vector<trial::OutcomeStats> stats = trial::outcome_stats(experiments);
  std::vector<std::string> arrangements;
  for (const auto& s : stats) add_unique(arrangements, s.arrangement);
  for (const auto& arrangement : arrangements) {
    std::vector<const trial::OutcomeStats*> rows;
    for (const auto& s : stats) {
      if (s.arrangement == arrangement) rows.push_back(&s);
    }
    plot::Chart c;
    const std::string name = arrangement.empty() ? "other" : arrangement;
    c.title = "How the attempts ended, " + name;
    c.y_label = "share of attempts [%]";
    c.note = "every attempt of every experiment of this arrangement; the counts are tables.md's failure reasons";
    c.layout = plot::Layout::kStacked;
    c.y_max = 100.0;
    for (const auto* s : rows) c.groups.push_back(s->planner);
    for (trial::Outcome o : trial::all_outcomes()) {
      plot::Series series{trial::to_string(o), {}, {}};
      bool any = false;
      for (const auto* s : rows) {
        const auto it = s->outcomes.find(o);
        const int n = it == s->outcomes.end() ? 0 : it->second;
        any = any || n > 0;
        series.values.push_back(s->attempts > 0 ? 100.0 * n / s->attempts : 0.0);
      }
      if (any) c.bars.push_back(std::move(series));
    }
    if (c.bars.empty()) continue;
    out.push_back({"outcomes_" + name, std::move(c), 1100, false});
  }
}

void add_time_chart(std::vector<NamedChart>& out, const std::vector<trial::ExperimentSummaryInput>& experiments) {
  struct Sum {
    double render = 0, plan = 0, attempt = 0;
    int n = 0;
  };
  std::vector<std::string> planners;
  std::map<std::string, Sum> sums;
  for (const auto& e : experiments) {
    for (const auto& run : e.runs) {
      for (const auto& a : run.attempts) {
        const std::string& planner = a.planner.empty() ? run.planner : a.planner;
        add_unique(planners, planner);
        Sum& s = sums[planner];
        s.render += a.render_ms;
        s.plan += a.plan_ms;
        s.attempt += a.attempt_ms;
        ++s.n;
      }
    }
  }
  if (planners.empty()) return;
  plot::Chart c;
  c.title = "Wall time of an attempt, mean per planner";
  c.y_label = "ms per attempt";
  c.note = "wall times of this machine and run (they differ between runs); the rest: physics, IK, the referee";
  c.layout = plot::Layout::kStacked;
  plot::Series render{"render the depth frame", {}, {}}, plan{"plan()", {}, {}}, rest{"the rest", {}, {}};
  for (const auto& p : planners) {
    const Sum& s = sums[p];
    c.groups.push_back(p);
    render.values.push_back(s.render / s.n);
    plan.values.push_back(s.plan / s.n);
    rest.values.push_back(std::max(0.0, (s.attempt - s.render - s.plan) / s.n));
  }
  c.bars = {std::move(render), std::move(plan), std::move(rest)};
  out.push_back({"attempt_time", std::move(c), 1100, true});
}

void add_object_chart(std::vector<NamedChart>& out, const std::vector<trial::IsolationInput>& isolation) {
  std::vector<std::string> objects, methods;
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> counts;  // (object, method) -> successes, attempts
  for (const auto& in : isolation) {
    for (const auto& run : in.runs) {
      add_unique(objects, in.object);
      add_unique(methods, run.planner);
      auto& c = counts[{in.object, run.planner}];
      for (const auto& a : run.attempts) {
        c.first += a.success() ? 1 : 0;
        c.second += 1;
      }
    }
  }
  if (objects.empty()) return;
  plot::Chart c;
  c.title = "Each object alone: share of its attempts that picked it (one attempt per resting pose)";
  c.y_label = "successes / attempts [%]";
  c.note = "table and bin pooled; per environment in objects.md";
  c.groups = objects;
  c.y_max = 100.0;
  for (const auto& m : methods) {
    plot::Series s{m, {}, {}};
    for (const auto& o : objects) {
      const auto it = counts.find({o, m});
      s.values.push_back(it == counts.end() || it->second.second == 0 ? kNaN
                                                                       : 100.0 * it->second.first / it->second.second);
    }
    c.bars.push_back(std::move(s));
  }
  out.push_back({"objects", std::move(c), std::max(1100, 40 * static_cast<int>(objects.size())), false});
}

/// The cell's uncertainty, one chart per method with band runs: for each
/// experiment and table, the nominal cell's alpha and the draws' median as
/// bars, the band's 5th and 95th percentiles and the paper's alpha as ticks.
void add_band_charts(std::vector<NamedChart>& out, const std::vector<trial::ExperimentSummaryInput>& experiments) {
  const std::vector<trial::BandStats> bands = trial::band_stats(experiments);
  std::vector<std::string> planners;
  for (const auto& b : bands) add_unique(planners, b.planner);
  for (const auto& planner : planners) {
    plot::Chart c;
    c.title = "The cell's uncertainty: " + planner + "'s alpha in the nominal cell and over the drawn cells";
    c.y_label = "alpha = OP/NoT [%]";
    c.note = "bars: the nominal cell, the draws' median; ticks: the band (5th, 95th percentile of the draws), the paper";
    c.y_max = 100.0;
    plot::Series nominal{"nominal cell", {}, {}}, median{"median of the draws", {}, {}};
    plot::Series low{"band, 5 %", {}, {}}, high{"band, 95 %", {}, {}}, paper{"paper", {}, {}};
    for (const auto& b : bands) {
      if (b.planner != planner) continue;
      c.groups.push_back(b.experiment.empty() ? b.label : b.experiment);
      nominal.values.push_back(pct(b.nominal));
      median.values.push_back(b.draws > 0 ? pct(b.median) : kNaN);
      low.values.push_back(b.draws > 0 ? pct(b.low) : kNaN);
      high.values.push_back(b.draws > 0 ? pct(b.high) : kNaN);
      paper.values.push_back(b.paper ? pct(*b.paper) : kNaN);
    }
    c.bars = {std::move(nominal), std::move(median)};
    c.references = {std::move(low), std::move(high), std::move(paper)};
    out.push_back({"band_" + planner, std::move(c), 1100, false});
  }
}

}  // namespace

std::vector<NamedChart> result_charts(const std::vector<trial::ExperimentSummaryInput>& experiments,
                                      const std::vector<trial::IsolationInput>& isolation) {
  std::vector<NamedChart> out;
  for (const char* table : {"I", "II"}) {
    add_table_chart(out, experiments, table, true);
    add_table_chart(out, experiments, table, false);
  }
  add_table3_chart(out, experiments);
  add_band_charts(out, experiments);
  add_outcome_charts(out, experiments);
  add_time_chart(out, experiments);
  add_object_chart(out, isolation);
  return out;
}

}  // namespace binpick::bench
