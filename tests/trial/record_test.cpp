#include "binpick/trial/record.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace binpick::trial {
namespace {

/// A run of `objects` whose attempts end as `pattern` says: 'S' success, 'F'
/// a failure (the outcome given).
RunRecord run_of(int objects, const std::string& pattern, RunEnd end, Outcome failure = Outcome::kSlipped) {
  RunRecord run;
  run.experiment = "hand";
  run.planner = "gdi";
  run.objects = objects;
  run.end = end;
  int n = 0;
  for (char c : pattern) {
    AttemptRecord a;
    a.attempt = ++n;
    a.planner = "gdi";
    a.outcome = c == 'S' ? Outcome::kSuccess : failure;
    run.attempts.push_back(a);
  }
  return run;
}

// ------------------------------------------------------------- outcome names

TEST(Outcome, NamesRoundTripInDeclarationOrder) {
  const std::vector<std::string> expected = {"success",   "no_grasp",          "unreachable",
                                             "wall_collision", "collision", "closed_on_nothing",
                                             "slipped",   "dropped_outside",   "error"};
  const auto outcomes = all_outcomes();
  ASSERT_EQ(outcomes.size(), expected.size());
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    EXPECT_EQ(to_string(outcomes[i]), expected[i]);
    EXPECT_EQ(outcome_from_string(expected[i]), outcomes[i]);
  }
  EXPECT_EQ(outcomes.front(), Outcome::kSuccess);
  EXPECT_EQ(outcomes.back(), Outcome::kError);
  EXPECT_FALSE(outcome_from_string("Success").has_value());
  EXPECT_FALSE(outcome_from_string("").has_value());
}

TEST(RunEndNames, AreSnakeCase) {
  EXPECT_STREQ(to_string(RunEnd::kCleared), "cleared");
  EXPECT_STREQ(to_string(RunEnd::kAttemptCap), "attempt_cap");
  EXPECT_STREQ(to_string(RunEnd::kFailureCap), "failure_cap");
  EXPECT_STREQ(to_string(RunEnd::kError), "error");
}

// ------------------------------------------------------------------- limits

// The paper's protocol caps at 3 x the objects, the failure cap at 2 n + 2,
// unless the experiment gives the cap.
TEST(RunLimits, CapIsThreeTimesTheObjectsOrTwicePlusTwoUnlessGiven) {
  RunLimits limits;
  ASSERT_EQ(limits.protocol, Protocol::kPaper);
  EXPECT_EQ(limits.attempt_cap(5), 15);
  EXPECT_EQ(limits.attempt_cap(11), 33);
  EXPECT_EQ(limits.attempt_cap(0), 0);
  limits.protocol = Protocol::kFailureCap;
  EXPECT_EQ(limits.attempt_cap(5), 12);
  EXPECT_EQ(limits.attempt_cap(11), 24);
  EXPECT_EQ(limits.attempt_cap(0), 2);
  limits.max_attempts = 7;
  EXPECT_EQ(limits.attempt_cap(5), 7);
  EXPECT_EQ(limits.attempt_cap(100), 7);
  EXPECT_STREQ(to_string(Protocol::kPaper), "paper");
  EXPECT_EQ(protocol_from_string("failure_cap"), Protocol::kFailureCap);
  EXPECT_EQ(protocol_from_string("Paper"), std::nullopt);
}

TEST(RunLimits, ValidateNamesTheFieldAndTheValue) {
  RunLimits ok;
  EXPECT_NO_THROW(ok.validate());
  ok.max_attempts = 1000;
  ok.max_consecutive_failures = 1;
  EXPECT_NO_THROW(ok.validate());

  RunLimits bad;
  bad.max_attempts = -3;
  try {
    bad.validate();
    FAIL() << "max_attempts -3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "limits.max_attempts must be in [1, 1000] or 0, got -3");
  }
  bad.max_attempts = 1001;
  EXPECT_THROW(bad.validate(), std::invalid_argument);

  RunLimits failures;
  failures.max_consecutive_failures = 0;
  try {
    failures.validate();
    FAIL() << "max_consecutive_failures 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "limits.max_consecutive_failures must be in [1, 1000], got 0");
  }
  failures.max_consecutive_failures = 1001;
  EXPECT_THROW(failures.validate(), std::invalid_argument);
}

// ------------------------------------------------------- the paper's rows

struct PaperTableRow {
  const char* environment;
  int not_, op, mt;
  double alpha_pct, beta_pct;  // as printed
};

// Pharswan et al., Table I (cluttered) and Table II (no clutter).
const std::vector<PaperTableRow> kTableI = {
    {"Clutter(Red)", 11, 10, 12, 90.90, 91.67},  {"Clutter(Wood)", 20, 18, 22, 90, 90.9},
    {"Clutter(Wood)", 15, 13, 17, 86.67, 88.24}, {"Clutter(Wood)", 15, 14, 16, 93.33, 93.75},
    {"Clutter(Red)", 10, 8, 13, 80, 76.92},
};
const std::vector<PaperTableRow> kTableII = {
    {"Seperated(Red)", 15, 14, 16, 93.33, 93.75},
    {"Seperated(Wood)", 15, 15, 15, 100, 100},
    {"Seperated(Red)", 15, 14, 16, 93.33, 93.75},
};

/// The paper prints two decimals at most, sometimes truncated (90.90 for
/// 90.909...) and sometimes with fewer digits (90.9 for 90.909...): the exact
/// value must lie within one unit of the last printed digit below or half a
/// unit above.
void expect_printed(double exact_pct, double printed_pct, const std::string& what) {
  const double exact_2 = std::floor(exact_pct * 100.0 + 1e-9) / 100.0;  // truncated to 0.01
  const double rounded_2 = std::round(exact_pct * 100.0) / 100.0;
  const double rounded_1 = std::round(exact_pct * 10.0) / 10.0;
  const bool matches = std::abs(printed_pct - exact_2) < 1e-9 || std::abs(printed_pct - rounded_2) < 1e-9 ||
                       std::abs(printed_pct - rounded_1) < 1e-9 ||
                       std::abs(printed_pct - std::round(exact_pct)) < 1e-9;
  EXPECT_TRUE(matches) << what << ": computed " << exact_pct << "%, paper prints " << printed_pct << "%";
  EXPECT_NEAR(exact_pct, printed_pct, 0.01 + 1e-9) << what;
}

void check_rows(const std::vector<PaperTableRow>& rows, const char* table) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const RunMetrics m = metrics_from_counts(r.not_, r.op, r.mt);
    const std::string what = std::string(table) + " row " + std::to_string(i + 1) + " " + r.environment;
    EXPECT_EQ(m.not_, r.not_);
    EXPECT_EQ(m.op, r.op);
    EXPECT_EQ(m.mt, r.mt);
    EXPECT_TRUE(m.cleared);
    expect_printed(100.0 * m.alpha, r.alpha_pct, what + " alpha");
    expect_printed(100.0 * m.beta, r.beta_pct, what + " beta");
  }
}

TEST(PaperRows, FirstClutterRow) {
  const RunMetrics m = metrics_from_counts(11, 10, 12);
  EXPECT_NEAR(m.alpha, 10.0 / 11.0, 1e-12);
  EXPECT_NEAR(100 * m.alpha, 90.90, 0.01);
  EXPECT_NEAR(100 * m.beta, 91.67, 0.01);
}

TEST(PaperRows, LastClutterRow) {
  const RunMetrics m = metrics_from_counts(10, 8, 13);
  EXPECT_DOUBLE_EQ(m.alpha, 0.8);
  EXPECT_NEAR(100 * m.beta, 76.92, 0.01);
}

TEST(PaperRows, EveryRowOfTableIMatchesThePaper) { check_rows(kTableI, "Table I"); }

TEST(PaperRows, EveryRowOfTableIIMatchesThePaper) { check_rows(kTableII, "Table II"); }

TEST(PaperRows, TableAveragesMatchThePaperText) {
  // "when average over all clutter experiments show the accuracy of 88.18%"
  // and "95.55% and 95.83%" for no clutter.
  std::vector<double> alpha_i, alpha_ii, beta_ii;
  for (const auto& r : kTableI) alpha_i.push_back(100 * metrics_from_counts(r.not_, r.op, r.mt).alpha);
  for (const auto& r : kTableII) {
    alpha_ii.push_back(100 * metrics_from_counts(r.not_, r.op, r.mt).alpha);
    beta_ii.push_back(100 * metrics_from_counts(r.not_, r.op, r.mt).beta);
  }
  EXPECT_NEAR(mean_ci95(alpha_i).mean, 88.18, 0.01);
  EXPECT_NEAR(mean_ci95(alpha_ii).mean, 95.55, 0.01);
  EXPECT_NEAR(mean_ci95(beta_ii).mean, 95.83, 0.01);
}

TEST(PaperRows, CountsAreChecked) {
  EXPECT_THROW(metrics_from_counts(10, 11, 12), std::invalid_argument);
  EXPECT_THROW(metrics_from_counts(10, 5, 4), std::invalid_argument);
  EXPECT_THROW(metrics_from_counts(-1, 0, 0), std::invalid_argument);
  const RunMetrics none = metrics_from_counts(0, 0, 0);
  EXPECT_EQ(none.alpha, 0.0);
  EXPECT_EQ(none.beta, 0.0);
}

// --------------------------------------------------------- hand-built logs

TEST(RunMetricsFromLog, ClearedRunCountsOpInTheFirstNoTAttempts) {
  // 5 objects: S F S S F | S S -> 3 successes in the first 5, cleared in 7.
  const RunMetrics m = metrics(run_of(5, "SFSSFSS", RunEnd::kCleared));
  EXPECT_EQ(m.not_, 5);
  EXPECT_EQ(m.op, 3);
  EXPECT_EQ(m.mt, 7);
  EXPECT_TRUE(m.cleared);
  EXPECT_EQ(m.attempts, 7);
  EXPECT_EQ(m.successes, 5);
  EXPECT_DOUBLE_EQ(m.alpha, 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(m.beta, 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(m.gsr, 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(m.dr, 1.0);
}

TEST(RunMetricsFromLog, PerfectRunIsAllOnes) {
  const RunMetrics m = metrics(run_of(4, "SSSS", RunEnd::kCleared));
  EXPECT_EQ(m.op, 4);
  EXPECT_EQ(m.mt, 4);
  EXPECT_DOUBLE_EQ(m.alpha, 1.0);
  EXPECT_DOUBLE_EQ(m.beta, 1.0);
  EXPECT_DOUBLE_EQ(m.gsr, 1.0);
  EXPECT_DOUBLE_EQ(m.dr, 1.0);
}

TEST(RunMetricsFromLog, RunAtTheCapTakesTheCapAsMt) {
  // 3 objects, the failure cap's 2*3+2 = 8: S F F F F S F F -> not cleared.
  RunRecord run = run_of(3, "SFFFFSFF", RunEnd::kAttemptCap, Outcome::kNoGrasp);
  run.limits.protocol = Protocol::kFailureCap;
  EXPECT_EQ(metrics(RunRecord(run_of(3, "SFFFFSFFF", RunEnd::kAttemptCap, Outcome::kNoGrasp))).mt, 9);  // the paper's 3 x 3
  const RunMetrics m = metrics(run);
  EXPECT_FALSE(m.cleared);
  EXPECT_EQ(m.mt, 8);
  EXPECT_EQ(m.op, 1);
  EXPECT_EQ(m.successes, 2);
  EXPECT_EQ(m.attempts, 8);
  EXPECT_DOUBLE_EQ(m.alpha, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.beta, 3.0 / 8.0);
  EXPECT_DOUBLE_EQ(m.gsr, 2.0 / 8.0);
  EXPECT_DOUBLE_EQ(m.dr, 2.0 / 3.0);
}

TEST(RunMetricsFromLog, FailureCapStopStillChargesTheAttemptCap) {
  // 4 objects, max_attempts 20, five failures in a row after two successes.
  RunRecord run = run_of(4, "SSFFFFF", RunEnd::kFailureCap, Outcome::kCollision);
  run.limits.max_attempts = 20;
  const RunMetrics m = metrics(run);
  EXPECT_FALSE(m.cleared);
  EXPECT_EQ(m.mt, 20);
  EXPECT_EQ(m.op, 2);
  EXPECT_EQ(m.attempts, 7);
  EXPECT_DOUBLE_EQ(m.beta, 4.0 / 20.0);
  EXPECT_DOUBLE_EQ(m.gsr, 2.0 / 7.0);
  EXPECT_DOUBLE_EQ(m.dr, 0.5);
}

TEST(RunMetricsFromLog, SuccessesAfterTheFirstNoTAttemptsAreNotInOp) {
  // 3 objects: F F F S S S -> OP 0 although all three were picked.
  const RunMetrics m = metrics(run_of(3, "FFFSSS", RunEnd::kCleared));
  EXPECT_EQ(m.op, 0);
  EXPECT_EQ(m.successes, 3);
  EXPECT_EQ(m.mt, 6);
  EXPECT_DOUBLE_EQ(m.alpha, 0.0);
  EXPECT_DOUBLE_EQ(m.beta, 0.5);
  EXPECT_DOUBLE_EQ(m.dr, 1.0);
}

TEST(RunMetricsFromLog, KnockedOutObjectsCanClearInFewerThanNoT) {
  // 4 objects, two successes knock the other two out: beta = 4/2.
  const RunMetrics m = metrics(run_of(4, "SS", RunEnd::kCleared));
  EXPECT_EQ(m.mt, 2);
  EXPECT_EQ(m.op, 2);
  EXPECT_DOUBLE_EQ(m.alpha, 0.5);
  EXPECT_DOUBLE_EQ(m.beta, 2.0);
  EXPECT_DOUBLE_EQ(m.dr, 0.5);
}

TEST(RunMetricsFromLog, NoAttemptsGiveZeroRates) {
  const RunMetrics m = metrics(run_of(3, "", RunEnd::kError));
  EXPECT_EQ(m.attempts, 0);
  EXPECT_EQ(m.gsr, 0.0);
  EXPECT_EQ(m.dr, 0.0);
  EXPECT_EQ(m.alpha, 0.0);
  EXPECT_EQ(m.mt, 9);  // the paper's cap, 3 x 3
  EXPECT_FALSE(m.cleared);
}

// ----------------------------------------------------------------- mean_ci95

TEST(MeanCi95, EmptyAndSingle) {
  const MeanCi none = mean_ci95({});
  EXPECT_EQ(none.n, 0);
  EXPECT_EQ(none.mean, 0.0);
  EXPECT_EQ(none.half_width, 0.0);
  const MeanCi one = mean_ci95({0.75});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 0.75);
  EXPECT_EQ(one.half_width, 0.0);
}

TEST(MeanCi95, AgainstHandComputedValues) {
  // {1, 2, 3}: mean 2, s = 1, t(0.975, 2) = 4.302653 -> 4.302653 / sqrt(3).
  const MeanCi three = mean_ci95({1, 2, 3});
  EXPECT_EQ(three.n, 3);
  EXPECT_DOUBLE_EQ(three.mean, 2.0);
  EXPECT_NEAR(three.half_width, 2.484138, 1e-5);

  // {2, 4}: mean 3, s = sqrt(2), t(0.975, 1) = 12.706205 -> 12.706205.
  const MeanCi two = mean_ci95({2, 4});
  EXPECT_DOUBLE_EQ(two.mean, 3.0);
  EXPECT_NEAR(two.half_width, 12.706205, 1e-5);

  // {0.8, 0.9, 1.0, 0.9, 0.8}: mean 0.88, squares 0.0064 + 0.0004 + 0.0144 +
  // 0.0004 + 0.0064 = 0.028, s^2 = 0.007, t(0.975, 4) = 2.776445
  // -> 2.776445 * sqrt(0.007 / 5) = 0.1038851.
  const MeanCi five = mean_ci95({0.8, 0.9, 1.0, 0.9, 0.8});
  EXPECT_NEAR(five.mean, 0.88, 1e-12);
  EXPECT_NEAR(five.half_width, 0.1038851, 1e-6);

  // Identical values have no spread.
  EXPECT_EQ(mean_ci95({0.5, 0.5, 0.5, 0.5}).half_width, 0.0);
}

TEST(MeanCi95, LargeSamplesApproachTheNormalQuantile) {
  // 0, 1 alternating, n = 100: mean 0.5, s^2 = 25/99, t(0.975, 99) = 1.984217.
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) v.push_back(i % 2);
  const MeanCi ci = mean_ci95(v);
  EXPECT_DOUBLE_EQ(ci.mean, 0.5);
  EXPECT_NEAR(ci.half_width, 1.984217 * std::sqrt(25.0 / 99.0) / 10.0, 1e-4);
  // n = 31 (df 30, the end of the table) and n = 32 (df 31, the expansion) agree closely.
  std::vector<double> a(31, 0.0), b(32, 0.0);
  a[0] = 1.0;
  b[0] = 1.0;
  const double t30 = mean_ci95(a).half_width / (std::sqrt((1.0 - 1.0 / 31) / 30) / std::sqrt(31.0));
  const double t31 = mean_ci95(b).half_width / (std::sqrt((1.0 - 1.0 / 32) / 31) / std::sqrt(32.0));
  EXPECT_NEAR(t30, 2.042272, 1e-5);
  EXPECT_NEAR(t31, 2.039513, 1e-4);
}

}  // namespace
}  // namespace binpick::trial
