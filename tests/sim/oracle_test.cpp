// The oracle: grasps from the true scene, run in the simulated cell.
#include <gtest/gtest.h>

#include <set>

#include "binpick/objects/catalog.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/oracle.hpp"
#include "binpick/sim/scene_builder.hpp"
#include "binpick/sim/true_segmentation.hpp"
#include "binpick/trial/attempt.hpp"
#include "binpick/trial/method.hpp"

namespace binpick {
namespace {

const objects::Catalog& catalog() {
  static const objects::Catalog c = objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  return c;
}

std::unique_ptr<sim::TrialCell> alone(const std::string& object, const std::string& environment,
                                      std::uint64_t seed) {
  sim::SceneGenConfig c;
  c.environment = environment;
  c.arrangement = sim::Arrangement::kSeparated;
  c.objects = 1;
  c.pool = {object};
  return sim::generate_scene(c, catalog(), seed, {});
}

// The attempt as the oracle method runs it (it opens only as wide as needed).
trial::AttemptConfig oracle_attempt() { return trial::method_from_string("oracle")->configure(trial::AttemptConfig{}); }

PlanConfig paper_plan() {
  PlanConfig p;
  p.gripper.max_finger_depth_m = 0.04;
  return p;
}

// A box, a cylinder and a sphere, alone on the table and in the bin: the
// oracle picks each of them.
TEST(Oracle, PicksABoxACylinderAndASphereAlone) {
  for (const std::string object : {"soap_bar", "water_bottle", "baseball"}) {
    for (const std::string environment : {"table", "bin"}) {
      for (std::uint64_t seed : {1, 2}) {
        auto cell = alone(object, environment, seed);
        sim::OraclePlanner oracle(*cell);
        trial::Cell c = cell->cell();
        c.planner = &oracle;
        trial::AttemptPlan plan{paper_plan(), 1, "oracle", {}, 0.0};
        const trial::AttemptRecord r = trial::run_attempt(c, plan, oracle_attempt(), 1);
        EXPECT_EQ(r.outcome, trial::Outcome::kSuccess)
            << object << " " << environment << " seed " << seed << ": " << trial::to_string(r.outcome) << " "
            << r.reason;
        EXPECT_EQ(r.planner, "oracle");
        EXPECT_EQ(r.target.rfind(object, 0), 0u) << r.target;
      }
    }
  }
}

// A marker (136 x 16 mm) lying on the table or the bin's floor: the
// attempt's floor rule puts the fingertips 2 mm above the floor, and the
// oracle's 3 mm clearance is for what the fingers pass over, not the floor
// under them (it refused every pose with "a finger on table").
TEST(Oracle, GraspsAThinObjectLyingOnTheFloor) {
  for (const std::string environment : {"table", "bin"}) {
    auto cell = alone("marker", environment, 1);
    sim::OraclePlanner oracle(*cell);
    trial::Cell c = cell->cell();
    c.planner = &oracle;
    const trial::AttemptRecord r = trial::run_attempt(c, {paper_plan(), 1, "oracle", {}, 0.0}, oracle_attempt(), 1);
    EXPECT_EQ(r.outcome, trial::Outcome::kSuccess) << environment << ": " << trial::to_string(r.outcome) << " " << r.reason;
  }
}

TEST(Oracle, ClosesAcrossTheNarrowestExtentAtTheTop) {
  auto cell = alone("soap_bar", "table", 3);  // 95 x 60 x 33 mm, lying flat
  sim::OraclePlanner oracle(*cell);
  const PlanResult r = oracle.plan(paper_plan(), cell->capture(), 0);
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_EQ(r.grasps.size(), 1u);
  const Grasp& g = r.grasps[0];
  EXPECT_NEAR(g.opening_m, 0.060, 0.003);
  EXPECT_NEAR(g.centre_world_m.z(), 0.033, 0.003);  // its top
  EXPECT_NEAR(g.approach_world.z(), -1.0, 1e-12);
  EXPECT_GE(g.finger_depth_m, 0.015);
  EXPECT_LE(g.finger_depth_m, 0.04);
  // The soap's centre of mass lies between the fingers.
  const int body = cell->object_bodies()[0];
  const Eigen::Vector2d com(cell->data()->xipos[3 * body], cell->data()->xipos[3 * body + 1]);
  EXPECT_LT((g.centre_world_m.head<2>() - com).norm(), 0.005);
  // It is seen where it is in the image.
  EXPECT_GT(g.centre_px.x, 0);
  EXPECT_GT(g.centre_px.y, 0);
}

// A 220 x 70 mm blister pack lying flat at any yaw: 70 mm across its long
// edge fits the stroke, but 2.5 degrees off that edge it is 79.5 mm, so the
// directions tried must include the outline's edges, not only a grid.
TEST(Oracle, FindsTheNarrowestExtentAtAnyYaw) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    auto cell = alone("toothbrush_pack", "table", seed);
    sim::OraclePlanner oracle(*cell);
    const PlanResult r = oracle.plan(paper_plan(), cell->capture(), 0);
    ASSERT_TRUE(r.ok()) << "seed " << seed << ": " << r.reason;
    EXPECT_NEAR(r.grasps[0].opening_m, 0.070, 0.003) << "seed " << seed;
  }
}

TEST(Oracle, OffersNothingWiderThanTheStroke) {
  // A composition book lies on its 190 x 250 mm face: no closing direction fits.
  auto cell = alone("composition_book", "table", 1);
  sim::OraclePlanner oracle(*cell);
  const PlanResult r = oracle.plan(paper_plan(), cell->capture(), 0);
  EXPECT_EQ(r.status, PlanStatus::kEverythingFiltered) << r.reason;
  EXPECT_NE(r.reason.find("wider than the stroke"), std::string::npos) << r.reason;
}

TEST(Oracle, HighestObjectFirstAndNoFingerOnANeighbour) {
  sim::SceneGenConfig c;
  c.environment = "bin";
  c.arrangement = sim::Arrangement::kClutter;
  c.objects = 8;
  c.pool = {"soap_bar", "baseball", "deodorant_stick", "dry_erase_eraser", "flashlight", "water_bottle",
            "spray_can", "glue_sticks"};
  auto cell = sim::generate_scene(c, catalog(), 4, {});
  sim::OraclePlanner oracle(*cell);
  const PlanResult r = oracle.plan(paper_plan(), cell->capture(), 0);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.reason.find("blocked"), std::string::npos) << r.reason;  // free grasps only
  for (std::size_t i = 1; i < r.grasps.size(); ++i) {
    EXPECT_GE(r.grasps[i - 1].score, r.grasps[i].score);  // the objects' tops
    EXPECT_LE(r.grasps[i].centre_world_m.z(), r.grasps[i].score + 1e-9);  // its top between the fingers
  }
  // Its first grasp goes down without touching anything before the fingers
  // are around the object.
  trial::Cell cc = cell->cell();
  cc.planner = &oracle;
  const trial::AttemptRecord a = trial::run_attempt(cc, {paper_plan(), 1, "oracle", {}, 0.0}, oracle_attempt(), 1);
  EXPECT_NE(a.outcome, trial::Outcome::kCollision) << a.reason;
  EXPECT_NE(a.outcome, trial::Outcome::kNoGrasp) << a.reason;
}

// Where the pads at the centre of mass would land on a neighbour, the
// oracle grasps the object's top instead: shallower, and free.
TEST(Oracle, GraspsShallowerWhereTheNeighboursLeaveNoRoomLower) {
  sim::SceneGenConfig c;
  c.environment = "bin";
  c.arrangement = sim::Arrangement::kClutter;
  c.objects = 12;
  c.pool = {"banana", "baseball", "bottle_brush", "brush", "deodorant_stick", "dry_erase_eraser", "flashlight",
            "foil_roll", "light_bulb", "screwdriver", "soap_bar", "spray_can", "stapler", "toothbrush_pack",
            "toy_car", "water_bottle"};
  auto cell = sim::generate_scene(c, catalog(), 9, {});  // a pile where it matters (seeds 1-12 tried: 5 of them)
  sim::OracleConfig deep;
  deep.shallower = false;
  sim::OraclePlanner deep_oracle(*cell, deep), oracle(*cell);
  PlanConfig plan = paper_plan();
  plan.top_n = 100;  // every object's grasp, so that the counts cover them all
  const auto frame = cell->capture();
  const PlanResult a = deep_oracle.plan(plan, frame, 0);
  const PlanResult b = oracle.plan(plan, frame, 0);
  ASSERT_EQ(a.counts.candidates, b.counts.candidates);
  const int free_deep = a.counts.candidates - a.counts.rejected_candidates;
  const int free_any = b.counts.candidates - b.counts.rejected_candidates;
  EXPECT_GT(free_any, free_deep) << a.reason << "\n" << b.reason;
  // The shallower ones still hold the attempt's minimum depth and the fingers' reach.
  for (const Grasp& g : b.grasps) {
    EXPECT_GE(g.finger_depth_m, 0.015 - 1e-9);
    EXPECT_LE(g.finger_depth_m, 0.04 + 1e-9);
  }
}

// A foil roll (298 x 52 mm, 0.45 kg) with a soap bar 12 mm beside its
// middle: the fingers at its centre of mass would land on the soap, so the
// oracle grasps the roll further along, where it is as wide, and lifts it.
TEST(Oracle, GraspsALongObjectAwayFromItsCentreWhereANeighbourIsInTheWay) {
  sim::SceneSpec spec;
  spec.environment = "table";
  spec.objects = {{"foil_roll", "foil_roll_00", {0.45, 0.0, 0.03}, Eigen::Quaterniond::Identity()},
                  {"soap_bar", "soap_bar_01", {0.45, 0.068, 0.02}, Eigen::Quaterniond::Identity()}};
  sim::TrialCell cell(spec, catalog(), {});
  cell.wait(1.0);
  const int roll = cell.object_bodies()[0];
  const Eigen::Vector2d com(cell.data()->xipos[3 * roll], cell.data()->xipos[3 * roll + 1]);
  PlanConfig plan = paper_plan();
  plan.top_n = 100;
  const auto frame = cell.capture();
  auto roll_grasp = [&](const PlanResult& r) -> const Grasp* {
    for (const Grasp& g : r.grasps)
      if (cell.object_near(g.centre_world_m) == "foil_roll_00") return &g;
    return nullptr;
  };
  sim::OracleConfig centred;
  centred.max_offset_m = 0.0;
  const PlanResult a = sim::OraclePlanner(cell, centred).plan(plan, frame, 0);
  EXPECT_NE(a.reason.find("foil_roll_00: a finger on soap_bar_01"), std::string::npos) << a.reason;
  // Blocked by each other there, both are offered as pushes, the higher roll first.
  ASSERT_EQ(a.grasps.size(), 2u) << a.reason;
  EXPECT_EQ(cell.object_near(a.grasps[0].centre_world_m), "foil_roll_00");
  EXPECT_EQ(cell.object_near(a.grasps[1].centre_world_m), "soap_bar_01");
  EXPECT_TRUE(a.grasps[0].push);
  EXPECT_TRUE(a.grasps[1].push);
  sim::OracleConfig along;
  along.max_offset_m = 0.06;
  sim::OraclePlanner oracle(cell, along);
  const PlanResult b = oracle.plan(plan, frame, 0);
  const Grasp* g = roll_grasp(b);
  ASSERT_NE(g, nullptr) << b.reason;
  EXPECT_EQ(b.reason.find("blocked"), std::string::npos) << b.reason;
  EXPECT_FALSE(g->push);
  EXPECT_NEAR(g->opening_m, 0.052, 0.003);
  EXPECT_NEAR(std::abs(g->closing_world.y()), 1.0, 0.05);  // across the roll
  const double off = (g->centre_world_m.head<2>() - com).norm();
  EXPECT_GE(off, 0.04);
  EXPECT_LE(off, 0.06 + 1e-9);
  trial::Cell c = cell.cell();
  c.planner = &oracle;
  const trial::AttemptRecord r = trial::run_attempt(c, {paper_plan(), 1, "oracle", {}, 0.0}, oracle_attempt(), 1);
  EXPECT_EQ(r.outcome, trial::Outcome::kSuccess) << trial::to_string(r.outcome) << " " << r.reason;
  EXPECT_EQ(r.object, "foil_roll_00");
}

// A foil roll (52 mm square section, 0.45 kg) stood on its edge between two
// 40 mm crayon boxes that hold it there: a diamond 73.5 mm wide at its
// middle. The boxes leave the fingers no room beside its middle, only above
// the boxes, where the pads would close on the diamond's upper faces, 45
// degrees, steeper than the pads' friction (1.0) holds against the squeeze:
// the oracle does not offer that grasp as a free one. With the check off it
// does, and the roll slips out of it.
TEST(Oracle, RefusesPadsOnSidesLeaningInMoreThanTheirFrictionHolds) {
  const Eigen::Quaterniond on_edge(Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitX()));
  sim::SceneSpec spec;
  spec.environment = "table";
  spec.objects = {{"foil_roll", "foil_roll_00", {0.45, 0.0, 0.0368}, on_edge},
                  {"crayon_box", "crayon_box_01", {0.45, 0.091, 0.02}, Eigen::Quaterniond::Identity()},
                  {"crayon_box", "crayon_box_02", {0.45, -0.091, 0.02}, Eigen::Quaterniond::Identity()}};
  sim::TrialCell cell(spec, catalog(), {});
  cell.wait(1.0);
  const int roll = cell.object_bodies()[0];
  const double com_z = cell.data()->xipos[3 * roll + 2];
  ASSERT_GT(com_z, 0.033);  // still on its edge, held by the boxes
  PlanConfig plan = paper_plan();
  plan.top_n = 100;
  const auto frame = cell.capture();
  const trial::AttemptConfig attempt = oracle_attempt();
  auto tips_z = [&](const Grasp& g) { return g.centre_world_m.z() - g.finger_depth_m - attempt.tip_below_tcp_m; };

  sim::OracleConfig unchecked;
  unchecked.pad_friction = 3.0;  // any slope holds
  sim::OraclePlanner loose(cell, unchecked);
  const PlanResult a = loose.plan(plan, frame, 0);
  ASSERT_TRUE(a.ok()) << a.reason;
  ASSERT_EQ(a.grasps.size(), 1u) << a.reason;  // the boxes are wider than the stroke every way
  EXPECT_FALSE(a.grasps[0].push) << a.reason;
  EXPECT_GT(tips_z(a.grasps[0]), com_z + 0.005);  // the pads on its upper faces

  const PlanResult b = sim::OraclePlanner(cell).plan(plan, frame, 0);
  for (const Grasp& g : b.grasps) EXPECT_TRUE(g.push) << b.reason;
  EXPECT_NE(b.reason.find("foil_roll_00"), std::string::npos) << b.reason;

  trial::Cell c = cell.cell();
  c.planner = &loose;
  const trial::AttemptRecord r = trial::run_attempt(c, {paper_plan(), 1, "oracle", {}, 0.0}, attempt, 1);
  EXPECT_EQ(r.outcome, trial::Outcome::kSlipped) << trial::to_string(r.outcome) << " " << r.reason;
  EXPECT_EQ(r.target, "foil_roll_00");
}

// A standing 21 cm water bottle, gripped 40 mm below its cap, hangs 17 cm
// below the fingers: the carry to the drop box keeps it over the bin's rim
// (a joint move from the lift straight home descended on the way and knocked
// it out of the fingers on the rim), and a picked bottle leaves the drop box
// (standing in it, 9 cm out of the box, the next one landed on it).
TEST(Oracle, CarriesStandingBottlesOverTheBinsRimIntoAnEmptyDropBox) {
  sim::SceneSpec spec;
  spec.environment = "bin";
  spec.objects = {{"water_bottle", "water_bottle_00", {0.332, -0.164, 0.095}, Eigen::Quaterniond::Identity()},
                  {"water_bottle", "water_bottle_01", {0.50, 0.10, 0.095}, Eigen::Quaterniond::Identity()}};
  sim::TrialCell cell(spec, catalog(), {});
  cell.wait(1.0);
  const mjModel* m = cell.model();
  const mjData* d = cell.data();
  std::set<int> bottles;
  for (int b : cell.object_bodies()) {
    bottles.insert(b);
    ASSERT_GT(d->xipos[3 * b + 2], 0.085);  // standing
  }
  bool rim = false;  // a lifted bottle touched the bin
  cell.set_step_hook([&] {
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& k = d->contact[i];
      for (const auto& [mine, other] : {std::pair(k.geom1, k.geom2), std::pair(k.geom2, k.geom1)}) {
        const int b = m->geom_bodyid[mine];
        if (bottles.count(b) && d->xipos[3 * b + 2] > 0.15 && std::hypot(d->xipos[3 * b], d->xipos[3 * b + 1]) < 1.2 &&
            !cell.robot_geom(other) && cell.geom_object(other) < 0)
          rim = true;
      }
    }
  });
  sim::OraclePlanner oracle(cell);
  trial::Cell c = cell.cell();
  c.planner = &oracle;
  for (int attempt = 1; attempt <= 2; ++attempt) {
    const trial::AttemptRecord r =
        trial::run_attempt(c, {paper_plan(), 1, "oracle", {}, 0.0}, oracle_attempt(), attempt);
    EXPECT_EQ(r.outcome, trial::Outcome::kSuccess) << attempt << ": " << trial::to_string(r.outcome) << " " << r.reason;
    EXPECT_EQ(r.reason, "") << attempt;  // in the drop box, not beside it
    for (const trial::ObjectView& v : cell.objects())
      if (v.name == r.object) {
        EXPECT_FALSE(v.in_drop_box);  // taken out
        EXPECT_GT(v.position_m.head<2>().norm(), 2.0);
      }
  }
  EXPECT_FALSE(rim);
  cell.wait(0.5);
  EXPECT_EQ(cell.out_of_play(), 2);  // both at rest on the ground, far away
  EXPECT_THROW(cell.take_out("water_bottle_02"), std::invalid_argument);
}

TEST(Oracle, ConfigIsValidated) {
  sim::OracleConfig c;
  c.angles = 2;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.finger_outer_m = 0.01;  // inside the stroke
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

// GDI on the true segmentation proposes one cluster per object it sees,
// and its best grasp lies on one of them.
TEST(TrueSegmentation, OneClusterPerVisibleObject) {
  sim::SceneGenConfig c;
  c.environment = "table";
  c.arrangement = sim::Arrangement::kSeparated;
  c.objects = 3;
  c.pool = {"soap_bar", "water_bottle", "baseball"};
  auto cell = sim::generate_scene(c, catalog(), 4, {});
  sim::TrueSegmentationPlanner planner(*cell);
  PlanConfig config = trial::method_from_string("gdi_share_true_segmentation")->configure(paper_plan());
  const PlanResult r = planner.plan(config, cell->capture(), 0);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.counts.candidates, 3) << r.reason;
  EXPECT_EQ(r.stages.candidates.size(), 3u);
  EXPECT_TRUE(r.stages.samples.empty());  // stages 1-4 did not run
  const std::string target = cell->object_near(r.grasps[0].centre_world_m);
  EXPECT_FALSE(target.empty());
  // One object alone: one cluster, on it.
  sim::SceneGenConfig none = c;
  none.objects = 1;
  none.pool = {"soap_bar"};
  auto one = sim::generate_scene(none, catalog(), 4, {});
  sim::TrueSegmentationPlanner single(*one);
  const PlanResult s = single.plan(config, one->capture(), 0);
  ASSERT_TRUE(s.ok()) << s.reason;
  EXPECT_EQ(s.counts.candidates, 1);
  EXPECT_EQ(one->object_near(s.grasps[0].centre_world_m).rfind("soap_bar", 0), 0u);
}

// GDI's execution of the oracle's grasp: the fingertips as deep as the
// gripper reaches below the top (here the floor's clearance stops them), not
// with the pads at the centre of mass: a 33 mm soap bar lying flat.
TEST(Oracle, WithGdisPadHeightTheFingertipsGoAsDeepAsTheyAreFree) {
  auto cell = alone("soap_bar", "table", 3);
  sim::OracleConfig own;
  sim::OracleConfig gdi = own;
  gdi.pads_at_centre_of_mass = false;
  gdi.open_fully = true;
  const PlanResult a = sim::OraclePlanner(*cell, own).plan(paper_plan(), cell->capture(), 0);
  const PlanResult b = sim::OraclePlanner(*cell, gdi).plan(paper_plan(), cell->capture(), 0);
  ASSERT_TRUE(a.ok() && b.ok()) << a.reason << " / " << b.reason;
  const double top = a.grasps[0].centre_world_m.z();
  EXPECT_NEAR(a.grasps[0].finger_depth_m, own.min_finger_depth_m, 1e-9);  // its centre is less than 15 mm down
  EXPECT_NEAR(b.grasps[0].finger_depth_m, top - own.floor_clearance_m, 1e-9);  // down to the floor's clearance
  EXPECT_NEAR(a.grasps[0].opening_m, b.grasps[0].opening_m, 1e-9);  // the same grasp
}

// The oracle's execution of another planner's grasp: the pads at the true
// centre of mass's height of the object under the palm point, within the
// fingers' reach; a grasp over nothing keeps its own depth.
TEST(CentreOfMassPads, PutsThePadsAtTheCentreOfMassOfTheObjectUnderThePalm) {
  auto cell = alone("soap_bar", "table", 3);  // lying flat: its centre of mass 16 mm under its 33 mm top
  struct Fixed final : trial::GraspPlanner {
    PlanResult result;
    PlanResult plan(const PlanConfig&, const trial::DepthFrame&, std::uint64_t) override { return result; }
  } fixed;
  const int body = cell->object_bodies()[0];
  const Eigen::Vector3d com(cell->data()->xipos[3 * body], cell->data()->xipos[3 * body + 1],
                            cell->data()->xipos[3 * body + 2]);
  Grasp on;
  on.centre_world_m = Eigen::Vector3d(com.x(), com.y(), 0.033);
  on.finger_depth_m = 0.03;
  Grasp off = on;
  off.centre_world_m = Eigen::Vector3d(com.x() + 0.3, com.y(), 0.0);
  fixed.result.grasps = {on, off};
  sim::OracleConfig oc;
  sim::CentreOfMassPads pads(*cell, oc, &fixed);
  const PlanResult r = pads.plan(paper_plan(), cell->capture(), 0);
  ASSERT_EQ(r.grasps.size(), 2u);
  // TCP at the centre of mass less the pads' height above it, at least 15 mm under the top.
  const double tcp_z = std::max(std::min(com.z() + oc.tip_below_tcp_m, 0.033 - oc.min_finger_depth_m), 0.033 - 0.04);
  EXPECT_NEAR(r.grasps[0].finger_depth_m, 0.033 - tcp_z, 1e-9);
  EXPECT_NEAR(r.grasps[0].finger_depth_m, oc.min_finger_depth_m, 1e-9);  // a 33 mm soap: its centre is above 15 mm down
  EXPECT_DOUBLE_EQ(r.grasps[1].finger_depth_m, 0.03);
  // No deeper than the planner found the fingers free.
  fixed.result.grasps = {on};
  fixed.result.grasps[0].finger_depth_m = 0.0;  // GDI's "no depth known": the attempt's minimum
  EXPECT_NEAR(pads.plan(paper_plan(), cell->capture(), 0).grasps[0].finger_depth_m, oc.min_finger_depth_m, 1e-12);
  // The opening the object needs about the palm point: across the soap's
  // 60 mm where the oracle closes on it, centred; 20 mm off centre, 40 mm more.
  const PlanResult o = sim::OraclePlanner(*cell).plan(paper_plan(), cell->capture(), 0);
  ASSERT_TRUE(o.ok()) << o.reason;
  Grasp across = o.grasps[0];
  across.opening_m = 0.0;
  fixed.result.grasps = {across};
  EXPECT_NEAR(pads.plan(paper_plan(), cell->capture(), 0).grasps[0].opening_m, 0.060, 0.004);
  across.centre_world_m += 0.02 * across.closing_world;
  fixed.result.grasps = {across};
  EXPECT_NEAR(pads.plan(paper_plan(), cell->capture(), 0).grasps[0].opening_m, 0.100, 0.004);
  EXPECT_NEAR(sim::tcp_z_for_pads_at(0.10, 0.20, 0.04, 0.0, oc), 0.16, 1e-12);  // reach: 40 mm under the top
  EXPECT_NEAR(sim::tcp_z_for_pads_at(0.19, 0.20, 0.04, 0.0, oc), 0.185, 1e-12);  // at least 15 mm under it
  EXPECT_NEAR(sim::tcp_z_for_pads_at(0.15, 0.17, 0.04, 0.0, oc), 0.155, 1e-12);  // the centre + 6 mm
  EXPECT_NEAR(sim::tcp_z_for_pads_at(-0.1, 0.01, 0.04, 0.0, oc), oc.floor_clearance_m, 1e-12);
}

// Draw 0 is the nominal cell; draw k the same variation wherever it is
// drawn, within the declared ranges; vary() scales the model as built, keeps
// the state and hands the planner the camera pose off by the error.
TEST(CellVariation, DrawsWithinTheDeclaredRangesAndVariesTheCell) {
  sim::CellUncertainty u;
  const sim::CellVariation none = u.variation();
  EXPECT_EQ(none.friction_scale, 1.0);
  EXPECT_TRUE(none.camera_error.isApprox(Eigen::Isometry3d::Identity()));
  std::set<double> frictions;
  for (int k = 1; k <= 50; ++k) {
    u.draw = k;
    const sim::CellVariation v = u.variation();
    EXPECT_GE(v.friction_scale, 0.7);
    EXPECT_LE(v.friction_scale, 1.3);
    EXPECT_GE(v.mass_scale, 0.8);
    EXPECT_LE(v.mass_scale, 1.2);
    EXPECT_GE(v.noise_scale, 0.7);
    EXPECT_LE(v.noise_scale, 1.3);
    EXPECT_LE(v.camera_error.translation().cwiseAbs().maxCoeff(), 0.003);
    EXPECT_LE(Eigen::AngleAxisd(v.camera_error.linear()).angle(), 1.0 * M_PI / 180.0 + 1e-12);
    EXPECT_EQ(u.variation().text(), v.text());  // the same draw again
    frictions.insert(v.friction_scale);
  }
  EXPECT_EQ(frictions.size(), 50u);
  u.friction = 1.5;
  EXPECT_THROW(u.variation(), std::invalid_argument);

  auto cell = alone("soap_bar", "table", 3);
  const int body = cell->object_bodies()[0];
  const double mass = cell->model()->body_mass[body];
  const double friction = cell->model()->geom_friction[0];
  const std::vector<double> qpos(cell->data()->qpos, cell->data()->qpos + cell->model()->nq);
  sim::CellVariation v;
  v.friction_scale = 1.2;
  v.mass_scale = 0.9;
  v.camera_error.translation() = Eigen::Vector3d(0.002, 0, 0);
  cell->vary(v);
  cell->vary(v);  // from the model as built, not twice
  EXPECT_DOUBLE_EQ(cell->model()->body_mass[body], 0.9 * mass);
  EXPECT_DOUBLE_EQ(cell->model()->geom_friction[0], 1.2 * friction);
  EXPECT_EQ(std::vector<double>(cell->data()->qpos, cell->data()->qpos + cell->model()->nq), qpos);
  const trial::DepthFrame f = cell->capture();
  // The error in the camera's frame: its optical centre 2 mm off, along its own x.
  EXPECT_NEAR((f.camera.X_world_camera.translation() - cell->kinect_model().X_world_camera.translation()).norm(), 0.002,
              1e-12);
  EXPECT_NEAR((cell->kinect_model().X_world_camera.inverse() * f.camera.X_world_camera).translation().x(), 0.002, 1e-12);
  cell->vary({});
  EXPECT_DOUBLE_EQ(cell->model()->body_mass[body], mass);
  sim::CellVariation bad;
  bad.mass_scale = 0.0;
  EXPECT_THROW(cell->vary(bad), std::invalid_argument);
}

// Where the sampled poses went: every pose on an object is counted once,
// under stage 2's verdict on it, and every object seen is listed with its
// height (issue 39 item 5).
TEST(SampleCensus, CountsEachObjectsPosesByStageTwosVerdict) {
  sim::SceneGenConfig c;
  c.environment = "table";
  c.arrangement = sim::Arrangement::kSeparated;
  c.objects = 3;
  c.pool = {"soap_bar", "water_bottle", "baseball"};
  auto cell = sim::generate_scene(c, catalog(), 4, {});
  const trial::DepthFrame frame = cell->capture();
  PlanConfig config = trial::method_from_string("gdi_share")->configure(paper_plan());
  const PlanResult r = plan(config, PlanInput{frame.depth, frame.camera, frame.roi}, 5);
  ASSERT_TRUE(r.ok()) << r.reason;
  const std::vector<trial::ObjectSamples> census = sim::sample_census(*cell, frame, r);
  ASSERT_EQ(census.size(), 3u);
  int kept = 0, on_objects = 0, grasps = 0;
  for (const trial::ObjectSamples& o : census) {
    SCOPED_TRACE(o.object);
    EXPECT_GT(o.pixels, 100);
    EXPECT_GT(o.sampled, 0);
    EXPECT_EQ(o.kept + o.centre_invalid + o.below_margin + o.end_invalid + o.ends_differ, o.sampled);
    kept += o.kept;
    on_objects += o.sampled;
    grasps += o.grasps;
    if (o.object.rfind("water_bottle", 0) == 0) {
      EXPECT_GT(o.top_m, 0.15);  // standing, 21 cm
    }
    if (o.object.rfind("soap_bar", 0) == 0) {
      EXPECT_NEAR(o.top_m, 0.033, 0.005);
    }
  }
  // The floor between them holds the rest of the samples; the survivors are on objects.
  EXPECT_LT(on_objects, r.counts.sampled);
  EXPECT_LE(kept, r.counts.survivors);
  EXPECT_GE(kept, r.counts.survivors * 9 / 10);
  EXPECT_EQ(grasps, static_cast<int>(r.grasps.size()));
  // A plan without samples (the oracle's) has no census.
  sim::OraclePlanner oracle(*cell);
  EXPECT_TRUE(sim::sample_census(*cell, frame, oracle.plan(paper_plan(), frame, 0)).empty());
}

}  // namespace
}  // namespace binpick
