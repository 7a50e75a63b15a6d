// Experiments: one YAML file each under scenes/experiments/, run as
// clear-the-bin runs in the simulated cell, on every core. binpick::bench
// composes the trial loop (binpick::trial, which knows no simulator) with
// the simulated cell (binpick::sim).
//
//   name: table1_1_clutter_red_11        # [a-z0-9_]+, the file's stem
//   title: "Table I row 1: clutter in the red bin, 11 objects"
//   table: I                             # I | II | III | extra
//   label: Clutter(Red)                  # the paper's "Environment" column
//   environment: bin                     # bin | table
//   arrangement: clutter                 # clutter | separated
//   separation: strict                   # separated: strict (the gaps below, or a scene error) | crowded
//   min_gap_m: 0.032                     # separated: footprints this far apart (default 0.032: a finger and 2 cm)
//   wall_gap_m: 0.032                    # separated: footprints this far inside the walls (default 0.032)
//   objects: 11                          # [1, 60]
//   planners: [gdi]                      # methods (trial/method.hpp): random centroid min_eigen_axis
//                                        # highest_point gdi gdi_plus gdi_max gdi_share gdi_share_noise_free
//                                        # gdi_share_true_segmentation gdi_share_memory
//                                        # gdi_share_failure_cap oracle oracle_memory
//   repeats: 5                           # [1, 1000]; each repeat is a new scene, the same for every planner
//   seed: 101                            # scene r uses derive(seed, r)
//   paper: {not: 11, op: 10, mt: 12, alpha: 90.90, beta: 91.67}   # optional: the paper's row
//   k: {min: 6, max: 12}                 # or {per_object: true}
//   pool: {max_middle_dimension_m: 0.08, min_smallest_dimension_m: 0.025, names: [...]}
//   limits: {protocol: paper, max_attempts: 0, max_consecutive_failures: 5}   # or protocol: failure_cap
//   attempt: {grip_force_n: 60, ...}     # AttemptConfig fields
//   plan: {...}                          # a planner configuration, as `binpick plan --config`
//   drop_spread: 1.0                     # clutter: drop points within this fraction of the room, (0, 1]
//   keep_first: false                    # always draw pool.names[0]
//   band: {draws: 10, repeats: 5, planners: [gdi_share],   # the cell's uncertainty band (Band)
//          friction: 0.3, mass: 0.2, noise: 0.3, camera_m: 0.003, camera_deg: 1.0}
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "binpick/core/planner.hpp"
#include "binpick/objects/catalog.hpp"
#include "binpick/sim/trial_cell.hpp"
#include "binpick/trial/method.hpp"
#include "binpick/trial/progress.hpp"
#include "binpick/trial/report.hpp"
#include "binpick/trial/run.hpp"

namespace binpick::bench {

/// The cell's uncertainty band (issue 39 item 6): `planners` run again on
/// the first `repeats` scenes in each of `draws` cells drawn from `cell`'s
/// declared distribution (sim::CellUncertainty; draw k is the same cell in
/// every experiment). The nominal runs are the experiment's own.
struct Band {
  int draws = 0;                        ///< [0, 1000]; 0: no band
  int repeats = 0;                      ///< scenes per draw, the experiment's first, [0, 1000]; 0 (or more than it runs): all
  std::vector<trial::Method> planners;  ///< each one of the experiment's planners
  sim::CellUncertainty cell;            ///< the distribution (its draw unused)
  bool on() const { return draws > 0; }
  /// The distribution in words, for the tables.
  std::string text() const;
};

struct Experiment {
  std::string name;
  std::string title;
  std::string table = "extra";
  std::string label;
  sim::SceneGenConfig scene;
  std::vector<trial::Method> planners{trial::method_for(PlannerKind::kGdi)};
  int repeats = 1;
  std::uint64_t seed = 0;
  std::optional<trial::PaperRow> paper;
  PlanConfig plan;
  trial::KPolicy k;
  trial::AttemptConfig attempt;
  trial::RunLimits limits;
  sim::SleepConfig sleep;  ///< objects at rest leave the physics until touched
  Band band;               ///< the cell's uncertainty band (none by default)
  std::string source;  ///< the file it came from
  /// The grid point it is, when a sweep's grid made it: (key, value) pairs
  /// as given to --grid, already applied to the fields above.
  std::vector<std::pair<std::string, std::string>> grid;
  void validate() const;
  nlohmann::json to_json() const;
};

/// `e` with only `planners` (a command line's --planner): its band keeps
/// those of its planners that remain, and is off when none does.
Experiment with_planners(Experiment e, const std::vector<trial::Method>& planners);

/// Reads an experiment file. Throws io::InputError naming the file and the
/// key for malformed YAML, unknown keys, wrong types and bad values.
Experiment read_experiment(const std::string& path);
/// An experiment from its to_json() (a sweep's copy, DIR/sweep.json): the
/// same experiment, field for field. Throws io::InputError naming `where`.
Experiment experiment_from_json(const nlohmann::json& j, const std::string& where);

/// One axis of a sweep's grid: a key of the experiment file, dotted for
/// nested keys (`plan.gdi.score`, `k.max`), and the values it takes (YAML
/// scalars or flow lists: `planners=[gdi],[oracle]`).
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};
/// "KEY=V1,V2,...": commas inside brackets belong to the value. Throws
/// std::invalid_argument naming the text.
GridAxis parse_grid_axis(const std::string& text);
/// The experiment file once for each point of the axes' cross product (the
/// file itself when `axes` is empty), each value set in the file's YAML and
/// read as the file would be. A point is named NAME__KEY_VALUE__... (the
/// key's dots and the value's other characters as '_'), its title and label
/// end in the point, its table is "extra" (the paper's tables keep their own
/// rows), and it keeps the file's seed: every point runs the same scenes, so
/// that points compare pairwise. Throws io::InputError naming the file and
/// the key.
std::vector<Experiment> expand_grid(const std::string& path, const std::vector<GridAxis>& axes);

/// The built-in experiments: <data dir>/scenes/experiments/*.yaml, by name.
std::vector<std::string> experiment_names();
/// The file of a built-in experiment, or `name_or_path` when it is a path.
std::string experiment_path(const std::string& name_or_path);
/// The quick form for CI: one repeat, at most `objects` objects, at most 12
/// attempts, a band of at most 2 draws on one scene.
Experiment quick(Experiment e, int objects = 3);

/// One run to do: an experiment, a method, a repeat.
struct RunJob {
  std::shared_ptr<const Experiment> experiment;  ///< shared by the experiment's jobs
  trial::Method planner = trial::method_for(PlannerKind::kGdi);
  int repeat = 0;
  std::uint64_t scene_seed = 0;  ///< the same for every planner of a repeat
  std::uint64_t run_seed = 0;
  int cell_draw = 0;             ///< 0: the nominal cell; k: the band's draw k (Band)
};
std::vector<RunJob> make_jobs(const std::vector<Experiment>& experiments);
/// The scene seed of repeat `repeat` of an experiment (every planner's).
std::uint64_t scene_seed(const Experiment& e, int repeat);
/// The loop's configuration of `method` on experiment `e` in the scene of
/// `scene_seed`, seeded with the method's own stream: what run_jobs runs,
/// and what binpick-driver runs on a real cell.
trial::RunConfig run_config(const Experiment& e, const trial::Method& method, std::uint64_t scene_seed);

struct RunnerOptions {
  int threads = 1;                 ///< simulations at once, one per thread; 0: every core
  trial::Progress* progress = nullptr;    ///< advanced once per attempt
  /// Called (from the job's thread) with the first attempt's frame and plan
  /// of repeat 0 of each experiment and planner in the nominal cell (not the
  /// band's): the stage pictures.
  std::function<void(const RunJob&, const trial::DepthFrame&, const PlanResult&)> on_first_plan;
  /// Called from the job's thread once the scene is made, before the first
  /// attempt (e.g. to attach a video recorder).
  std::function<void(const RunJob&, sim::TrialCell&)> on_cell;
  /// Called from the job's thread with each run's record as it ends (e.g.
  /// to write it to disk); an exception thrown here ends run_jobs.
  std::function<void(const RunJob&, const trial::RunRecord&)> on_record;
};

/// Runs every job; the records come back in job order whatever the thread
/// count, and equal a single-threaded run's (timings aside). A scene that
/// cannot be made, or a simulation failure, ends that run with RunEnd::kError
/// and its message; the other runs go on.
std::vector<trial::RunRecord> run_jobs(const std::vector<RunJob>& jobs, const objects::Catalog& catalog,
                                const RunnerOptions& options);

/// The attempts expected for progress: objects + 1 per run.
int expected_attempts(const std::vector<RunJob>& jobs);

}  // namespace binpick::bench
