// What one grasp attempt and one clear-the-bin run leave behind: the records
// the metrics, the logs and the tables are computed from. Plain data, no
// simulator: a real-hardware run writes the same records.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace binpick::trial {

/// How an attempt ended. Every failure has its own reason.
enum class Outcome {
  kSuccess,          ///< carried out of the task-space and let go over the drop box
  kNoGrasp,          ///< the planner found no grasp
  kUnreachable,      ///< no inverse-kinematics solution for a waypoint, or the arm at the grasp would be in the cell
  kWallCollision,    ///< the gripper's footprint at the grasp would hit the bin walls (checked before moving)
  kCollision,        ///< the gripper hit the bin, the table or a pile it could not enter on the way down
  kClosedOnNothing,  ///< the fingers closed without an object between them
  kSlipped,          ///< an object was held after closing but lost while lifting or carrying
  kDroppedOutside,   ///< let go over the drop box but it fell back into the task-space or stayed in the fingers
  kError,            ///< the simulation failed (NaN, contact overflow, warning): the run stops
};
/// "success", "no_grasp", "unreachable", "wall_collision", "collision",
/// "closed_on_nothing", "slipped", "dropped_outside", "error".
const char* to_string(Outcome outcome);
/// The reason of a success whose object landed outside the drop box (out of
/// play, on the ground): counted apart in the tables.
inline constexpr const char* kLandedOutside = "landed outside the drop box";
std::optional<Outcome> outcome_from_string(const std::string& name);
/// Every outcome in declaration order.
std::vector<Outcome> all_outcomes();

/// One attempt, as logged.
struct AttemptRecord {
  int attempt = 0;          ///< 1-based within its run
  std::uint64_t seed = 0;   ///< the planner's seed for this attempt
  std::string planner;      ///< "gdi", "random", ...
  Outcome outcome = Outcome::kNoGrasp;
  std::string reason;       ///< readable detail (the planner's reason, the IK waypoint, ...)
  std::string object;       ///< the object picked or last held; empty when none
  std::string target;       ///< the object the grasp aimed at (nearest the grasp point); empty when none
  int rank = 0;             ///< rank of the grasp tried (the best one that passed the checks); 0 when none
  bool push = false;        ///< the grasp tried was a push (Grasp::push: a finger meets a neighbour by design)
  double score = 0.0;       ///< the chosen grasp's planner score
  Eigen::Vector3d grasp_position_m = Eigen::Vector3d::Zero();  ///< palm point, world
  double grasp_yaw_rad = 0.0;     ///< closing direction about world z
  double opening_m = 0.0;         ///< planned opening
  int knocked_out = 0;            ///< other objects that left the task-space during the attempt
  int remaining = 0;              ///< objects in the task-space after the attempt
  /// The farthest an object in the task-space before and after the attempt
  /// moved during it (its centre of mass) [m]: near 0 after a failure, the
  /// attempt left the scene as it was. NaN where the referee cannot see it.
  double moved_m = std::numeric_limits<double>::quiet_NaN();
  double plan_ms = 0.0;           ///< wall time of plan()
  double render_ms = 0.0;         ///< wall time of the depth frame
  double attempt_ms = 0.0;        ///< wall time of the whole attempt
  double sim_time_s = 0.0;        ///< simulated time of the attempt
  /// Whether the arm moved to execute a grasp. A plan with no executable
  /// grasp (no grasp, every grasp failing the checks before moving) moves
  /// nothing: it is logged but, unless RunLimits says otherwise, not a trial.
  bool executed = true;
  bool success() const { return outcome == Outcome::kSuccess; }
};

/// The clear-the-bin protocol. kPaper (Pharswan et al.): the robot grasps
/// until the task-space is empty, the planner ranking every cluster (the
/// best one that passes the checks before moving is tried), up to 3 x the
/// objects spawned. kFailureCap (binpick's first protocol): the top 5
/// ranked, up to 2 x the objects + 2, and also stopped after
/// max_consecutive_failures failed trials in a row.
enum class Protocol { kPaper, kFailureCap };
/// "paper", "failure_cap".
const char* to_string(Protocol protocol);
std::optional<Protocol> protocol_from_string(const std::string& name);

/// When a run stops.
struct RunLimits {
  Protocol protocol = Protocol::kPaper;
  int max_attempts = 0;              ///< trials; 0: the protocol's cap (3 n, or 2 n + 2); else [1, 1000]
  /// Plans in a row with no executable grasp that end a run, and (the
  /// failure-cap protocol) failed trials in a row that end it; [1, 1000].
  int max_consecutive_failures = 5;
  /// Count a plan with no executable grasp as a (failed) trial, as binpick
  /// did before 0.2 (README: What a plan with no executable grasp counts as).
  bool count_unexecuted = false;
  /// Whether `a` is one of the run's trials.
  bool is_trial(const AttemptRecord& a) const { return a.executed || count_unexecuted; }
  /// The cap for a run of `objects`: max_attempts, or when 0 the
  /// protocol's: 3 n (paper), 2 n + 2 (failure cap).
  int attempt_cap(int objects) const;
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// Why a run stopped.
enum class RunEnd { kCleared, kAttemptCap, kFailureCap, kNoExecutableGrasp, kError };
const char* to_string(RunEnd end);

/// How a run's scene was laid out, seen from above (each object's footprint:
/// its meshes' convex hull on the floor), where the cell can measure it
/// (the simulation; NaN on a real cell, and with fewer than two objects).
struct SceneLayout {
  double min_gap_m = std::numeric_limits<double>::quiet_NaN();     ///< least gap between two footprints (0: overlapping)
  double median_gap_m = std::numeric_limits<double>::quiet_NaN();  ///< median over objects of the gap to the nearest other
  double min_wall_m = std::numeric_limits<double>::quiet_NaN();    ///< least distance of a footprint from the task-space's edges
};

/// Where the sampled poses of a run's first plan went, for one object the
/// camera saw (issue 39 item 5), where the cell knows which pixel is which
/// object (the simulation). A pose is on the object its centre pixel shows.
struct ObjectSamples {
  std::string object;
  double top_m = std::numeric_limits<double>::quiet_NaN();  ///< its top above the floor at its centre of mass [m]
  int pixels = 0;          ///< its pixels in the task-space's region of the image
  int sampled = 0;         ///< stage 1's poses on it
  int kept = 0;            ///< of those, kept by both levels of stage 2
  int centre_invalid = 0;  ///< level 1: no depth at the centre
  int below_margin = 0;    ///< level 1: the centre not the margin above the background
  int end_invalid = 0;     ///< level 2: an end point off the image or without depth (a shadow, a dropout)
  int ends_differ = 0;     ///< level 2: the end points' depths differ by more than the threshold
  int grasps = 0;          ///< ranked grasps whose palm point is on it
};

/// One clear-the-bin run.
struct RunRecord {
  std::string experiment;
  std::string planner;
  int repeat = 0;                ///< 0-based
  std::uint64_t scene_seed = 0;
  int cell_draw = 0;             ///< 0: the nominal cell; k >= 1: the uncertainty band's draw k
  int objects = 0;               ///< spawned in the task-space
  RunLimits limits;
  RunEnd end = RunEnd::kCleared;
  std::string error;             ///< when end == kError
  std::vector<std::string> object_names;
  SceneLayout layout;            ///< the scene as the run found it
  /// The first plan's sampled poses per object seen (the five stages' methods
  /// in the simulation; empty otherwise).
  std::vector<ObjectSamples> first_samples;
  std::vector<AttemptRecord> attempts;
  double wall_s = 0.0;
};

/// The paper's measures of one run, and the VGN/GIGA ones.
///   NoT   = objects spawned (the trials counted)
///   OP    = successes within the first NoT trials
///   MT    = trials to clear the task-space; the attempt cap when it did not clear
///   alpha = OP / NoT, beta = NoT / MT
///   GSR   = successes / trials, DR = objects picked / objects spawned
/// Trials: the attempts RunLimits::is_trial counts (see AttemptRecord::executed).
/// Ratios with a zero denominator are 0.
struct RunMetrics {
  int not_ = 0;
  int op = 0;
  int mt = 0;
  bool cleared = false;
  double alpha = 0.0;   ///< fraction, [0, 1]
  double beta = 0.0;    ///< fraction; above 1 when attempts knock objects out and the run clears in fewer than NoT
  int attempts = 0;     ///< trials
  int successes = 0;
  double gsr = 0.0;     ///< fraction
  double dr = 0.0;      ///< fraction
};
RunMetrics metrics(const RunRecord& run);
/// Whether any attempt of `run` picked an object (a single-pose run: whether it picked its object).
bool any_success(const RunRecord& run);
/// The same from the raw counts (for the paper's own rows): NoT, OP, MT. The
/// run is taken as cleared in MT attempts with min(NoT, MT) successes. Throws
/// std::invalid_argument for negative counts or OP above NoT or MT.
RunMetrics metrics_from_counts(int not_, int op, int mt);

/// Mean and a 95% confidence interval (Student t) over repeats.
struct MeanCi {
  double mean = 0.0;
  double half_width = 0.0;  ///< 0 for a single value
  int n = 0;
};
MeanCi mean_ci95(const std::vector<double>& values);

}  // namespace binpick::trial
