#include "binpick/trial/record.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace binpick::trial {
namespace {

struct OutcomeName {
  Outcome outcome;
  const char* name;
};

constexpr std::array<OutcomeName, 9> kOutcomeNames = {{
    {Outcome::kSuccess, "success"},
    {Outcome::kNoGrasp, "no_grasp"},
    {Outcome::kUnreachable, "unreachable"},
    {Outcome::kWallCollision, "wall_collision"},
    {Outcome::kCollision, "collision"},
    {Outcome::kClosedOnNothing, "closed_on_nothing"},
    {Outcome::kSlipped, "slipped"},
    {Outcome::kDroppedOutside, "dropped_outside"},
    {Outcome::kError, "error"},
}};

double ratio(int numerator, int denominator) {
  return denominator > 0 ? static_cast<double>(numerator) / static_cast<double>(denominator) : 0.0;
}

/// Two-sided 95% Student t quantiles t_{0.975, df} for df = 1..30.
constexpr std::array<double, 30> kT975 = {
    12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004,
    2.262157,  2.228139, 2.200985, 2.178813, 2.160369, 2.144787, 2.131450, 2.119905,
    2.109816,  2.100922, 2.093024, 2.085963, 2.079614, 2.073873, 2.068658, 2.063899,
    2.059539,  2.055529, 2.051831, 2.048407, 2.045230, 2.042272,
};

/// t_{0.975, df}: the table up to 30 degrees of freedom, then the
/// Cornish-Fisher expansion about the normal quantile (error below 1e-4).
double t975(int df) {
  if (df <= 0) return 0.0;
  if (df <= static_cast<int>(kT975.size())) return kT975[static_cast<std::size_t>(df - 1)];
  const double z = 1.959963984540054;
  const double z3 = z * z * z;
  const double z5 = z3 * z * z;
  const double d = static_cast<double>(df);
  return z + (z3 + z) / (4.0 * d) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * d * d);
}

}  // namespace

const char* to_string(Outcome outcome) {
  for (const auto& entry : kOutcomeNames) {
    if (entry.outcome == outcome) return entry.name;
  }
  return "unknown";
}

std::optional<Outcome> outcome_from_string(const std::string& name) {
  for (const auto& entry : kOutcomeNames) {
    if (name == entry.name) return entry.outcome;
  }
  return std::nullopt;
}

std::vector<Outcome> all_outcomes() {
  std::vector<Outcome> outcomes;
  outcomes.reserve(kOutcomeNames.size());
  for (const auto& entry : kOutcomeNames) outcomes.push_back(entry.outcome);
  return outcomes;
}

const char* to_string(Protocol protocol) { return protocol == Protocol::kPaper ? "paper" : "failure_cap"; }

std::optional<Protocol> protocol_from_string(const std::string& name) {
  if (name == "paper") return Protocol::kPaper;
  if (name == "failure_cap") return Protocol::kFailureCap;
  return std::nullopt;
}

int RunLimits::attempt_cap(int objects) const {
  if (max_attempts > 0) return max_attempts;
  const int n = std::max(objects, 0);
  return protocol == Protocol::kPaper ? 3 * n : 2 * n + 2;
}

void RunLimits::validate() const {
  if (max_attempts != 0 && (max_attempts < 1 || max_attempts > 1000)) {
    throw std::invalid_argument("limits.max_attempts must be in [1, 1000] or 0, got " +
                                std::to_string(max_attempts));
  }
  if (max_consecutive_failures < 1 || max_consecutive_failures > 1000) {
    throw std::invalid_argument("limits.max_consecutive_failures must be in [1, 1000], got " +
                                std::to_string(max_consecutive_failures));
  }
}

const char* to_string(RunEnd end) {
  switch (end) {
    case RunEnd::kCleared: return "cleared";
    case RunEnd::kAttemptCap: return "attempt_cap";
    case RunEnd::kFailureCap: return "failure_cap";
    case RunEnd::kNoExecutableGrasp: return "no_executable_grasp";
    case RunEnd::kError: return "error";
  }
  return "unknown";
}

RunMetrics metrics(const RunRecord& run) {
  RunMetrics m;
  m.not_ = std::max(run.objects, 0);
  // Trials are counted in log order; the `attempt` numbers are not trusted
  // to be contiguous.
  for (const AttemptRecord& a : run.attempts) {
    if (!run.limits.is_trial(a)) continue;
    ++m.attempts;
    if (!a.success()) continue;
    ++m.successes;
    if (m.attempts <= m.not_) ++m.op;
  }
  m.cleared = run.end == RunEnd::kCleared;
  m.mt = m.cleared ? m.attempts : run.limits.attempt_cap(run.objects);
  m.alpha = ratio(m.op, m.not_);
  m.beta = ratio(m.not_, m.mt);
  m.gsr = ratio(m.successes, m.attempts);
  m.dr = ratio(m.successes, m.not_);
  return m;
}

bool any_success(const RunRecord& run) {
  for (const AttemptRecord& a : run.attempts)
    if (a.success()) return true;
  return false;
}

RunMetrics metrics_from_counts(int not_, int op, int mt) {
  if (not_ < 0 || op < 0 || mt < 0) {
    throw std::invalid_argument("metrics_from_counts: NoT, OP and MT must not be negative");
  }
  if (op > not_ || op > mt) {
    throw std::invalid_argument("metrics_from_counts: OP (" + std::to_string(op) +
                                ") cannot exceed NoT (" + std::to_string(not_) + ") or MT (" +
                                std::to_string(mt) + ")");
  }
  RunMetrics m;
  m.not_ = not_;
  m.op = op;
  m.mt = mt;
  // The paper's rows are runs that cleared the task-space in MT trials, each
  // object picked once: MT attempts with NoT successes.
  m.cleared = true;
  m.attempts = mt;
  m.successes = std::min(not_, mt);
  m.alpha = ratio(op, not_);
  m.beta = ratio(not_, mt);
  m.gsr = ratio(m.successes, m.attempts);
  m.dr = ratio(m.successes, not_);
  return m;
}

MeanCi mean_ci95(const std::vector<double>& values) {
  MeanCi r;
  r.n = static_cast<int>(values.size());
  if (r.n == 0) return r;
  double sum = 0.0;
  for (double v : values) sum += v;
  r.mean = sum / static_cast<double>(r.n);
  if (r.n == 1) return r;
  double squares = 0.0;
  for (double v : values) squares += (v - r.mean) * (v - r.mean);
  const double s = std::sqrt(squares / static_cast<double>(r.n - 1));
  r.half_width = t975(r.n - 1) * s / std::sqrt(static_cast<double>(r.n));
  return r;
}

}  // namespace binpick::trial
