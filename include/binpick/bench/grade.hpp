// binpick objects grade: a graded object set (models/graded: a 5 x 5 grid of
// shape complexity x grasp difficulty, tools/make_objects --graded) tried
// object by object, alone and in clutter, by each planner; the success per
// grid cell as tables and heat maps.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "binpick/bench/experiment.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/objects/catalog.hpp"
#include "binpick/trial/method.hpp"
#include "binpick/trial/record.hpp"
#include "binpick/trial/report.hpp"

namespace binpick::bench {

/// An object's place on the grid: complexity the column, difficulty the row.
struct GradeCell {
  int complexity = 0;  ///< [0, 4]
  int difficulty = 0;  ///< [0, 4]
};

/// The cell a graded object's name gives: "cC_dD_<shape>_<difficulty>" with
/// C and D in 0..4; nullopt for any other name.
std::optional<GradeCell> grade_cell(const std::string& object);

/// How a grade tries objects.
struct GradeConfig {
  int repeats = 3;          ///< resting poses alone, and clutter scenes, per object and planner, [1, 100]
  int clutter_objects = 5;  ///< objects in a clutter scene, the graded one among them, [2, 20]
  std::uint64_t seed = 7;   ///< scene seed of every experiment
  void validate() const;
};

/// The experiments that grade `object` with `planners`: "grade_alone_<object>"
/// (alone in the bin in `repeats` random resting poses, one trial each, as
/// the isolation table) and "grade_clutter_<object>" (dropped into the bin
/// with clutter_objects - 1 drawn from `companions`, a run as the tables').
std::vector<Experiment> grade_experiments(const std::string& object, const std::vector<std::string>& companions,
                                          const std::vector<trial::Method>& planners, const GradeConfig& config);

/// The built-in objects a graded one meets in clutter: those that fit the
/// gripper in their resting pose (middle dimension at most 80 mm) and stand
/// above the paper's depth margin (smallest at least 25 mm), as objects
/// try's.
std::vector<std::string> clutter_companions(const objects::Catalog& builtin);

/// Whether `experiments` hold a grade's.
bool is_grade(const std::vector<Experiment>& experiments);

/// One planner's record on one object in one setting.
struct GradeTally {
  int runs = 0;
  int picked = 0;                      ///< runs in which the graded object was picked
  int never_aimed = 0;                 ///< runs that did not pick it and never aimed a trial at it
  std::map<std::string, int> failures; ///< outcome -> trials aimed at it that ended so
  double percent() const;              ///< 100 picked / runs; NaN without runs
};

/// A grade's results: per (planner, object, "alone" or "clutter").
struct GradeTable {
  std::vector<std::string> planners;                 ///< in the experiments' order
  std::vector<std::pair<std::string, GradeCell>> objects;  ///< in the experiments' order
  std::map<std::tuple<std::string, std::string, std::string>, GradeTally> tally;
  const GradeTally* find(const std::string& planner, const std::string& object, const std::string& setting) const;
};

/// Tallies the runs of grade experiments (others are ignored). A run picks
/// its object when an attempt succeeds holding it (the scene's body names
/// are the object's name, "_" and a number).
GradeTable grade_table(const std::vector<Experiment>& experiments, const std::vector<trial::RunRecord>& runs);

/// grade.md: per planner, the 5 x 5 grid of success alone and in clutter;
/// then each object's failures by outcome.
std::string grade_markdown(const trial::ReportProvenance& provenance, const GradeTable& table);

/// The heat maps (plots/grade_alone.png/.svg, plots/grade_clutter.png/.svg:
/// a panel per planner) and grade.md, to add to a report.
void add_grade_files(io::OutputSet& out, const trial::ReportProvenance& provenance, const GradeTable& table);

}  // namespace binpick::bench
