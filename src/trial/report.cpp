#include "binpick/trial/report.hpp"

#include "binpick/trial/markdown_table.hpp"

#include "binpick/trial/method.hpp"
#include "binpick/trial/table_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <locale>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <openssl/evp.h>

namespace binpick::trial {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------- formatting

/// Fixed-point text that does not depend on the C or C++ global locale, so the
/// same numbers give the same bytes everywhere. Negative zero prints as zero.
std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.setf(std::ios::fixed, std::ios::floatfield);
  out.precision(decimals);
  out << v;
  std::string s = out.str();
  if (!s.empty() && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

/// RFC 4180 quoting for fields with separators, quotes or line breaks; a field
/// starting with '#' is quoted too so that no data line reads as a comment.
std::string csv_field(const std::string& s) {
  const bool quote = s.find_first_of(",\"\r\n") != std::string::npos || (!s.empty() && s[0] == '#');
  if (!quote) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_field(fields[i]);
  }
  line += '\n';
  return line;
}

/// Text for a single comment line: line breaks become spaces.
std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

/// Compact JSON; bytes that are not UTF-8 become U+FFFD instead of throwing.
std::string compact(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

std::string csv_provenance(const ReportProvenance& p) {
  std::string s = "# binpick " + one_line(p.version) + " commit " + one_line(p.git_commit) + " command " +
                  one_line(p.command) + "\n";
  s += "# configuration: " + configuration_id(p.configuration) + " (experiments.json)\n";
  return s;
}

json jnumber(double v) { return std::isfinite(v) ? json(v) : json(); }

// ---------------------------------------------------------------- attempt log

std::vector<std::string> attempt_header(bool with_timing) {
  std::vector<std::string> h = {"experiment", "planner", "repeat",     "scene_seed", "cell_draw", "attempt",
                                "seed",       "outcome", "reason",     "target",     "object",
                                "rank",       "score",
                                "grasp_x_m",  "grasp_y_m", "grasp_z_m", "yaw_rad",   "opening_m",
                                "knocked_out", "remaining", "moved_m", "trial", "push"};
  if (with_timing) {
    h.insert(h.end(), {"plan_ms", "render_ms", "attempt_ms"});
  }
  h.push_back("sim_time_s");
  return h;
}

const std::string& attempt_planner(const RunRecord& run, const AttemptRecord& a) {
  return a.planner.empty() ? run.planner : a.planner;
}

std::vector<std::string> attempt_fields(const RunRecord& run, const AttemptRecord& a, bool with_timing) {
  std::vector<std::string> f = {run.experiment,
                                attempt_planner(run, a),
                                std::to_string(run.repeat),
                                std::to_string(run.scene_seed),
                                std::to_string(run.cell_draw),
                                std::to_string(a.attempt),
                                std::to_string(a.seed),
                                to_string(a.outcome),
                                a.reason,
                                a.target,
                                a.object,
                                std::to_string(a.rank),
                                fixed(a.score, 4),
                                fixed(a.grasp_position_m.x(), 6),
                                fixed(a.grasp_position_m.y(), 6),
                                fixed(a.grasp_position_m.z(), 6),
                                fixed(a.grasp_yaw_rad, 6),
                                fixed(a.opening_m, 6),
                                std::to_string(a.knocked_out),
                                std::to_string(a.remaining),
                                std::isfinite(a.moved_m) ? fixed(a.moved_m, 4) : "",
                                run.limits.is_trial(a) ? "1" : "0",
                                a.push ? "1" : "0"};
  if (with_timing) {
    f.insert(f.end(), {fixed(a.plan_ms, 1), fixed(a.render_ms, 1), fixed(a.attempt_ms, 1)});
  }
  f.push_back(fixed(a.sim_time_s, 3));
  return f;
}

std::string attempt_rows(const std::vector<RunRecord>& runs, bool with_timing) {
  std::string s = csv_line(attempt_header(with_timing));
  for (const RunRecord& run : runs) {
    for (const AttemptRecord& a : run.attempts) s += csv_line(attempt_fields(run, a, with_timing));
  }
  return s;
}

// ---------------------------------------------------------------- Markdown

const char* const kDash = "—";

/// "9.8 ± 0.6"; the bare mean for one value; a dash for none.
std::string ci_text(const MeanCi& ci, int decimals, double scale = 1.0) {
  if (ci.n == 0) return kDash;
  if (ci.n == 1) return fixed(scale * ci.mean, decimals);
  return fixed(scale * ci.mean, decimals) + " ± " + fixed(scale * ci.half_width, decimals);
}

/// Planners in a fixed order (the known ones as `order` lists them), then any
/// others as they first appear.
std::vector<std::string> ordered_planners(const std::vector<std::string>& seen, const std::vector<std::string>& order) {
  std::vector<std::string> out;
  for (const auto& p : order) {
    if (std::find(seen.begin(), seen.end(), p) != seen.end()) out.push_back(p);
  }
  for (const auto& p : seen) {
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

/// The runs of one planner whose metrics count (runs that ended in a
/// simulation error are left out) and how many were left out.
struct PlannerRuns {
  std::vector<RunMetrics> metrics;
  std::vector<int> objects;
  int errors = 0;
  void add(const RunRecord& run) {
    if (run.end == RunEnd::kError) {
      ++errors;
      return;
    }
    metrics.push_back(trial::metrics(run));
    objects.push_back(run.objects);
  }
  template <typename F>
  MeanCi ci(F f) const {
    std::vector<double> v;
    v.reserve(metrics.size());
    for (const auto& m : metrics) v.push_back(f(m));
    return mean_ci95(v);
  }
  std::string count_text() const {
    std::string s = "n=" + std::to_string(metrics.size());
    if (errors > 0) s += ", " + std::to_string(errors) + " error" + (errors > 1 ? "s" : "") + " left out";
    return s;
  }
};

MeanCi alpha_of(const PlannerRuns& r) { return r.ci([](const RunMetrics& m) { return m.alpha; }); }
MeanCi beta_of(const PlannerRuns& r) { return r.ci([](const RunMetrics& m) { return m.beta; }); }

const std::vector<std::string> kTable12Order = {"gdi",
                                                "gdi_max",
                                                "gdi_share",
                                                "gdi_share_noise_free",
                                                "gdi_share_true_segmentation",
                                                "gdi_share_true_segmentation_noisy",
                                                "gdi_share_memory",
                                                "gdi_share_failure_cap",
                                                "gdi_share_rank1",
                                                "gdi_share_lv_opening",
                                                "gdi_share_oracle_execution",
                                                "gdi_plus",
                                                "oracle",
                                                "oracle_memory",
                                                "oracle_gdi_execution",
                                                "random",
                                                "centroid",
                                                "min_eigen_axis",
                                                "highest_point"};
const std::vector<std::string> kBaselines = {"random", "centroid", "min_eigen_axis", "highest_point"};
const std::vector<std::string> kTable3Order = {"random",
                                               "centroid",
                                               "min_eigen_axis",
                                               "highest_point",
                                               "gdi",
                                               "gdi_max",
                                               "gdi_share",
                                               "gdi_share_noise_free",
                                               "gdi_share_true_segmentation",
                                               "gdi_share_true_segmentation_noisy",
                                               "gdi_share_memory",
                                               "gdi_share_failure_cap",
                                               "gdi_share_rank1",
                                               "gdi_share_lv_opening",
                                               "gdi_share_oracle_execution",
                                               "gdi_plus",
                                               "oracle",
                                               "oracle_memory",
                                               "oracle_gdi_execution"};

bool is_gdi(const std::string& planner) { return planner.rfind("gdi", 0) == 0; }
/// A form of the paper's GDI (GDI+ is binpick's, not the paper's).
bool is_paper_gdi(const std::string& planner) { return is_gdi(planner) && planner != "gdi_plus"; }

/// Table I or II: the paper's row and binpick's rows for each experiment, then
/// the averages.
std::string paper_table(const std::vector<ExperimentSummaryInput>& experiments, const std::string& table,
                        const std::string& paper_text_average) {
  MdTable t({"Environment", "Source", "NoT", "OP", "MT", "alpha (%)", "beta (%)"},
            {false, false, true, true, true, true, true});
  std::vector<double> paper_alpha;
  std::vector<double> paper_beta;
  std::map<std::string, PlannerRuns> pooled;
  std::vector<std::string> pooled_planners;
  for (const auto& e : experiments) {
    if (e.table != table) continue;
    const std::string env = e.label.empty() ? e.name : e.label;
    if (e.paper) {
      const PaperRow& p = *e.paper;
      t.add({env, "paper", std::to_string(p.not_), std::to_string(p.op), std::to_string(p.mt),
             fixed(p.alpha_pct, 2), fixed(p.beta_pct, 2)});
      paper_alpha.push_back(p.alpha_pct);
      paper_beta.push_back(p.beta_pct);
    }
    std::vector<std::string> seen;
    std::map<std::string, PlannerRuns> by_planner;
    for (const auto& run : e.runs) {
      add_unique(seen, run.planner);
      by_planner[run.planner].add(run);
      add_unique(pooled_planners, run.planner);
      pooled[run.planner].add(run);
    }
    if (seen.empty()) {
      t.add({env, "binpick (no runs)", kDash, kDash, kDash, kDash, kDash});
      continue;
    }
    for (const auto& planner : ordered_planners(seen, kTable12Order)) {
      const PlannerRuns& r = by_planner[planner];
      std::string not_text = kDash;
      if (!r.objects.empty()) {
        const bool fixed_not = std::all_of(r.objects.begin(), r.objects.end(),
                                           [&](int n) { return n == r.objects.front(); });
        not_text = fixed_not ? std::to_string(r.objects.front())
                             : ci_text(r.ci([](const RunMetrics& m) { return m.not_; }), 1);
      }
      t.add({env, "binpick " + planner + " (" + r.count_text() + ")", not_text,
             ci_text(r.ci([](const RunMetrics& m) { return m.op; }), 1),
             ci_text(r.ci([](const RunMetrics& m) { return m.mt; }), 1), ci_text(alpha_of(r), 2, 100.0),
             ci_text(beta_of(r), 2, 100.0)});
    }
  }
  if (t.empty()) return "_No experiments for this table._\n";
  if (!paper_alpha.empty()) {
    t.add({"**average**", "paper (" + std::to_string(paper_alpha.size()) + (paper_alpha.size() == 1 ? " experiment)" : " experiments)"), "", "", "",
           fixed(mean_ci95(paper_alpha).mean, 2), fixed(mean_ci95(paper_beta).mean, 2)});
  }
  for (const auto& planner : ordered_planners(pooled_planners, kTable12Order)) {
    const PlannerRuns& r = pooled[planner];
    t.add({"**average**", "binpick " + planner + " (" + r.count_text() + ")", "", "", "",
           ci_text(alpha_of(r), 2, 100.0), ci_text(beta_of(r), 2, 100.0)});
  }
  std::string s = t.str();
  s += "\nbinpick: mean ± 95% confidence interval (Student t) over repeats; runs that ended in a simulation "
       "error are left out. The binpick average pools every run of the table. The paper average is the mean "
       "of the paper's rows above; the paper's text gives " +
       paper_text_average + ".\n";
  return s;
}

std::string paper_table3(const std::string& planner) {
  if (planner == "random") return "15% (random strategy)";
  if (planner == "centroid" || planner == "min_eigen_axis" || planner == "highest_point") {
    return "92% no clutter, 40% clutter (heuristic strategies)";
  }
  if (is_paper_gdi(planner)) return "95.5% no clutter, 88.18% clutter (proposed)";
  if (planner == "gdi_plus") return "— (beyond the paper)";
  return "";
}

/// Table III's rows: each planner's runs by arrangement, with the Table I/II
/// fallback of the GDI and oracle forms.
struct Table3Data {
  struct Row {
    PlannerRuns clutter, separated, both;
  };
  std::vector<std::string> planners;
  std::map<std::string, Row> rows;
  std::set<std::string> clutter_fallback, separated_fallback;
};

Table3Data table3_data(const std::vector<ExperimentSummaryInput>& experiments) {
  using Row = Table3Data::Row;
  Table3Data d;
  std::map<std::string, Row>& rows = d.rows;
  std::vector<std::string> seen;
  std::map<std::string, Row> fallback;  // Table I/II runs of the GDI forms and the oracle
  for (const auto& e : experiments) {
    const bool clutter = e.arrangement == "clutter";
    const bool separated = e.arrangement == "separated";
    for (const auto& run : e.runs) {
      if (e.table == "III") {
        add_unique(seen, run.planner);
        Row& row = rows[run.planner];
        if (clutter) row.clutter.add(run);
        if (separated) row.separated.add(run);
        row.both.add(run);
      } else if ((e.table == "I" || e.table == "II") && (is_gdi(run.planner) || run.planner.rfind("oracle", 0) == 0)) {
        add_unique(seen, run.planner);
        if (clutter) fallback[run.planner].clutter.add(run);
        if (separated) fallback[run.planner].separated.add(run);
      }
    }
  }
  // A GDI form (or an oracle form) without Table III runs of an arrangement takes
  // its Table I/II runs.
  const auto total = [](const PlannerRuns& r) { return r.metrics.size() + static_cast<std::size_t>(r.errors); };
  const auto merge = [](PlannerRuns& into, const PlannerRuns& from) {
    into.metrics.insert(into.metrics.end(), from.metrics.begin(), from.metrics.end());
    into.objects.insert(into.objects.end(), from.objects.begin(), from.objects.end());
    into.errors += from.errors;
  };
  for (const auto& [planner, f] : fallback) {
    Row& row = rows[planner];
    if (total(row.clutter) == 0 && total(f.clutter) > 0) {
      row.clutter = f.clutter;
      merge(row.both, f.clutter);
      d.clutter_fallback.insert(planner);
    }
    if (total(row.separated) == 0 && total(f.separated) > 0) {
      row.separated = f.separated;
      merge(row.both, f.separated);
      d.separated_fallback.insert(planner);
    }
  }

  d.planners = kBaselines;
  for (const auto& p : ordered_planners(seen, kTable3Order)) add_unique(d.planners, p);
  if (std::none_of(d.planners.begin(), d.planners.end(), is_gdi)) add_unique(d.planners, "gdi");
  return d;
}

std::string table3(const std::vector<ExperimentSummaryInput>& experiments) {
  Table3Data d = table3_data(experiments);
  MdTable t({"Planner", "alpha clutter (%)", "alpha separated (%)", "GSR (%)", "DR (%)", "runs", "Paper (Table III)"},
            {false, true, true, true, true, true, false});
  for (const auto& planner : d.planners) {
    const Table3Data::Row& r = d.rows[planner];
    std::string ac = ci_text(alpha_of(r.clutter), 2, 100.0);
    std::string as = ci_text(alpha_of(r.separated), 2, 100.0);
    if (d.clutter_fallback.count(planner)) ac += " †";
    if (d.separated_fallback.count(planner)) as += " †";
    std::string runs = std::to_string(r.both.metrics.size());
    if (r.both.errors > 0) runs += " (+" + std::to_string(r.both.errors) + " error)";
    t.add({planner, ac, as, ci_text(r.both.ci([](const RunMetrics& m) { return m.gsr; }), 2, 100.0),
           ci_text(r.both.ci([](const RunMetrics& m) { return m.dr; }), 2, 100.0), runs, paper_table3(planner)});
  }
  t.add({"learning (Pinto & Gupta)", kDash, kDash, kDash, kDash, "0", "86.3% (40K trials)"});
  std::string s = t.str();
  s += "\nalpha = OP/NoT per run of the Table III experiments of each arrangement, GSR = successes/attempts and "
       "DR = objects picked/spawned over both arrangements: mean ± 95% CI over runs, runs that ended in a "
       "simulation error left out. The paper compares alpha only. A GDI row (and the oracle's) uses its Table III "
       "runs, the same scenes as the other planners; an arrangement with no Table III runs of it falls back to "
       "its Table I/II runs of that arrangement, marked †. The paper's heuristic figure covers the three heuristics together; "
       "the learning strategy is not implemented in binpick.\n";
  return s;
}

/// The failure table's counts: (planner, arrangement) -> runs, attempts, count per outcome.
struct OutcomeCounts {
  int runs = 0;
  int attempts = 0;
  int not_trials = 0;      // plans with no executable grasp, not counted as trials
  int landed_outside = 0;  // successes that bounced out of the drop box
  std::map<Outcome, int> outcomes;
};
struct OutcomeData {
  std::map<std::pair<std::string, std::string>, OutcomeCounts> counts;
  std::vector<std::string> planners;      // in the table's order
  std::vector<std::string> arrangements;  // clutter, separated, then others
};

OutcomeData outcome_data(const std::vector<ExperimentSummaryInput>& experiments) {
  OutcomeData d;
  std::vector<std::string> planners_seen;
  std::vector<std::string> arrangements_seen;
  for (const auto& e : experiments) {
    add_unique(arrangements_seen, e.arrangement);
    for (const auto& run : e.runs) {
      add_unique(planners_seen, run.planner);
      OutcomeCounts& c = d.counts[{run.planner, e.arrangement}];
      ++c.runs;
      for (const auto& a : run.attempts) {
        ++c.attempts;
        if (!run.limits.is_trial(a)) ++c.not_trials;
        ++c.outcomes[a.outcome];
        if (a.success() && a.reason == kLandedOutside) ++c.landed_outside;
      }
    }
  }
  d.planners = ordered_planners(planners_seen, kTable3Order);
  d.arrangements = ordered_planners(arrangements_seen, {"clutter", "separated"});
  return d;
}

std::string failure_table(const std::vector<ExperimentSummaryInput>& experiments) {
  const OutcomeData d = outcome_data(experiments);
  const auto& counts = d.counts;
  if (counts.empty()) return "_No runs._\n";
  const std::vector<std::string>& arrangements = d.arrangements;
  std::vector<std::string> header = {"Planner", "Arrangement", "runs", "attempts", "(not trials)"};
  std::vector<bool> right = {false, false, true, true, true};
  const std::vector<Outcome> outcomes = all_outcomes();
  for (Outcome o : outcomes) {
    header.push_back(to_string(o));
    right.push_back(true);
    if (o == Outcome::kSuccess) {
      header.push_back("(landed outside)");
      right.push_back(true);
    }
  }
  MdTable t(header, right);
  for (const auto& planner : d.planners) {
    for (const auto& arrangement : arrangements) {
      const auto it = counts.find({planner, arrangement});
      if (it == counts.end()) continue;
      std::vector<std::string> row = {planner, arrangement.empty() ? kDash : arrangement,
                                      std::to_string(it->second.runs), std::to_string(it->second.attempts),
                                      std::to_string(it->second.not_trials)};
      for (Outcome o : outcomes) {
        const auto n = it->second.outcomes.find(o);
        row.push_back(std::to_string(n == it->second.outcomes.end() ? 0 : n->second));
        if (o == Outcome::kSuccess) row.push_back(std::to_string(it->second.landed_outside));
      }
      t.add(row);
    }
  }
  return t.str() +
         "\nAttempts of every experiment, by how they ended; \"(not trials)\": plans with no executable grasp "
         "(no grasp, or every grasp failing the checks before the arm moves), logged but not counted as trials; "
         "\"(landed outside)\": successes whose object, let go over the drop box, bounced out of it (out of play, "
         "picked).\n";
}

// How each planner's trials went, beyond alpha and beta: the first trial,
// GSR, failed trials that left the scene as it was, failed trials on the
// previous failed trial's object, and why runs ended.
std::string trials_table(const std::vector<ExperimentSummaryInput>& experiments) {
  MdTable t({"Experiment", "Planner", "runs", "first trial (%)", "GSR (%)", "rank 1 (%)", "rank 2+ (%)",
             "failed, moved nothing (%)", "failed again on the same object (%)", "cleared", "trial cap",
             "failure cap", "no executable grasp", "error"},
            {false, false, true, true, true, true, true, true, true, true, true, true, true, true});
  const auto pct = [](int n, int of) { return of > 0 ? fixed(100.0 * n / of, 0) + " (" + std::to_string(n) + "/" + std::to_string(of) + ")" : std::string(kDash); };
  for (const auto& e : experiments) {
    std::vector<std::string> seen;
    for (const auto& run : e.runs) add_unique(seen, run.planner);
    for (const auto& planner : ordered_planners(seen, kTable3Order)) {
      int runs = 0, first = 0, first_ok = 0, trials = 0, successes = 0, failed = 0, still = 0, still_of = 0, again = 0;
      int top = 0, top_ok = 0, lower = 0, lower_ok = 0;  // trials at rank 1, and at a lower rank
      std::map<RunEnd, int> ends;
      for (const auto& run : e.runs) {
        if (run.planner != planner) continue;
        ++runs;
        ++ends[run.end];
        bool seen_trial = false;
        const AttemptRecord* last_failed = nullptr;  // the previous trial, when it failed
        for (const auto& a : run.attempts) {
          if (!run.limits.is_trial(a)) continue;
          ++trials;
          successes += a.success();
          if (a.rank == 1) top += 1, top_ok += a.success();  // rank 0: a counted plan that executed nothing
          if (a.rank >= 2) lower += 1, lower_ok += a.success();
          if (!seen_trial) {
            ++first;
            first_ok += a.success();
            seen_trial = true;
          }
          if (!a.success()) {
            ++failed;
            if (std::isfinite(a.moved_m)) {
              ++still_of;
              still += a.moved_m < 0.005;
            }
            again += last_failed && !a.target.empty() && a.target == last_failed->target;
          }
          last_failed = a.success() ? nullptr : &a;
        }
      }
      t.add({e.name, planner, std::to_string(runs), pct(first_ok, first), pct(successes, trials), pct(top_ok, top),
             pct(lower_ok, lower), pct(still, still_of),
             pct(again, failed), std::to_string(ends[RunEnd::kCleared]), std::to_string(ends[RunEnd::kAttemptCap]),
             std::to_string(ends[RunEnd::kFailureCap]), std::to_string(ends[RunEnd::kNoExecutableGrasp]),
             std::to_string(ends[RunEnd::kError])});
    }
  }
  return t.str() +
         "\nPer experiment and planner, over its runs' trials: \"first trial\", the share of runs whose first "
         "trial succeeded; GSR, successes / trials; \"rank 1\" and \"rank 2+\", the successes of the trials that "
         "executed the planner's rank 1, and of those that executed a lower rank (rank 1 failed the checks before "
         "moving); \"moved nothing\", failed trials after which no object left "
         "in the task-space had moved more than 5 mm (its centre of mass: the scene as it was); \"again on the "
         "same object\", failed trials aimed at the object the previous trial, also failed, aimed at; then how "
         "the runs ended (the trial cap, the failures in a row, the plans in a row with nothing to execute, a "
         "simulation error).\n";
}

// Each experiment's scenes seen from above (the records' layout, once per
// repeat): how far apart the objects stood and how near the edges.
std::string scenes_table(const std::vector<ExperimentSummaryInput>& experiments) {
  MdTable t({"Experiment", "Arrangement", "scenes", "objects", "least gap (mm)", "median gap (mm)",
             "least from the edges (mm)"},
            {false, false, true, true, true, true, true});
  for (const auto& e : experiments) {
    std::map<int, const RunRecord*> scenes;  // repeat -> a run of it (every planner's scene is the same)
    for (const auto& run : e.runs)
      if (std::isfinite(run.layout.min_wall_m)) scenes.emplace(run.repeat, &run);
    if (scenes.empty()) continue;
    double least = std::numeric_limits<double>::infinity(), wall = least;
    std::vector<double> medians;
    int objects = 0;
    for (const auto& scene : scenes) {
      const RunRecord* run = scene.second;
      objects = std::max(objects, run->objects);
      wall = std::min(wall, run->layout.min_wall_m);
      if (std::isfinite(run->layout.min_gap_m)) {
        least = std::min(least, run->layout.min_gap_m);
        medians.push_back(run->layout.median_gap_m);
      }
    }
    std::string median = kDash;
    if (!medians.empty()) {
      std::sort(medians.begin(), medians.end());
      const std::size_t n = medians.size();
      median = fixed(1000.0 * (n % 2 ? medians[n / 2] : 0.5 * (medians[n / 2 - 1] + medians[n / 2])), 1);
    }
    t.add({e.name, e.arrangement.empty() ? kDash : e.arrangement, std::to_string(scenes.size()),
           std::to_string(objects), medians.empty() ? kDash : fixed(1000.0 * least, 1), median, fixed(1000.0 * wall, 1)});
  }
  return t.str() +
         "\nEach object's footprint is its meshes' convex hull on the floor as the scene settled; \"least gap\": the "
         "nearest two footprints of any scene (0: touching or overlapping); \"median gap\": the median over scenes of "
         "each scene's median distance from an object to its nearest neighbour; \"least from the edges\": the "
         "nearest any footprint came to the task-space's edges (the bin's walls).\n";
}

std::string code_span(std::string s) {
  std::replace(s.begin(), s.end(), '`', '\'');
  return "`" + one_line(s) + "`";
}

}  // namespace

std::string attempts_csv(const ReportProvenance& provenance, const std::vector<RunRecord>& runs) {
  return csv_provenance(provenance) + attempt_rows(runs, true);
}

std::string attempts_fingerprint(const std::vector<RunRecord>& runs) { return attempt_rows(runs, false); }

std::string attempts_jsonl(const ReportProvenance& provenance, const std::vector<RunRecord>& runs) {
  json head = {{"provenance",
                {{"version", provenance.version},
                 {"git_commit", provenance.git_commit},
                 {"command", provenance.command},
                 {"configuration", configuration_id(provenance.configuration)},
                 {"configuration_file", "experiments.json"}}}};
  std::string s = compact(head) + "\n";
  for (const RunRecord& run : runs) {
    for (const AttemptRecord& a : run.attempts) {
      json line = {{"experiment", run.experiment},
                   {"planner", attempt_planner(run, a)},
                   {"repeat", run.repeat},
                   {"scene_seed", run.scene_seed},
                   {"cell_draw", run.cell_draw},
                   {"attempt", a.attempt},
                   {"seed", a.seed},
                   {"outcome", to_string(a.outcome)},
                   {"reason", a.reason},
                   {"target", a.target},
                   {"object", a.object},
                   {"rank", a.rank},
                   {"score", jnumber(a.score)},
                   {"grasp_position_m",
                    json::array({jnumber(a.grasp_position_m.x()), jnumber(a.grasp_position_m.y()),
                                 jnumber(a.grasp_position_m.z())})},
                   {"grasp_yaw_rad", jnumber(a.grasp_yaw_rad)},
                   {"opening_m", jnumber(a.opening_m)},
                   {"knocked_out", a.knocked_out},
                   {"remaining", a.remaining},
                   {"moved_m", jnumber(a.moved_m)},
                   {"trial", run.limits.is_trial(a)},
                   {"push", a.push},
                   {"plan_ms", jnumber(a.plan_ms)},
                   {"render_ms", jnumber(a.render_ms)},
                   {"attempt_ms", jnumber(a.attempt_ms)},
                   {"sim_time_s", jnumber(a.sim_time_s)}};
      s += compact(line) + "\n";
    }
  }
  return s;
}

std::string runs_csv(const ReportProvenance& provenance, const std::vector<RunRecord>& runs) {
  std::string s = csv_provenance(provenance);
  s += csv_line({"experiment", "planner", "repeat", "scene_seed", "cell_draw", "objects", "NoT", "OP", "MT", "cleared",
                 "alpha", "beta", "attempts", "successes", "GSR", "DR", "end", "error", "wall_s"});
  for (const RunRecord& run : runs) {
    const RunMetrics m = metrics(run);
    s += csv_line({run.experiment, run.planner, std::to_string(run.repeat), std::to_string(run.scene_seed),
                   std::to_string(run.cell_draw), std::to_string(run.objects), std::to_string(m.not_), std::to_string(m.op), std::to_string(m.mt),
                   m.cleared ? "true" : "false", fixed(m.alpha, 6), fixed(m.beta, 6), std::to_string(m.attempts),
                   std::to_string(m.successes), fixed(m.gsr, 6), fixed(m.dr, 6), to_string(run.end), run.error,
                   fixed(run.wall_s, 3)});
  }
  return s;
}

std::string samples_csv(const ReportProvenance& provenance, const std::vector<RunRecord>& runs) {
  std::string s = csv_provenance(provenance);
  s += csv_line({"experiment", "planner", "repeat", "scene_seed", "object", "top_m", "pixels", "sampled", "kept",
                 "centre_invalid", "below_margin", "end_invalid", "ends_differ", "grasps"});
  for (const RunRecord& run : runs)
    for (const ObjectSamples& o : run.first_samples)
      s += csv_line({run.experiment, run.planner, std::to_string(run.repeat), std::to_string(run.scene_seed), o.object,
                     std::isfinite(o.top_m) ? fixed(o.top_m, 4) : "", std::to_string(o.pixels),
                     std::to_string(o.sampled), std::to_string(o.kept), std::to_string(o.centre_invalid),
                     std::to_string(o.below_margin), std::to_string(o.end_invalid), std::to_string(o.ends_differ),
                     std::to_string(o.grasps)});
  return s;
}

namespace {

/// A results page's title and the provenance lines under it.
std::string markdown_heading(const std::string& title, const ReportProvenance& provenance) {
  return title + "\n\n_binpick " + one_line(provenance.version) + ", commit " + one_line(provenance.git_commit) +
         "_  \n_command: " + code_span(provenance.command) + "_\n\n";
}

/// What each method named in the tables is.
std::string method_legend(const std::vector<ExperimentSummaryInput>& experiments) {
  std::vector<std::string> seen;
  for (const auto& e : experiments)
    for (const auto& run : e.runs) add_unique(seen, run.planner);
  if (seen.empty()) return "";
  std::string s = "\n## The methods\n\n";
  for (const auto& name : ordered_planners(seen, kTable3Order)) {
    const auto m = method_from_string(name);
    s += "- `" + name + "`: " + (m ? m->description : std::string("(not a built-in method)")) + "\n";
  }
  return s;
}

}  // namespace

namespace {

using PairedRuns = std::map<std::pair<std::string, int>, RunMetrics>;  // (experiment, repeat) -> metrics

/// The paired alpha difference a - b (pp, mean ± 95% CI, then `unit`) over
/// the runs both have, and their count.
std::string paired_alpha_text(const PairedRuns& a, const PairedRuns& b, const std::string& unit = "") {
  std::vector<double> d;
  for (const auto& [key, m] : a) {
    const auto p = b.find(key);
    if (p != b.end()) d.push_back(100 * (m.alpha - p->second.alpha));
  }
  return ci_text(mean_ci95(d), 1) + unit + " (n=" + std::to_string(d.size()) + ")";
}

/// GDI+ against the targets it was built for (issue 15; README: GDI+): in
/// clutter at least 10 pp above the better reading of the paper's GDI and
/// within 10 pp of the oracle, separated at least 95 %; and `failed`, how
/// its failed trials ended. "" when gdi_plus did not run.
std::string gdi_plus_targets(const std::string& table, const std::map<std::string, PairedRuns>& by,
                             const std::string& failed) {
  const auto plus = by.find("gdi_plus");
  if (plus == by.end()) return "";
  const auto mean_alpha = [](const PairedRuns& runs) {
    std::vector<double> v;
    for (const auto& [key, m] : runs) v.push_back(100 * m.alpha);
    return mean_ci95(v).mean;
  };
  std::string s = "\nGDI+ against its targets (README: GDI+; " +
                  std::string(table == "I" ? "clutter: at least 10 pp above the better reading of GDI, within 10 pp "
                                             "of the oracle"
                                           : "separated: at least 95 %") +
                  "), paired on the same scenes:\n\n";
  s += "- alpha " + fixed(mean_alpha(plus->second), 2) + " %\n";
  // The better reading of the paper's equation 2 on these runs.
  std::string best;
  for (const char* reading : {"gdi_share", "gdi_max"}) {
    const auto r = by.find(reading);
    if (r != by.end() && (best.empty() || mean_alpha(r->second) > mean_alpha(by.at(best)))) best = reading;
  }
  if (!best.empty()) s += "- change from `" + best + "` (the better reading of GDI): " +
                          paired_alpha_text(plus->second, by.at(best), " pp") + "\n";
  if (const auto o = by.find("oracle"); o != by.end())
    s += "- change from `oracle`: " + paired_alpha_text(plus->second, o->second, " pp") + "\n";
  if (!failed.empty()) s += "- its trials that failed, by how they ended (share of all its trials): " + failed + "\n";
  return s;
}

/// A paired combination of rows: per (experiment, repeat) that every row
/// has, the sum of coefficient x alpha [pp]; mean ± 95% CI over those runs.
MeanCi paired_sum(const std::map<std::string, PairedRuns>& by,
                  const std::vector<std::pair<double, std::string>>& terms) {
  std::vector<double> v;
  const PairedRuns& first = by.at(terms.front().second);
  for (const auto& [key, m] : first) {
    double sum = 0.0;
    bool all = true;
    for (const auto& [coefficient, method] : terms) {
      const auto it = by.at(method).find(key);
      if (it == by.at(method).end()) {
        all = false;
        break;
      }
      sum += coefficient * 100.0 * it->second.alpha;
    }
    if (all) v.push_back(sum);
  }
  return mean_ci95(v);
}

/// The gap from the oracle to gdi_share split into measured steps that add
/// up: execution and grasp choice from the 2 x 2 of the cross rows, each the
/// average of its two orders (so that neither depends on which came first),
/// and the grasp choice under GDI's execution split into stage 5, stages
/// 1-4 and the noise, the last two averaged over their orders. "" when a row
/// it needs did not run.
std::string both_orders_ledger(const std::map<std::string, PairedRuns>& by, double paper_alpha) {
  const std::string O = "oracle", Og = "oracle_gdi_execution", Go = "gdi_share_oracle_execution", G = "gdi_share";
  for (const std::string& m : {O, Og, Go, G})
    if (!by.count(m)) return "";
  const bool perception = by.count("gdi_share_true_segmentation") && by.count("gdi_share_true_segmentation_noisy") &&
                          by.count("gdi_share_noise_free");
  const std::string T = "gdi_share_true_segmentation", Tn = "gdi_share_true_segmentation_noisy",
                    N = "gdi_share_noise_free";
  // Every step over the runs all of its rows have: the steps below add up
  // exactly on the runs every row has.
  std::vector<std::string> rows = {O, Og, Go, G};
  if (perception) rows.insert(rows.end(), {T, Tn, N});
  std::map<std::string, PairedRuns> common;
  for (const auto& [key, m] : by.at(O)) {
    bool all = true;
    for (const std::string& r : rows) all = all && by.at(r).count(key);
    if (all)
      for (const std::string& r : rows) common[r][key] = by.at(r).at(key);
  }
  if (common.empty()) return "";
  const auto step = [&](const std::vector<std::pair<double, std::string>>& terms) {
    return ci_text(paired_sum(common, terms), 1);
  };
  const MeanCi oracle = paired_sum(common, {{1.0, O}});
  const MeanCi total = paired_sum(common, {{1.0, G}, {-1.0, O}});
  const MeanCi execution = paired_sum(common, {{0.5, Og}, {-0.5, O}, {0.5, G}, {-0.5, Go}});
  const MeanCi choice = paired_sum(common, {{0.5, Go}, {-0.5, O}, {0.5, G}, {-0.5, Og}});
  const MeanCi orders = paired_sum(common, {{1.0, G}, {-1.0, Go}, {-1.0, Og}, {1.0, O}});
  std::string s =
      "\n### The gap from the oracle to `gdi_share`, in steps measured in both orders\n\n"
      "Execution: how wide the fingers open and how deep the pads go (the oracle's: its planned width + 20 mm, the "
      "pads at the centre of mass's height; GDI's: the full stroke, the fingertips as deep as they are free up to "
      "the gripper's reach). Grasp choice: which grasp (where, which way), with the perception that found it. The "
      "cross rows execute each grasp the other's way; a step measured with either row as its start is averaged "
      "over the two, so the steps add up to the total whatever their order. Paired over the " +
      std::to_string(common.begin()->second.size()) +
      " runs that every row below has (mean ± 95% CI of the per-run sums).\n\n";
  MdTable t({"Step", "Rows", "alpha or change (pp)"}, {false, false, true});
  t.add({"the oracle on these runs", "`oracle`", ci_text(oracle, 1)});
  t.add({"execution, the oracle's -> GDI's (mean of the two orders)",
         "½ (`oracle_gdi_execution` − `oracle`) + ½ (`gdi_share` − `gdi_share_oracle_execution`)",
         ci_text(execution, 1)});
  t.add({"  with the oracle's grasp", "`oracle_gdi_execution` − `oracle`", step({{1.0, Og}, {-1.0, O}})});
  t.add({"  with GDI's grasp", "`gdi_share` − `gdi_share_oracle_execution`", step({{1.0, G}, {-1.0, Go}})});
  t.add({"grasp choice, the oracle's -> GDI's (mean of the two orders)",
         "½ (`gdi_share_oracle_execution` − `oracle`) + ½ (`gdi_share` − `oracle_gdi_execution`)",
         ci_text(choice, 1)});
  t.add({"  under the oracle's execution", "`gdi_share_oracle_execution` − `oracle`", step({{1.0, Go}, {-1.0, O}})});
  t.add({"  under GDI's execution", "`gdi_share` − `oracle_gdi_execution`", step({{1.0, G}, {-1.0, Og}})});
  if (perception) {
    t.add({"    of which stage 5 on the true segmentation, noise-free (one order: the oracle has no perception)",
           "`gdi_share_true_segmentation` − `oracle_gdi_execution`", step({{1.0, T}, {-1.0, Og}})});
    t.add({"    of which stages 1-4 instead of the true segmentation (mean over noise-free and noisy)",
           "½ (`gdi_share_noise_free` − `gdi_share_true_segmentation`) + ½ (`gdi_share` − "
           "`gdi_share_true_segmentation_noisy`)",
           step({{0.5, N}, {-0.5, T}, {0.5, G}, {-0.5, Tn}})});
    t.add({"    of which the Kinect V1's noise (mean over true and found segmentation)",
           "½ (`gdi_share_true_segmentation_noisy` − `gdi_share_true_segmentation`) + ½ (`gdi_share` − "
           "`gdi_share_noise_free`)",
           step({{0.5, Tn}, {-0.5, T}, {0.5, G}, {-0.5, N}})});
  }
  t.add({"total, the oracle -> `gdi_share` (= execution + grasp choice)", "`gdi_share` − `oracle`", ci_text(total, 1)});
  t.add({"the two orders differ by (the interaction)",
         "(`gdi_share` − `gdi_share_oracle_execution`) − (`oracle_gdi_execution` − `oracle`)", ci_text(orders, 1)});
  s += t.str();
  s += "\nWhat these runs measured: from the oracle's " + fixed(oracle.mean, 1) + " % to `gdi_share`'s " +
       fixed(oracle.mean + total.mean, 1) + " % (" + fixed(total.mean, 1) + " pp), the execution accounts for " +
       ci_text(execution, 1) + " pp and the grasp choice for " + ci_text(choice, 1) +
       " pp, each the mean of its two orders (the orders differ by " + ci_text(orders, 1) +
       " pp). The grasp choice is split further under GDI's execution only: stages 1-4 and the noise were not run "
       "with the oracle's execution, and the interaction is not assigned to any one of them.";
  if (std::isfinite(paper_alpha))
    s += " The paper's alpha (the mean of its rows, " + fixed(paper_alpha, 1) + " %) is " +
         fixed(std::abs(paper_alpha - oracle.mean), 1) + " pp " + (paper_alpha >= oracle.mean ? "above" : "below") +
         " this cell's oracle on these runs: a difference of means between two cells, not a measured step; what "
         "makes it up (the cell, its objects, the protocol as read) is not measured here.";
  s += "\n";
  return s;
}

}  // namespace

std::string gap_markdown(const ReportProvenance& provenance, const std::vector<ExperimentSummaryInput>& experiments) {
  struct Step {
    std::string method;  // "" for the paper's row
    std::string title;
    std::string changes;  // what differs from the step above (or from `base`)
    std::string base;     // the row the change is paired against; "": the last measured row above
  };
  const FailureMemory memory = method_from_string("gdi_share_memory")->memory;
  const std::string memory_rule = "for the next " + std::to_string(memory.trials) +
                                  " trials after a failure, grasps within " +
                                  std::to_string(static_cast<int>(std::lround(1000.0 * memory.radius_m))) +
                                  " mm of its palm point are tried after every other";
  const std::vector<Step> steps = {
      {"", "paper (the real cell)", "the paper's average over its rows", ""},
      {"oracle", "oracle, this cell", "the simulated cell and its objects: the true scene's best top-down grasp", ""},
      {"gdi_share_true_segmentation", "GDI's stage 5 on the true segmentation, noise-free depth",
       "the grasp is GDI's (share of positive deviations) on one cluster per visible object with its pixels' "
       "axis, not the true scene's best", ""},
      {"gdi_share_noise_free", "GDI, share of positive deviations, noise-free depth",
       "stages 1-4 (sampling, filtering, k-means, axes) find the clusters and axes instead of the true segmentation", ""},
      {"gdi_share", "GDI, share of positive deviations, Kinect V1 noise", "the Kinect V1's noise on the depth", ""},
      {"gdi_max", "GDI, eq. 2 as printed (max deviation), Kinect V1 noise",
       "equation 2 read as printed (the maximum) instead of as the text describes (the share)", ""},
      {"gdi_share_memory", "protocol: gdi_share with a failure memory", memory_rule + "; change from `gdi_share`",
       "gdi_share"},
      {"oracle_memory", "protocol: the oracle with a failure memory",
       "the same memory for the oracle; change from `oracle`", "oracle"},
      {"gdi_share_failure_cap", "protocol: gdi_share under the failure cap",
       "binpick's first protocol instead of the paper's: the top 5 ranked instead of every cluster, at most 2 n + 2 "
       "trials instead of 3 n (unless the experiment says), stopped after the experiment's failures in a row; change "
       "from `gdi_share`",
       "gdi_share"},
      {"gdi_share_rank1", "protocol: gdi_share executing rank 1 only",
       "a plan whose rank 1 fails the checks is not a trial (the next plan sees a fresh frame) instead of falling "
       "back to the next ranks; change from `gdi_share`",
       "gdi_share"},
      {"gdi_share_lv_opening", "execution: gdi_share opening to l_v",
       "the fingers open to l_v (the planned line in metres at the palm's depth) instead of the full stroke; change "
       "from `gdi_share`",
       "gdi_share"},
      {"gdi_plus", "beyond the paper: GDI+ (the metric gripper), Kinect V1 noise",
       "stage 5's index replaced by GDI+'s (the fingers' footprint, free depth, stroke, room and palm in metres; "
       "README: GDI+); change from `gdi_share`",
       "gdi_share"},
  };
  std::string s = markdown_heading("# binpick: the gap to the paper, step by step", provenance);
  s += "Each row changes one thing from the row above, on the same scenes and seeds (each repeat of an "
       "experiment is one scene, the same for every method). alpha and beta: mean ± 95% CI over the runs of "
       "the table's experiments. Trials succeeded: the successes over all the trials of those runs. Change: the paired difference from the last measured row above over the runs both have "
       "(same experiment and repeat), mean ± 95% CI; from the paper, the difference of the means. Runs that "
       "ended in a simulation error are left out.\n";
  for (const auto& [table, arrangement] :
       std::vector<std::pair<std::string, std::string>>{{"I", "clutter"}, {"II", "separated"}}) {
    // (planner) -> (experiment, repeat) -> metrics
    std::map<std::string, PairedRuns> by;
    // (planner) -> its trials and their successes: its grasps, its pushes.
    struct Tries {
      int grasps = 0, grasps_ok = 0, pushes = 0, pushes_ok = 0;
      std::map<std::string, int> failed;  // outcome -> trials that ended so
    };
    std::map<std::string, Tries> tries;
    std::vector<double> paper_alpha, paper_beta;
    for (const auto& e : experiments) {
      if (e.table != table) continue;
      if (e.paper) {
        paper_alpha.push_back(e.paper->alpha_pct);
        paper_beta.push_back(e.paper->beta_pct);
      }
      for (const auto& run : e.runs) {
        if (run.end == RunEnd::kError) continue;
        by[run.planner][{e.name, run.repeat}] = metrics(run);
        Tries& n = tries[run.planner];
        for (const AttemptRecord& a : run.attempts) {
          if (!run.limits.is_trial(a)) continue;
          (a.push ? n.pushes : n.grasps) += 1;
          (a.push ? n.pushes_ok : n.grasps_ok) += a.success() ? 1 : 0;
          if (!a.success()) ++n.failed[to_string(a.outcome)];
        }
      }
    }
    s += "\n## Table " + table + " (" + arrangement + ")\n\n";
    MdTable t({"Step", "What changes from the row above", "alpha (%)", "change (pp)", "beta (%)",
               "trials succeeded (%)", "runs"},
              {false, false, true, true, true, true, true});
    const PairedRuns* previous = nullptr;
    double previous_alpha = paper_alpha.empty() ? NAN : mean_ci95(paper_alpha).mean;
    bool previous_is_paper = true;
    for (const Step& step : steps) {
      if (step.method.empty() && step.title.rfind("paper", 0) == 0) {
        t.add({step.title, step.changes, paper_alpha.empty() ? kDash : fixed(mean_ci95(paper_alpha).mean, 2), kDash,
               paper_beta.empty() ? kDash : fixed(mean_ci95(paper_beta).mean, 2), kDash, kDash});
        continue;
      }
      const auto it = by.find(step.method);
      if (it == by.end()) {
        t.add({step.title + " (`" + step.method + "`)", step.changes + " (not in these experiments)", kDash, kDash,
               kDash, kDash, "0"});
        continue;
      }
      if (!step.base.empty()) {
        const auto b = by.find(step.base);
        previous = b == by.end() ? nullptr : &b->second;
        previous_is_paper = false;
      }
      std::vector<double> alpha, beta;
      for (const auto& [key, m] : it->second) {
        alpha.push_back(100 * m.alpha);
        beta.push_back(100 * m.beta);
      }
      const MeanCi a = mean_ci95(alpha);
      std::string change = kDash;
      if (previous_is_paper && std::isfinite(previous_alpha)) {
        change = fixed(a.mean - previous_alpha, 1);
      } else if (previous) {
        change = paired_alpha_text(it->second, *previous);
      }
      const Tries& n = tries.at(step.method);  // pooled over the runs: the share of all their trials that picked
      const int trials = n.grasps + n.pushes, successes = n.grasps_ok + n.pushes_ok;
      const std::string succeeded =
          trials == 0 ? kDash
                      : fixed(100.0 * successes / trials, 1) + " (" + std::to_string(successes) + " of " +
                            std::to_string(trials) + ")";
      t.add({step.title + " (`" + step.method + "`)", step.changes, ci_text(a, 2), change,
             ci_text(mean_ci95(beta), 2), succeeded, std::to_string(alpha.size())});
      previous = &it->second;
      previous_alpha = a.mean;
      previous_is_paper = false;
    }
    s += t.str();
    // The planners that push (the oracle): how their grasps and their pushes did.
    std::string pushes;
    for (const Step& step : steps) {
      const auto n = tries.find(step.method);
      if (n == tries.end() || n->second.pushes == 0) continue;
      const Tries& c = n->second;
      const auto share = [](int ok, int all) {
        return std::to_string(ok) + " of " + std::to_string(all) + " (" + fixed(all ? 100.0 * ok / all : 0.0, 1) + " %)";
      };
      pushes += "- `" + step.method + "`: " + share(c.grasps_ok + c.pushes_ok, c.grasps + c.pushes) +
                " of its trials succeeded: " + share(c.grasps_ok, c.grasps) + " of its grasps, " +
                share(c.pushes_ok, c.pushes) + " of its pushes.\n";
    }
    if (!pushes.empty())
      s += "\nGrasps and pushes: a push is the oracle's grasp of an object that no grasp reaches without a "
           "finger on a neighbour, offered after the free grasps (a finger may push it aside, as on a real cell). "
           "The oracle's target (90 %) is on its grasps: what they fail at, the cell fails at.\n\n" +
           pushes;
    // GDI+'s failed trials by outcome, the commonest first.
    std::string plus_failed;
    if (const auto n = tries.find("gdi_plus"); n != tries.end()) {
      const int trials = n->second.grasps + n->second.pushes;
      std::vector<std::pair<int, std::string>> failed;
      for (const auto& [outcome, count] : n->second.failed) failed.emplace_back(-count, outcome);
      std::sort(failed.begin(), failed.end());
      for (const auto& [minus_count, outcome] : failed)
        plus_failed += (plus_failed.empty() ? "" : ", ") + outcome + " " + fixed(-100.0 * minus_count / trials, 1) + " %";
    }
    s += gdi_plus_targets(table, by, plus_failed);
    s += both_orders_ledger(by, paper_alpha.empty() ? NAN : mean_ci95(paper_alpha).mean);
  }
  return s;
}

std::string isolation_markdown(const ReportProvenance& provenance, const std::vector<IsolationInput>& objects,
                               double target) {
  struct Tally {
    int attempts = 0, successes = 0;
    std::map<std::string, int> failures;
    // One pose, one try: a run picks its object or fails as its last
    // attempt did (plans with no executable grasp may come before it).
    void add(const RunRecord& run) {
      ++attempts;
      if (any_success(run)) ++successes;
      else if (run.end == RunEnd::kError || run.attempts.empty()) ++failures["error"];
      else ++failures[to_string(run.attempts.back().outcome)];
    }
    std::string text() const {
      if (attempts == 0) return kDash;
      return std::to_string(successes) + "/" + std::to_string(attempts);
    }
    std::string pct() const { return attempts == 0 ? kDash : fixed(100.0 * successes / attempts, 0); }
    std::string reasons() const {
      std::string r;
      for (const auto& [k, n] : failures) r += (r.empty() ? "" : ", ") + k + " " + std::to_string(n);
      return r.empty() ? kDash : r;
    }
  };
  // object -> (method, environment) -> tally; objects in first-seen order.
  std::vector<std::string> names, methods;
  std::map<std::string, bool> pool;
  std::map<std::string, std::map<std::pair<std::string, std::string>, Tally>> t;
  for (const auto& o : objects) {
    add_unique(names, o.object);
    pool[o.object] = pool[o.object] || o.in_pool;
    for (const auto& run : o.runs) {
      add_unique(methods, run.planner);
      t[o.object][{run.planner, o.environment}].add(run);
      t[o.object][{run.planner, "all"}].add(run);
    }
  }
  methods = ordered_planners(methods, {"oracle", "gdi", "gdi_max", "gdi_share"});
  std::vector<std::string> header = {"Object", "Pool"};
  std::vector<bool> right = {false, false};
  for (const auto& m : methods) {
    header.insert(header.end(), {m + " table", m + " bin", m + " (%)"});
    right.insert(right.end(), {true, true, true});
  }
  header.push_back("oracle failures");
  right.push_back(false);
  MdTable table(header, right);
  std::vector<std::string> below;
  int pool_count = 0;
  for (const auto& name : names) {
    std::vector<std::string> row = {name, pool[name] ? "yes" : ""};
    for (const auto& m : methods) {
      auto& by = t[name];
      row.insert(row.end(), {by[{m, "table"}].text(), by[{m, "bin"}].text(), by[{m, "all"}].pct()});
    }
    const Tally& oracle = t[name][{"oracle", "all"}];
    row.push_back(oracle.reasons());
    table.add(row);
    if (pool[name]) {
      ++pool_count;
      if (oracle.attempts > 0 && oracle.successes < target * oracle.attempts) below.push_back(name);
    }
  }
  std::string s = markdown_heading("# binpick: every object alone", provenance);
  s += "Each object alone on the table and alone in the bin, dropped in random orientations so that it rests "
       "in a random pose (one scene per pose, the same scenes for every method); one attempt per pose. "
       "Successes/attempts per environment, and the share over both. The oracle plans from the true scene "
       "(the cell's ceiling); the GDI forms from the Kinect's depth. Pool: drawn by the paper's experiments.\n\n";
  s += table.str();
  s += "\nPool objects the oracle picks in fewer than " + fixed(100.0 * target, 0) + " % of its attempts: ";
  if (below.empty()) s += "none";
  for (std::size_t i = 0; i < below.size(); ++i) s += (i ? ", " : "") + std::string("`") + below[i] + "`";
  s += " (" + std::to_string(below.size()) + " of " + std::to_string(pool_count) + ").\n";
  return s;
}

std::string experiments_markdown(const ReportProvenance& provenance,
                                 const std::vector<ExperimentSummaryInput>& experiments) {
  std::string s = markdown_heading("# binpick: every experiment and planner", provenance);
  s += "One row per experiment and planner (a grid point is an experiment of its own; its points run the "
       "same scenes, so rows of one experiment compare pairwise). Mean ± 95% CI over the runs; runs that "
       "ended in a simulation error are left out and counted.\n\n";
  MdTable t({"Experiment", "Environment", "Planner", "Runs", "NoT", "OP", "MT", "alpha (%)", "beta (%)", "GSR (%)"},
            {false, false, false, false, true, true, true, true, true, true});
  for (const auto& e : experiments) {
    const std::string env = e.label.empty() ? e.name : e.label;
    std::vector<std::string> seen;
    std::map<std::string, PlannerRuns> by_planner;
    for (const auto& run : e.runs) {
      add_unique(seen, run.planner);
      by_planner[run.planner].add(run);
    }
    if (seen.empty()) t.add({e.name, env, kDash, "no runs", kDash, kDash, kDash, kDash, kDash, kDash});
    for (const auto& planner : seen) {
      const PlannerRuns& r = by_planner[planner];
      t.add({e.name, env, planner, r.count_text(), ci_text(r.ci([](const RunMetrics& m) { return m.not_; }), 1),
             ci_text(r.ci([](const RunMetrics& m) { return m.op; }), 1),
             ci_text(r.ci([](const RunMetrics& m) { return m.mt; }), 1), ci_text(alpha_of(r), 2, 100.0),
             ci_text(beta_of(r), 2, 100.0), ci_text(r.ci([](const RunMetrics& m) { return m.gsr; }), 2, 100.0)});
    }
  }
  s += t.str();
  s += method_legend(experiments);
  return s;
}

namespace {

/// "## Where the sampled poses went": the first plans' sample census of
/// gdi_share in Tables I and II, pooled per arrangement and per object height
/// (standing bottles and cans against what lies low); "" without one.
std::string samples_table(const std::vector<ExperimentSummaryInput>& experiments) {
  constexpr double kTall = 0.08;  // [m]: a standing bottle or can, not a lying object
  struct Pool {
    int objects = 0, sampled = 0, kept = 0, centre_invalid = 0, below_margin = 0, end_invalid = 0, ends_differ = 0;
    int none_kept = 0, no_grasp = 0;
  };
  std::map<std::pair<std::string, bool>, Pool> pools;  // (arrangement, tall) -> counts
  for (const auto& e : experiments) {
    if (e.table != "I" && e.table != "II") continue;
    for (const RunRecord& run : e.runs) {
      if (run.planner != "gdi_share" || run.first_samples.empty()) continue;
      for (const ObjectSamples& o : run.first_samples) {
        Pool& p = pools[{e.arrangement, std::isfinite(o.top_m) && o.top_m >= kTall}];
        ++p.objects;
        p.sampled += o.sampled;
        p.kept += o.kept;
        p.centre_invalid += o.centre_invalid;
        p.below_margin += o.below_margin;
        p.end_invalid += o.end_invalid;
        p.ends_differ += o.ends_differ;
        p.none_kept += o.kept == 0;
        p.no_grasp += o.grasps == 0;
      }
    }
  }
  if (pools.empty()) return "";
  std::string s = "\n## Where the sampled poses went\n\n";
  s += "`gdi_share`'s first plan of every Table I and II run, per object the Kinect saw in the task-space (the "
       "simulation's true segmentation): the poses of stage 1 whose centre pixel shows the object, and what stage 2 "
       "made of them. Level 1: no depth at the centre, or the centre not 25 mm above the background; level 2: an "
       "end point off the image or without depth (a Kinect shadow or dropout), or the ends' depths more than the "
       "threshold apart. Standing: the object's top at its centre of mass at least 80 mm above the floor. "
       "Per run and object: `samples.csv`.\n\n";
  MdTable t({"Arrangement", "Height", "object-frames", "poses on them", "kept (%)", "L1 no depth (%)",
             "L1 below margin (%)", "L2 end without depth (%)", "L2 ends differ (%)", "no pose kept", "no ranked grasp"},
            {false, false, true, true, true, true, true, true, true, true, true});
  const auto pct = [](int n, int of) { return of ? fixed(100.0 * n / of, 1) : kDash; };
  for (const auto& [key, p] : pools) {
    t.add({key.first, key.second ? "standing (top >= 80 mm)" : "lower", std::to_string(p.objects),
           std::to_string(p.sampled), pct(p.kept, p.sampled), pct(p.centre_invalid, p.sampled),
           pct(p.below_margin, p.sampled), pct(p.end_invalid, p.sampled), pct(p.ends_differ, p.sampled),
           std::to_string(p.none_kept) + " (" + pct(p.none_kept, p.objects) + " %)",
           std::to_string(p.no_grasp) + " (" + pct(p.no_grasp, p.objects) + " %)"});
  }
  s += t.str();
  return s;
}

/// "## The cell's uncertainty": band_stats() as a table, "" without band runs.
std::string band_table(const std::vector<ExperimentSummaryInput>& experiments) {
  const std::vector<BandStats> bands = band_stats(experiments);
  if (bands.empty()) return "";
  std::string s = "\n## The cell's uncertainty\n\n";
  std::vector<std::string> declared;
  for (const auto& e : experiments)
    if (!e.band_runs.empty() && !e.band.empty()) add_unique(declared, e.band);
  s += "A real cell differs from this one in ways nobody measured. Each row's method ran again on the same scenes "
       "and seeds in cells drawn from a declared distribution (";
  for (std::size_t i = 0; i < declared.size(); ++i) s += (i ? "; " : "") + declared[i];
  s += "; draw k is the same cell in every experiment). A draw's alpha is the nominal alpha plus the mean over "
       "its scenes of the drawn run's alpha less the nominal run's; the band is the 5th to 95th percentile over "
       "the draws, beside their median and the point value of the nominal cell. The band holds the runs' own "
       "chance too (a drawn run differs from its nominal run in its noise and its physics), so it is wider than "
       "the cell's variation alone.\n\n";
  MdTable t({"Experiment", "Method", "alpha, nominal (%)", "median (%)", "5-95 % band (%)", "drawn cells",
             "paper (%)", "the paper's figure"},
            {false, false, true, true, true, true, true, false});
  for (const BandStats& b : bands) {
    std::string where = kDash;
    if (b.paper && b.draws > 0)
      where = *b.paper < b.low ? "below the band" : *b.paper > b.high ? "above the band" : "inside the band";
    const std::string name = b.experiment.empty() ? "**" + b.label + "**" : b.experiment;
    t.add({name, b.planner, fixed(100 * b.nominal, 1) + " (n=" + std::to_string(b.nominal_runs) + ")",
           fixed(100 * b.median, 1), fixed(100 * b.low, 1) + " – " + fixed(100 * b.high, 1),
           std::to_string(b.draws) + " draws, " + std::to_string(b.band_runs) + " runs",
           b.paper ? fixed(100 * *b.paper, 2) : kDash, where});
  }
  s += t.str();
  return s;
}

}  // namespace

std::string tables_markdown(const ReportProvenance& provenance, const std::vector<ExperimentSummaryInput>& experiments) {
  std::string s = markdown_heading("# binpick results: the tables of Pharswan et al.", provenance);
  s += "<!-- configuration: " + configuration_id(provenance.configuration) + " (experiments.json) -->\n\n";
  s += "## Table I — cluttered environment\n\n";
  s += paper_table(experiments, "I", "88.18% (alpha) and 88.292% (beta)");
  s += "\n## Table II — no clutter\n\n";
  s += paper_table(experiments, "II", "95.55% (alpha) and 95.83% (beta)");
  s += "\n## Table III — comparison of strategies\n\n";
  s += table3(experiments);
  s += band_table(experiments);
  s += samples_table(experiments);
  s += "\n## How the trials went\n\n";
  s += trials_table(experiments);
  s += "\n## The scenes\n\n";
  s += scenes_table(experiments);
  s += "\n## Failure reasons\n\n";
  s += failure_table(experiments);
  s += method_legend(experiments);
  return s;
}

// ---------------------------------------------------------------- the tables' numbers

std::vector<ExperimentStats> table_stats(const std::vector<ExperimentSummaryInput>& experiments,
                                         const std::string& table) {
  std::vector<ExperimentStats> out;
  for (const auto& e : experiments) {
    if (e.table != table) continue;
    ExperimentStats stats{e.name, e.label.empty() ? e.name : e.label, e.paper, {}};
    std::vector<std::string> seen;
    std::map<std::string, PlannerRuns> by_planner;
    for (const auto& run : e.runs) {
      add_unique(seen, run.planner);
      by_planner[run.planner].add(run);
    }
    for (const auto& planner : ordered_planners(seen, kTable12Order)) {
      const PlannerRuns& r = by_planner[planner];
      stats.planners.push_back({planner, alpha_of(r), beta_of(r), static_cast<int>(r.metrics.size()), r.errors});
    }
    out.push_back(std::move(stats));
  }
  return out;
}

std::vector<Table3Stats> table3_stats(const std::vector<ExperimentSummaryInput>& experiments) {
  Table3Data d = table3_data(experiments);
  std::vector<Table3Stats> out;
  for (const auto& planner : d.planners) {
    const Table3Data::Row& r = d.rows[planner];
    out.push_back({planner, alpha_of(r.clutter), alpha_of(r.separated),
                   r.both.ci([](const RunMetrics& m) { return m.gsr; }),
                   r.both.ci([](const RunMetrics& m) { return m.dr; }), d.clutter_fallback.count(planner) > 0,
                   d.separated_fallback.count(planner) > 0, static_cast<int>(r.both.metrics.size()), r.both.errors});
  }
  return out;
}

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

std::vector<BandStats> band_stats(const std::vector<ExperimentSummaryInput>& experiments) {
  std::vector<BandStats> out;
  for (const std::string table : {"I", "II", "III", "extra"}) {
    // (planner) -> pooled over the table: nominal alphas, and per draw the paired shifts.
    struct Pool {
      std::vector<double> nominal;
      std::map<int, std::vector<double>> shifts;
      std::vector<double> paper;
    };
    std::map<std::string, Pool> pooled;
    std::vector<std::string> order;
    for (const auto& e : experiments) {
      if (e.table != table || e.band_runs.empty()) continue;
      std::map<std::string, std::map<int, double>> nominal;  // planner -> repeat -> alpha
      for (const RunRecord& run : e.runs)
        if (run.end != RunEnd::kError) nominal[run.planner][run.repeat] = metrics(run).alpha;
      std::map<std::string, std::map<int, std::vector<double>>> shifts;  // planner -> draw -> per-scene shifts
      for (const RunRecord& run : e.band_runs) {
        if (run.end == RunEnd::kError) continue;
        const auto n = nominal.find(run.planner);
        if (n == nominal.end()) continue;
        const auto r = n->second.find(run.repeat);
        if (r == n->second.end()) continue;
        shifts[run.planner][run.cell_draw].push_back(metrics(run).alpha - r->second);
      }
      std::vector<std::string> seen;
      for (const auto& [planner, by_draw] : shifts) seen.push_back(planner);
      for (const std::string& planner : ordered_planners(seen, kTable12Order)) {
        add_unique(order, planner);
        BandStats b;
        b.table = table;
        b.experiment = e.name;
        b.label = e.label.empty() ? e.name : e.label;
        b.planner = planner;
        Pool& pool = pooled[planner];
        std::vector<double> alphas;
        for (const auto& [repeat, alpha] : nominal[planner]) alphas.push_back(alpha);
        pool.nominal.insert(pool.nominal.end(), alphas.begin(), alphas.end());
        b.nominal = mean_ci95(alphas).mean;
        b.nominal_runs = static_cast<int>(alphas.size());
        std::vector<double> values;
        for (const auto& [draw, d] : shifts[planner]) {
          values.push_back(b.nominal + mean_ci95(d).mean);
          b.band_runs += static_cast<int>(d.size());
          pool.shifts[draw].insert(pool.shifts[draw].end(), d.begin(), d.end());
        }
        b.draws = static_cast<int>(values.size());
        b.median = quantile(values, 0.5);
        b.low = quantile(values, 0.05);
        b.high = quantile(values, 0.95);
        if (e.paper) {
          b.paper = e.paper->alpha_pct / 100.0;
          pool.paper.push_back(*b.paper);
        }
        out.push_back(b);
      }
    }
    for (const std::string& planner : order) {
      const Pool& pool = pooled[planner];
      BandStats b;
      b.table = table;
      b.label = (table == "extra" ? std::string("the other experiments") : "Table " + table) + " (pooled)";
      b.planner = planner;
      b.nominal = mean_ci95(pool.nominal).mean;
      b.nominal_runs = static_cast<int>(pool.nominal.size());
      std::vector<double> values;
      for (const auto& [draw, d] : pool.shifts) {
        values.push_back(b.nominal + mean_ci95(d).mean);
        b.band_runs += static_cast<int>(d.size());
      }
      b.draws = static_cast<int>(values.size());
      b.median = quantile(values, 0.5);
      b.low = quantile(values, 0.05);
      b.high = quantile(values, 0.95);
      if (!pool.paper.empty()) b.paper = mean_ci95(pool.paper).mean;
      out.push_back(b);
    }
  }
  return out;
}

std::optional<PaperTable3> paper_table3_value(const std::string& planner) {
  // The same figures as paper_table3()'s text.
  if (planner == "random") return PaperTable3{0.15, 0.15};
  if (planner == "centroid" || planner == "min_eigen_axis" || planner == "highest_point") return PaperTable3{0.40, 0.92};
  if (is_paper_gdi(planner)) return PaperTable3{0.8818, 0.955};
  return std::nullopt;
}

std::vector<OutcomeStats> outcome_stats(const std::vector<ExperimentSummaryInput>& experiments) {
  const OutcomeData d = outcome_data(experiments);
  std::vector<OutcomeStats> out;
  for (const auto& planner : d.planners) {
    for (const auto& arrangement : d.arrangements) {
      const auto it = d.counts.find({planner, arrangement});
      if (it == d.counts.end()) continue;
      const OutcomeCounts& c = it->second;
      out.push_back({planner, arrangement, c.runs, c.attempts, c.not_trials, c.landed_outside, c.outcomes});
    }
  }
  return out;
}

std::string configuration_id(const json& configuration) {
  const std::string text = compact(configuration);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(text.data(), text.size(), digest, &size, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("configuration_id: OpenSSL's SHA-256 failed");
  static const char* hex = "0123456789abcdef";
  std::string id = "sha256:";
  for (unsigned int i = 0; i < size; ++i) {
    id += hex[digest[i] >> 4];
    id += hex[digest[i] & 15];
  }
  return id;
}

std::string experiments_json(const ReportProvenance& provenance, const std::string& tool) {
  const json info = {{"tool", tool},
                     {"version", provenance.version},
                     {"git_commit", provenance.git_commit},
                     {"command", provenance.command},
                     {"configuration_id", configuration_id(provenance.configuration)},
                     {"configuration", provenance.configuration}};
  return info.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace binpick::trial
