// Grasp, lift, carry, release: no part of the gripper sinks into an object
// it closes on, and nothing stays in the opened fingers, for every object of
// the experiments' pool and for meshes from outside it. Before the gripper's
// body and links had the pads' stiff contact (models/gripper), a finger link
// closing on the edge of a light object went 26 mm into it and carried it
// impaled through the release (table1_5_clutter_red_10, repeat 8).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "binpick/bench/experiment.hpp"
#include "binpick/objects/catalog.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/trial_cell.hpp"

namespace binpick {
namespace {

constexpr const char* kStayed = "stayed in the opened fingers";

const objects::Catalog& builtin() {
  static const objects::Catalog c = objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  return c;
}

// What a run's cell saw at every step: the deepest any gripper or arm geom
// went into an object, and the softest such contact (its solref time
// constant) [m, s].
struct Contacts {
  double deepest_m = 0.0;
  double softest_s = 0.0;
  std::string where;
};

// Runs the jobs with a step hook on each cell; the contacts per run, in job order.
std::vector<trial::RunRecord> run_watched(const std::vector<bench::RunJob>& jobs, const objects::Catalog& catalog,
                                          std::vector<Contacts>* seen) {
  seen->assign(jobs.size(), Contacts{});
  bench::RunnerOptions options;
  options.threads = 0;
  // run_jobs hands each job by reference into `jobs`: its index is its place there.
  options.on_cell = [&](const bench::RunJob& job, sim::TrialCell& cell) {
    Contacts* c = &(*seen)[static_cast<std::size_t>(&job - jobs.data())];
    sim::TrialCell* cp = &cell;
    cell.set_step_hook([c, cp] {
      const mjData* d = cp->data();
      for (int k = 0; k < d->ncon; ++k) {
        const mjContact& con = d->contact[k];
        int robot = con.geom1, object = con.geom2;
        if (cp->geom_object(object) < 0) std::swap(robot, object);
        if (cp->geom_object(object) < 0 || !cp->robot_geom(robot)) continue;
        c->softest_s = std::max(c->softest_s, static_cast<double>(con.solref[0]));
        if (-con.dist > c->deepest_m) {
          c->deepest_m = -con.dist;
          const char* name = mj_id2name(cp->model(), mjOBJ_GEOM, robot);
          c->where = std::string(name ? name : "?") + " in " +
                     cp->spec().objects[static_cast<std::size_t>(cp->geom_object(object))].body_name;
        }
      }
    });
  };
  return bench::run_jobs(jobs, catalog, options);
}

// Every object alone on the table in random resting poses, picked by the
// oracle until it is gone (at most 4 trials a pose).
std::vector<bench::Experiment> alone(const std::vector<std::string>& names, int poses) {
  std::vector<bench::Experiment> out;
  for (const auto& name : names) {
    bench::Experiment e;
    e.name = "release_" + name;
    e.scene.environment = "table";
    e.scene.arrangement = sim::Arrangement::kClutter;  // a random resting pose
    e.scene.drop_spread = 0.25;
    e.scene.objects = 1;
    e.scene.pool = {name};
    e.k.per_object = true;
    e.planners = {*trial::method_from_string("oracle")};
    e.repeats = poses;
    e.seed = 23;
    e.limits.max_attempts = 4;
    e.plan.gripper.max_finger_depth_m = 0.04;
    out.push_back(e);
  }
  return out;
}

void expect_released(const std::vector<trial::RunRecord>& runs, const std::vector<Contacts>& seen) {
  std::map<std::string, int> picked;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const trial::RunRecord& run = runs[i];
    ASSERT_NE(run.end, trial::RunEnd::kError) << run.experiment << " #" << run.repeat << ": " << run.error;
    picked[run.experiment] += 0;
    for (const auto& a : run.attempts) {
      EXPECT_EQ(a.reason.find(kStayed), std::string::npos) << run.experiment << " #" << run.repeat << ": " << a.reason;
      picked[run.experiment] += a.success() || a.outcome == trial::Outcome::kDroppedOutside;
    }
    EXPECT_LT(seen[i].deepest_m, 0.003) << run.experiment << " #" << run.repeat << ": " << seen[i].where;
    EXPECT_LE(seen[i].softest_s, 0.0041) << run.experiment << " #" << run.repeat
                                               << ": a gripper contact softer than the pads'";
  }
  // Each object went through the whole cycle (closed, lifted, carried, let go) at least once.
  for (const auto& [experiment, n] : picked) EXPECT_GE(n, 1) << experiment << " was never let go over the drop box";
}

TEST(Release, EveryPoolObjectLeavesTheOpenedFingers) {
  const bench::Experiment table = bench::read_experiment(bench::experiment_path("table1_1_clutter_red_11"));
  const auto experiments = alone(table.scene.pool, 3);
  std::vector<Contacts> seen;
  const auto runs = run_watched(bench::make_jobs(experiments), builtin(), &seen);
  ASSERT_EQ(runs.size(), 3 * table.scene.pool.size());
  expect_released(runs, seen);
}

// Meshes from outside the pool: the graded set's easy member of each shape
// family (generated meshes, decomposed as an imported mesh is) but the arc,
// whose resting poses are all wider than the stroke (the oracle has no grasp).
TEST(Release, GradedShapesLeaveTheOpenedFingers) {
  const objects::Catalog graded = objects::read_catalog(objects::catalog_file(sim::data_dir() + "/models/graded"));
  std::vector<std::string> names;
  for (const auto& e : graded.objects)
    if (e.name.find("_d0_") != std::string::npos && e.name.find("arc") == std::string::npos) names.push_back(e.name);
  ASSERT_GE(names.size(), 4u);
  std::vector<Contacts> seen;
  const auto runs = run_watched(bench::make_jobs(alone(names, 3)), graded, &seen);
  expect_released(runs, seen);
}

// The case that was found: a toothbrush pack lying tilted in the pile, where
// the right finger's link, not its pads, met the pack's upper edge.
TEST(Release, TheTiltedPackOfTable1_5Repeat8IsLetGo) {
  bench::Experiment e = bench::read_experiment(bench::experiment_path("table1_5_clutter_red_10"));
  e.planners = {*trial::method_from_string("gdi_share")};
  e.repeats = 9;
  e.limits.max_attempts = 1;
  std::vector<bench::RunJob> jobs;
  for (const auto& job : bench::make_jobs({e}))
    if (job.repeat == 8) jobs.push_back(job);
  ASSERT_EQ(jobs.size(), 1u);
  std::vector<Contacts> seen;
  const auto runs = run_watched(jobs, builtin(), &seen);
  ASSERT_EQ(runs.size(), 1u);
  ASSERT_FALSE(runs[0].attempts.empty()) << runs[0].error;
  const trial::AttemptRecord& a = runs[0].attempts.front();
  EXPECT_EQ(a.target.rfind("toothbrush_pack", 0), 0u) << a.target;  // still the pack the grasp aims at
  EXPECT_EQ(a.reason.find(kStayed), std::string::npos) << a.reason;
  EXPECT_LT(seen[0].deepest_m, 0.003) << seen[0].where;
}

}  // namespace
}  // namespace binpick
