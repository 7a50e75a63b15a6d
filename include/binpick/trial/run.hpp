// One clear-the-bin run: attempts until the task-space is empty, or a cap.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "binpick/trial/attempt.hpp"
#include "binpick/trial/record.hpp"

namespace binpick::trial {

/// How K (the k-means cluster count) is chosen for each attempt. The paper:
/// "K is taken as 6 to 12 without any consideration of how many objects are
/// there" in clutter, and "K is equal to the number of objects present" when
/// separated. binpick draws K uniformly from [k_min, k_max] with the attempt's
/// seed in clutter, and uses the objects still in the task-space when
/// `per_object` is set.
struct KPolicy {
  int k_min = 6;
  int k_max = 12;
  bool per_object = false;
  void validate() const;
  int choose(std::uint64_t attempt_seed, int objects_present) const;
};

/// A failure memory (issue 10, item 6): after a failed trial, grasps within
/// radius_m (in the plane) of its palm point go after every other ranked
/// grasp for the next `trials` trials, so that a grasp that failed on a scene
/// it did not change is not tried again at once while there is another (and
/// is, rather than nothing, when there is none). Off (trials 0) in the
/// paper's rows; the `_memory` methods turn it on.
struct FailureMemory {
  int trials = 0;          ///< trials for which grasps near a failed one go last, [0, 100]; 0: off
  double radius_m = 0.03;  ///< the region's radius about its palm point [m], (0, 0.5]
  bool on() const { return trials > 0; }
  /// "grasps within 30 mm of a failed one tried last for 3 trials", for tables.
  std::string text() const;
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

struct RunConfig {
  PlanConfig plan;
  KPolicy k;
  AttemptConfig attempt;
  RunLimits limits;
  FailureMemory memory;
  std::uint64_t seed = 0;  ///< attempt n plans with derive(seed, n)
  std::string method;      ///< the name logged as the planner; empty: to_string(plan.planner)
  void validate() const;
};

/// The planner seed of attempt `n` (1-based) of a run seeded `seed`.
std::uint64_t attempt_seed(std::uint64_t seed, int n);

/// Runs attempts on `cell` until the referee sees no object in the
/// task-space, the protocol's cap of trials, max consecutive failed trials
/// (the failure-cap protocol only), as many
/// plans in a row with no executable grasp (when they are not trials, see
/// RunLimits), or a simulation error. `on_attempt` sees each record as it is made; `on_plan` is passed to
/// the first attempt only (stage pictures).
RunRecord run_clear(Cell& cell, const RunConfig& config,
                    const std::function<void(const AttemptRecord&)>& on_attempt = {},
                    const std::function<void(const DepthFrame&, const PlanResult&)>& on_first_plan = {});

}  // namespace binpick::trial
