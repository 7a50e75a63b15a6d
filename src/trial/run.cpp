#include "binpick/trial/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/rng.hpp"
#include "core/validate.hpp"

namespace binpick::trial {

void KPolicy::validate() const {
  detail::check_int_range("k.k_min", k_min, 1, 1000);
  detail::check_int_range("k.k_max", k_max, k_min, 1000);
}

int KPolicy::choose(std::uint64_t attempt_seed, int objects_present) const {
  if (per_object) return std::max(1, objects_present);
  detail::Rng rng(detail::derive_seed(attempt_seed, 0x4b));
  return k_min + static_cast<int>(rng.below(static_cast<std::uint64_t>(k_max - k_min + 1)));
}

void FailureMemory::validate() const {
  detail::check_int_range("memory.trials", trials, 0, 100);
  detail::check_range("memory.radius_m", radius_m, 0.0, 0.5, true);
}

std::string FailureMemory::text() const {
  return "grasps within " + std::to_string(static_cast<int>(std::lround(1000.0 * radius_m))) +
         " mm of a failed one tried last for " + std::to_string(trials) + " trials";
}

void RunConfig::validate() const {
  plan.validate();
  k.validate();
  attempt.validate();
  limits.validate();
  memory.validate();
}

std::uint64_t attempt_seed(std::uint64_t seed, int n) {
  return detail::derive_seed(seed, static_cast<std::uint64_t>(n));
}

RunRecord run_clear(Cell& cell, const RunConfig& config, const std::function<void(const AttemptRecord&)>& on_attempt,
                    const std::function<void(const DepthFrame&, const PlanResult&)>& on_first_plan) {
  config.validate();
  const auto t0 = std::chrono::steady_clock::now();
  RunRecord run;
  run.planner = config.method.empty() ? to_string(config.plan.planner) : config.method;
  run.limits = config.limits;
  for (const auto& v : cell.referee->objects()) {
    if (v.in_task_space) {
      ++run.objects;
      run.object_names.push_back(v.name);
    }
  }
  const int cap = config.limits.attempt_cap(run.objects);
  int present = run.objects;
  int trials = 0;
  int consecutive_failures = 0;  // failed trials in a row
  int consecutive_idle = 0;      // plans with no executable grasp in a row (when they are not trials)
  // The failure memory: each failed grasp's palm point and the trials for
  // which grasps near it are tried last.
  struct Remembered {
    Eigen::Vector2d xy;
    int trials_left;
  };
  std::vector<Remembered> memory;
  run.end = RunEnd::kCleared;
  while (present > 0) {
    if (trials >= cap) {
      run.end = RunEnd::kAttemptCap;
      break;
    }
    if (config.limits.protocol == Protocol::kFailureCap &&
        consecutive_failures >= config.limits.max_consecutive_failures) {
      run.end = RunEnd::kFailureCap;
      break;
    }
    if (consecutive_idle >= config.limits.max_consecutive_failures) {
      run.end = RunEnd::kNoExecutableGrasp;
      break;
    }
    const int n = static_cast<int>(run.attempts.size()) + 1;
    AttemptPlan ap;
    ap.seed = attempt_seed(config.seed, n);
    ap.config = config.plan;
    ap.method = config.method;
    ap.config.kmeans.clusters = config.k.choose(ap.seed, present);
    for (const Remembered& m : memory) ap.avoid_xy_m.push_back(m.xy);
    ap.avoid_radius_m = config.memory.radius_m;
    AttemptRecord a = run_attempt(cell, ap, config.attempt, n, n == 1 ? on_first_plan : nullptr);
    present = a.remaining;
    if (config.limits.is_trial(a)) {
      ++trials;
      consecutive_idle = 0;
      consecutive_failures = a.success() ? 0 : consecutive_failures + 1;
      if (config.memory.on()) {
        for (Remembered& m : memory) --m.trials_left;
        memory.erase(std::remove_if(memory.begin(), memory.end(), [](const Remembered& m) { return m.trials_left <= 0; }),
                     memory.end());
        if (a.executed && !a.success()) memory.push_back({a.grasp_position_m.head<2>(), config.memory.trials});
      }
    } else {
      // Nothing moved: the next plan sees the same scene with a fresh image
      // and seed. The failures in a row are neither broken nor extended.
      ++consecutive_idle;
    }
    run.attempts.push_back(a);
    if (on_attempt) on_attempt(run.attempts.back());
    if (a.outcome == Outcome::kError) {
      run.end = RunEnd::kError;
      run.error = a.reason;
      break;
    }
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

}  // namespace binpick::trial
