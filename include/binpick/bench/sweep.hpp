// Sweeps: a list of runs (experiment x planner x repeat, grid points being
// experiments of their own), each the unit of work, each written to the
// sweep's folder as it ends; any set of finished runs, from one folder or
// the shards' folders, makes the same tables as a batch run in one piece.
//
//   DIR/sweep.json        the plan: every experiment as run, the command, the binary
//   DIR/runs/ID.json      one finished run (written to a temporary name, fsynced, renamed)
//   DIR/pictures/         the scene and the stages of each experiment's first run
//   DIR/tables.md ...     the report, once every run is there (binpick report)
//
// Run IDs: EXPERIMENT__PLANNER__rNNNN (the 0-based repeat).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "binpick/bench/experiment.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/trial/record.hpp"

namespace binpick::bench {

struct Sweep {
  std::string version;     ///< the binary that planned it
  std::string git_commit;
  std::string command;     ///< the command that planned it: the provenance of every table
  std::string catalog;     ///< the catalogue file or folder; empty: the built-in one
  std::string try_object;  ///< `objects try`: the object merged into the built-in catalogue; `objects grade`: "*", all of `catalog`
  std::vector<Experiment> experiments;  ///< tables.md, gap.md, sweep.md, the attempt logs, runs.csv
  std::vector<Experiment> isolation;    ///< objects.md and objects_attempts.csv
  std::vector<std::string> pool;        ///< the isolation objects the experiments draw
  /// Every run: the experiments', then the isolation's, in order.
  std::vector<RunJob> jobs() const;
  nlohmann::json to_json() const;
  /// What decides the results: the experiments, isolation, pool and
  /// catalogue (to_json() less the binary, commit and command, and the
  /// experiment files' paths).
  nlohmann::json configuration() const;
};
/// Throws io::InputError naming `where`.
Sweep sweep_from_json(const nlohmann::json& j, const std::string& where);

/// A run's name in a results folder: EXPERIMENT__PLANNER__r0003, and
/// __d0007 after it for the band's draw 7.
std::string run_id(const std::string& experiment, const std::string& planner, int repeat, int cell_draw = 0);
std::string run_id(const RunJob& job);
std::string run_id(const trial::RunRecord& run);

/// `--shard I/N`: one N-th of the runs, the same whatever the machine.
struct Shard {
  int index = 0;
  int count = 1;
  bool whole() const { return count == 1; }
};
/// The indices (in `jobs`) of the shard's runs, in the sweep's order. Whole
/// scenes (an experiment's repeat with all its methods, whose scene the
/// runner makes once) are dealt out round-robin in an order shuffled by a
/// hash of their names: every shard gets as many scenes as any other (to
/// one) and a mix of experiments and repeats. (Runs dealt one by one in the
/// sweep's order gave, for two methods in two shards, one shard every
/// oracle run.)
std::vector<std::size_t> shard_jobs(const std::vector<RunJob>& jobs, const Shard& shard);
/// "I/N" with 0 <= I < N <= 10000. Throws std::invalid_argument.
Shard parse_shard(const std::string& text);

/// Writes DIR/sweep.json and makes DIR/runs and DIR/pictures, dropping the
/// runs of an earlier sweep in DIR (its other files stay until replaced).
/// Throws io::InputError naming the path.
void start_sweep(const std::string& dir, const Sweep& sweep);
/// DIR/sweep.json. Throws io::InputError naming it.
Sweep open_sweep(const std::string& dir);
/// open_sweep, and DIR/runs and DIR/pictures made where missing, to go on
/// with it (what open_sweep alone, for reports, leaves untouched).
Sweep resume_sweep(const std::string& dir);
/// The finished runs in DIR/runs by ID; temporary files a kill left behind
/// are removed. Throws io::InputError naming a file that is not a record.
std::map<std::string, trial::RunRecord> finished_runs(const std::string& dir);
/// DIR/runs/ID.json, all or nothing.
void write_run(const std::string& dir, const trial::RunRecord& run);

/// The runs of `sweep` found in `dirs`, in the sweep's order, and the IDs of
/// those missing. Throws io::InputError where a folder holds another sweep
/// (another configuration or binary; the command may differ), or two folders hold
/// different records of one run. `mixed`: merge other sweeps' folders
/// anyway: the plan is then the union of their experiments (the first
/// folder's where two share a name) and the configuration names each.
struct Collected {
  std::vector<trial::RunRecord> runs;
  std::vector<std::string> missing;
  Sweep plan;                   ///< `sweep`, or with `mixed` the folders' union
  nlohmann::json configuration; ///< plan.configuration(), or with `mixed` every folder's: {"merged": [...]}
};
Collected collect_runs(const Sweep& sweep, const std::vector<std::string>& dirs, bool mixed = false);

/// The report of a sweep's finished runs (in the sweep's order): tables.md,
/// gap.md, attempts.csv, attempts.jsonl, runs.csv and experiments.json for
/// its experiments, sweep.md for every experiment and planner (grid points
/// included), objects.md and objects_attempts.csv for its isolation runs.
/// A function of the records and the plan alone: the same bytes however the
/// runs were split, interrupted and resumed.
/// `configuration`: what experiments.json holds and the files name by its
/// hash; null: sweep.configuration().
io::OutputSet report_files(const Sweep& sweep, const std::vector<trial::RunRecord>& runs,
                           const nlohmann::json& configuration = nullptr);

/// A sweep on a Slurm cluster: one array task a shard, each running
/// `binpick sweep --resume DIR --shard I/N` (its unfinished runs only, so a
/// requeued or resubmitted task goes on where it stopped), and a job that
/// runs `binpick report DIR` after them.
struct SlurmJob {
  std::string binpick;    ///< the executable, absolute
  std::string dir;        ///< the sweep's folder, absolute, on a file system every node sees
  int tasks = 4;          ///< array tasks (shards), [1, 10000]
  int cpus_per_task = 1;  ///< simulations at once in each task
  std::string partition;  ///< empty: the cluster's default
  std::string time_limit; ///< e.g. "02:00:00"; empty: the partition's
};
/// `s` in single quotes for a POSIX shell.
std::string shell_quote(const std::string& s);
/// DIR/slurm/array.sbatch: the job array.
std::string slurm_array_script(const SlurmJob& job);
/// DIR/slurm/report.sbatch: the report, to submit with --dependency=afterok:ARRAY.
std::string slurm_report_script(const SlurmJob& job);

/// The oracle's share of picks an object alone should reach (issue 10).
inline constexpr double kOracleTarget = 0.97;

}  // namespace binpick::bench
