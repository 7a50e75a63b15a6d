// The results of trials as files: the per-attempt log (CSV and JSON lines),
// per-run metrics, and Markdown tables laid out like the paper's Tables I, II
// and III with the paper's numbers beside binpick's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "binpick/trial/record.hpp"

namespace binpick::trial {

/// The paper's row for an experiment (Tables I and II), when it has one.
struct PaperRow {
  int not_ = 0;
  int op = 0;
  int mt = 0;
  double alpha_pct = 0.0;  ///< as printed in the paper
  double beta_pct = 0.0;
};

/// What one experiment is, for the tables.
struct ExperimentSummaryInput {
  std::string name;         ///< e.g. "table1_1_clutter_red_11"
  std::string table;        ///< "I", "II" or "III"
  std::string label;        ///< the paper's environment column, e.g. "Clutter(Red)"
  std::string arrangement;  ///< "clutter" or "separated"
  std::optional<PaperRow> paper;
  std::vector<RunRecord> runs;  ///< every planner and repeat of the experiment, in the nominal cell
  /// The runs of its uncertainty band (RunRecord::cell_draw >= 1): the
  /// tables' band columns; every other table reads `runs` only.
  std::vector<RunRecord> band_runs;
  /// The band's declared distribution in words ("" without one).
  std::string band;
};

/// Header lines that every results file carries (as comments in CSV and
/// Markdown, as an object in JSON).
struct ReportProvenance {
  std::string version;
  std::string git_commit;
  std::string command;
  nlohmann::json configuration;  ///< the experiments as run, seeds included
};

/// The name the results files give the configuration, which only
/// experiments.json holds whole: "sha256:" and the SHA-256 of its compact
/// JSON (keys sorted, no spaces; bytes that are not UTF-8 as U+FFFD).
std::string configuration_id(const nlohmann::json& configuration);

/// experiments.json, the one file of a results folder with the
/// configuration: `tool`, version, commit, command, the configuration and
/// its configuration_id.
std::string experiments_json(const ReportProvenance& provenance, const std::string& tool);

/// attempts.csv: one line per attempt of every run, in run order.
/// Columns: experiment, planner, repeat, scene_seed, attempt, seed, outcome,
/// reason, target, object, rank, score, grasp x y z [m], yaw [rad], opening [m],
/// knocked_out, remaining, moved_m (empty where unknown), trial (1 or 0),
/// push (1 where the grasp was a push, Grasp::push),
/// plan_ms, render_ms, attempt_ms, sim_time_s.
/// Timing columns are wall times and differ between machines; everything
/// else is a function of the seeds.
std::string attempts_csv(const ReportProvenance& provenance, const std::vector<RunRecord>& runs);
/// attempts.jsonl: the same, one JSON object per line; the first line is the
/// provenance.
std::string attempts_jsonl(const ReportProvenance& provenance, const std::vector<RunRecord>& runs);
/// runs.csv: one line per run with its metrics and end.
std::string runs_csv(const ReportProvenance& provenance, const std::vector<RunRecord>& runs);
/// samples.csv: one line per run and object seen in its first frame: where
/// the first plan's sampled poses on it went (RunRecord::first_samples).
std::string samples_csv(const ReportProvenance& provenance, const std::vector<RunRecord>& runs);
/// tables.md: Table I (clutter), Table II (separated), Table III (planners in
/// clutter and separated), each binpick's mean and 95% CI over repeats beside
/// the paper's row, plus the failure reasons per planner.
std::string tables_markdown(const ReportProvenance& provenance, const std::vector<ExperimentSummaryInput>& experiments);

/// sweep.md: one row per experiment and planner, in the order given (grid
/// points and experiments outside the paper's tables included): runs, NoT,
/// OP, MT, alpha, beta and GSR, mean and 95% CI.
std::string experiments_markdown(const ReportProvenance& provenance,
                                 const std::vector<ExperimentSummaryInput>& experiments);

/// gap.md: for clutter (Table I) and separated (Table II), the paper's
/// average to binpick's GDI in measured steps on the same scenes and seeds:
/// the oracle (the cell's ceiling), GDI on noise-free depth, GDI on the
/// Kinect's depth under each reading of equation 2, each with its alpha and
/// beta (mean and 95% CI over runs) and the paired change from the step
/// above (over the runs both have on the same scene). Steps not yet measured
/// are listed as such.
std::string gap_markdown(const ReportProvenance& provenance, const std::vector<ExperimentSummaryInput>& experiments);

/// One object alone (the isolation table): its runs in one environment.
struct IsolationInput {
  std::string object;
  std::string environment;      ///< "table" or "bin"
  bool in_pool = false;         ///< one the paper's experiments draw
  std::vector<RunRecord> runs;  ///< every method and resting pose
};

/// objects.md: for each object, each method's successes over its attempts
/// alone on the table and in the bin (one attempt per resting pose), the
/// oracle's failure reasons, and which pool objects the oracle picks in
/// fewer than `target` (a fraction) of its attempts.
std::string isolation_markdown(const ReportProvenance& provenance, const std::vector<IsolationInput>& objects,
                               double target);

/// The attempt log without its wall-time columns, for byte comparisons
/// between runs (same seeds -> same text).
std::string attempts_fingerprint(const std::vector<RunRecord>& runs);

}  // namespace binpick::trial
