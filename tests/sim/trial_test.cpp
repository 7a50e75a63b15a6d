// Clear-the-bin runs in the simulated cell, end to end: scene generation, the
// attempt on MuJoCo, the runner on threads.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <algorithm>

#include "binpick/objects/catalog.hpp"
#include "binpick/objects/mesh.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/trial_cell.hpp"
#include "binpick/bench/experiment.hpp"
#include "binpick/driver/arm.hpp"
#include "binpick/driver/urscript.hpp"

namespace binpick {
namespace {

const objects::Catalog& catalog() {
  static const objects::Catalog c = objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  return c;
}

// Objects the 2F-85 holds well from above (see the pick test of every object
// in the README).
const std::vector<std::string> kEasy = {"soap_bar", "baseball", "deodorant_stick", "dry_erase_eraser", "flashlight"};

bench::Experiment separated_three() {
  bench::Experiment e;
  e.name = "test_separated_3";
  e.scene.environment = "table";
  e.scene.arrangement = sim::Arrangement::kSeparated;
  e.scene.objects = 3;
  e.scene.pool = kEasy;
  e.k.per_object = true;
  e.plan.gripper.max_finger_depth_m = 0.04;
  e.seed = 11;
  return e;
}

TEST(SceneGeneration, ObjectsStartInTheTaskSpaceApartAndAtRest) {
  for (const auto arrangement : {sim::Arrangement::kClutter, sim::Arrangement::kSeparated}) {
    sim::SceneGenConfig c;
    c.environment = "bin";
    c.arrangement = arrangement;
    c.objects = 6;
    c.pool = kEasy;
    auto cell = sim::generate_scene(c, catalog(), 5, {});
    int in = 0;
    for (const auto& v : cell->objects()) in += v.in_task_space;
    EXPECT_EQ(in, 6) << sim::to_string(arrangement);
    EXPECT_EQ(cell->penetrations(0.005), "") << sim::to_string(arrangement);
    EXPECT_LT(cell->max_object_speed(), 0.02) << sim::to_string(arrangement);
    EXPECT_EQ(cell->failure(), "");
  }
}

// How many objects touch another, and the least distance of any object's
// mesh from the task-space's edges (the bin's inner walls).
struct Separation {
  int touching = 0;
  double nearest_wall_m = 1e9;
};
Separation separation(const sim::TrialCell& cell) {
  const mjModel* m = cell.model();
  const mjData* d = cell.data();
  std::vector<char> touches(cell.object_bodies().size(), 0);
  for (int i = 0; i < d->ncon; ++i) {
    const int a = cell.geom_object(d->contact[i].geom1), b = cell.geom_object(d->contact[i].geom2);
    if (a >= 0 && b >= 0 && a != b) touches[static_cast<std::size_t>(a)] = touches[static_cast<std::size_t>(b)] = 1;
  }
  Separation s;
  for (const char t : touches) s.touching += t;
  const trial::Workspace& ws = cell.workspace();
  for (int g = 0; g < m->ngeom; ++g) {
    if (cell.geom_object(g) < 0 || m->geom_type[g] != mjGEOM_MESH) continue;
    const int mesh = m->geom_dataid[g];
    for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
      const float* x = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
      const Eigen::Vector3d w = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g) + R * Eigen::Vector3d(x[0], x[1], x[2]);
      const Eigen::Vector2d off = (w.head<2>() - ws.task_centre_m.head<2>()).cwiseAbs();
      s.nearest_wall_m = std::min(s.nearest_wall_m, (ws.task_half_extent_m - off).minCoeff());
    }
  }
  return s;
}

// The experiments' pool, as the shipped experiment files name it.
std::vector<std::string> experiments_pool() {
  return bench::read_experiment(bench::experiment_path("table2_1_separated_red_8")).scene.pool;
}

// Every shipped experiment reads and draws from one pool, named object by
// object (the oracle's isolation table decides it, not a formula): the 16
// the oracle picks alone in every pose, none thinner than the paper's 25 mm
// depth margin, which every experiment keeps, and not the tennis ball can
// (picked alone, but in the scenes the fingers of its neighbours' grasps and
// the arm's wrist meet it; README, "Objects").
TEST(SceneGeneration, TheExperimentsDrawFromOnePoolAboveTheDepthMargin) {
  const std::vector<std::string> pool = experiments_pool();
  EXPECT_EQ(pool.size(), 16u);
  EXPECT_EQ(std::find(pool.begin(), pool.end(), "tennis_ball_can"), pool.end());
  const std::vector<std::string> names = bench::experiment_names();
  EXPECT_EQ(names.size(), 10u);
  for (const std::string& name : names) {
    const bench::Experiment e = bench::read_experiment(bench::experiment_path(name));
    EXPECT_EQ(e.scene.pool, pool) << name;
    EXPECT_DOUBLE_EQ(e.plan.filter.depth_margin_m, 0.025) << name;
    const auto drawn = sim::resolve_pool(e.scene, catalog());
    EXPECT_EQ(drawn.size(), pool.size()) << name;
    for (const objects::CatalogEntry* entry : drawn)
      EXPECT_GE(entry->dimensions_m.minCoeff(), e.plan.filter.depth_margin_m) << name << ": " << entry->name;
  }
}

// A separated scene in the bin drawn from the experiments' pool.
sim::SceneGenConfig separated_pool_in_bin(int objects) {
  sim::SceneGenConfig c;
  c.environment = "bin";
  c.arrangement = sim::Arrangement::kSeparated;
  c.objects = objects;
  c.pool = experiments_pool();
  return c;
}

// The footprints' gaps of two erasers lying 0.20 m apart (centre to
// centre, along their 130 mm length): the gap between their hulls and to the
// walls is what their meshes give.
TEST(SceneSeparation, TwoErasersAreTheirMeshesApart) {
  const objects::CatalogEntry* e = catalog().find("dry_erase_eraser");
  ASSERT_NE(e, nullptr);
  double lo = 1e9, hi = -1e9, bottom = 1e9;
  for (const auto& file : e->collision_files)
    for (const auto& v : objects::read_obj(catalog().folder + "/" + file).vertices) {
      lo = std::min(lo, v.x());
      hi = std::max(hi, v.x());
      bottom = std::min(bottom, v.z());
    }
  sim::SceneSpec spec;
  spec.environment = "bin";
  spec.objects = {{"dry_erase_eraser", "a", Eigen::Vector3d(0.35, 0.0, 0.001 - bottom), Eigen::Quaterniond::Identity()},
                  {"dry_erase_eraser", "b", Eigen::Vector3d(0.55, 0.0, 0.001 - bottom), Eigen::Quaterniond::Identity()}};
  const sim::TrialCell cell(spec, catalog(), {});
  const trial::SceneLayout s = sim::measure_separation(cell);
  EXPECT_NEAR(s.min_gap_m, 0.20 - (hi - lo), 1e-5);
  EXPECT_NEAR(s.median_gap_m, s.min_gap_m, 1e-12);
  EXPECT_NEAR(s.min_wall_m, std::min(0.35 + lo - 0.25, 0.65 - 0.55 - hi), 1e-5);
  // One across the other, 10 cm above it: seen from above they overlap.
  spec.objects[1].position_m = Eigen::Vector3d(0.35, 0.0, 0.101 - bottom);
  spec.objects[1].orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI_2, Eigen::Vector3d::UnitZ()));
  const sim::TrialCell crossed(spec, catalog(), {});
  EXPECT_EQ(sim::measure_separation(crossed).min_gap_m, 0.0);
}

// Separated, strict (the default): the pool's objects stand a finger and the
// paper's 2 cm apart and inside the walls once settled, as measured;
// crowded (the old rule), 15 in the bin touch; strict cannot stand 15 and
// says so.
TEST(SceneGeneration, StrictlySeparatedObjectsKeepTheirGapAsMeasured) {
  sim::SceneGenConfig c = separated_pool_in_bin(8);
  ASSERT_EQ(c.separation, sim::Separation::kStrict);
  ASSERT_DOUBLE_EQ(c.min_gap_m, 0.032);
  ASSERT_DOUBLE_EQ(c.wall_gap_m, 0.032);
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto cell = sim::generate_scene(c, catalog(), seed, {});
    EXPECT_EQ(cell->objects().size(), 8u) << seed;
    EXPECT_GT(separation(*cell).nearest_wall_m, 0.032 - 0.003) << seed;
    // MuJoCo's own narrow phase, every object's geoms given a 29 mm margin:
    // no two objects come within it (in 3D, which their footprints' gap bounds).
    mjModel* m = cell->model();
    mjData* d = cell->data();
    for (int g = 0; g < m->ngeom; ++g)
      if (cell->geom_object(g) >= 0) m->geom_margin[g] = 0.032 - 0.003;
    mj_collision(m, d);
    int near = 0;
    for (int i = 0; i < d->ncon; ++i) {
      const int a = cell->geom_object(d->contact[i].geom1), b = cell->geom_object(d->contact[i].geom2);
      near += a >= 0 && b >= 0 && a != b;
    }
    EXPECT_EQ(near, 0) << seed;
    EXPECT_GE(sim::measure_separation(*cell).min_gap_m, 0.032 - 0.003) << seed;
  }
  c.objects = 15;
  c.separation = sim::Separation::kCrowded;
  c.min_gap_m = 0.02;
  c.wall_gap_m = 0.005;
  double least = 1.0;
  for (std::uint64_t seed : {1, 2, 3}) least = std::min(least, sim::measure_separation(*sim::generate_scene(c, catalog(), seed, {})).min_gap_m);
  EXPECT_LT(least, 0.005);
  c.separation = sim::Separation::kStrict;
  try {
    sim::generate_scene(c, catalog(), 1, {});
    ADD_FAILURE() << "15 objects stood 20 mm apart";
  } catch (const sim::SceneError& x) {
    EXPECT_NE(std::string(x.what()).find("cannot stand 15 objects 20 mm apart"), std::string::npos) << x.what();
  }
  c.min_gap_m = 0.2;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

// Crowded (the old rule): 15 of the pool's objects in the bin placed
// largest first, few touch (the old order, smallest and largest at random,
// had 31 % touching on the Table II scenes; seeds 1-30 now 10 %, most scenes
// none and a few, whose footprints had to shrink, up to 10); asked to keep
// 30 mm from the walls, they do (less what they slide while settling).
TEST(SceneGeneration, SeparatedObjectsArePlacedLargestFirstAndKeepOffTheWalls) {
  sim::SceneGenConfig c = separated_pool_in_bin(15);
  c.separation = sim::Separation::kCrowded;
  c.min_gap_m = 0.02;
  c.wall_gap_m = 0.005;
  int touching = 0, objects = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    touching += separation(*sim::generate_scene(c, catalog(), seed, {})).touching;
    objects += c.objects;
  }
  EXPECT_LE(touching, objects / 5) << touching << " of " << objects << " touch a neighbour";
  c.objects = 8;
  c.wall_gap_m = 0.03;
  for (std::uint64_t seed : {1, 2}) EXPECT_GT(separation(*sim::generate_scene(c, catalog(), seed, {})).nearest_wall_m, 0.025) << seed;
  c.wall_gap_m = 0.2;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

// The arm checked against the cell before it moves. In the corner nearest
// the base on the shoulder's side, 0.30 m up, the joint solution nearest the
// ready pose (by joint distance) swings the shoulder round and puts the
// upper arm through the bin's near wall (results at 61be78a: "upper_arm_link_1
// on bin", 0.35 m above the grasp); the arm keeps its shoulder's branch
// instead (robot::ordered_solutions), clear of the bin. A gripper in a wall
// has no clear solution. The objects are not the cell's (a real cell's model
// does not know them), and asking leaves the simulation as it was.
int robot_in_environment(const sim::TrialCell& cell) {
  int n = 0;
  for (int i = 0; i < cell.data()->ncon; ++i) {
    const mjContact& c = cell.data()->contact[i];
    const bool r1 = cell.robot_geom(c.geom1), r2 = cell.robot_geom(c.geom2);
    const bool e1 = !r1 && cell.geom_object(c.geom1) < 0, e2 = !r2 && cell.geom_object(c.geom2) < 0;
    n += ((r1 && e2) || (r2 && e1)) && c.dist < 0;
  }
  return n;
}

TEST(TrialCell, TheArmMovesByAJointSolutionClearOfTheBin) {
  sim::SceneGenConfig c;
  c.environment = "bin";
  c.objects = 3;
  c.pool = kEasy;
  auto cell = sim::generate_scene(c, catalog(), 4, {});
  auto down_at = [](double x, double y, double z, double yaw) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    X.translation() = Eigen::Vector3d(x, y, z);
    return X;
  };
  const std::vector<double> before(cell->data()->qpos, cell->data()->qpos + cell->model()->nq);
  EXPECT_EQ(cell->meets_cell(down_at(0.45, 0.0, 0.03, 0.3)), "");
  const std::string fingers = cell->meets_cell(down_at(0.262, 0.0, 0.03, 0.0));
  EXPECT_EQ(fingers.find("gripper_palm"), 0u) << fingers;  // the deepest: the palm, over the fingers
  EXPECT_NE(fingers.find("bin_wall_near"), std::string::npos) << fingers;
  // Where an object is: the arm would meet the object, not the cell.
  const Eigen::Vector3d p = cell->objects()[0].position_m;
  EXPECT_EQ(cell->meets_cell(down_at(p.x(), p.y(), p.z(), 0.0)), "");
  for (int i = 0; i < cell->model()->nq; ++i) EXPECT_EQ(cell->data()->qpos[i], before[static_cast<std::size_t>(i)]) << i;

  const Eigen::Isometry3d corner = down_at(0.31, -0.24, 0.30, -0.82);
  EXPECT_EQ(cell->meets_cell(corner), "");
  const std::vector<robot::Joints> all = cell->sim_arm().solutions(corner);
  const robot::UrDh dh;
  const int branch = robot::shoulder_branch(dh, cell->sim_arm().joints());
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(robot::shoulder_branch(dh, all.front()), branch);
  ASSERT_EQ(cell->move_to(corner), trial::MotionStatus::kDone);
  EXPECT_LT((cell->tcp().translation() - corner.translation()).norm(), 0.005);
  EXPECT_EQ(robot_in_environment(*cell), 0);
  // The swung solution: the upper arm in the wall.
  const auto swung = std::find_if(all.begin(), all.end(), [&](const robot::Joints& q) {
    return robot::shoulder_branch(dh, q) == -branch && q[1] < -2.9;
  });
  ASSERT_NE(swung, all.end());
  cell->sim_arm().set_joints(*swung);
  EXPECT_GT(robot_in_environment(*cell), 0);
}

// The guarded descent moves as the real cell's driver moves it (a URScript
// speedl at 0.1 m/s, ramped at 0.5 m/s^2, the last stretch slowing), with
// the driver's own numbers; the unguarded moves at their own speed.
TEST(TrialCell, TheGuardedDescentMovesAsTheRealCellsDriverDoes) {
  const sim::TrialCellConfig sim_cell;
  const driver::ArmConfig real_cell;
  EXPECT_EQ(sim_cell.descent_speed_m_s, real_cell.descent_speed_m_s);
  EXPECT_EQ(sim_cell.descent_accel_m_s2, real_cell.descent_accel_m_s2);
  EXPECT_EQ(sim_cell.descent_slowdown_s, driver::urscript::kDescentSlowdown_s);

  sim::SceneSpec spec;
  spec.environment = "table";
  spec.objects = {{"soap_bar", "soap_bar_00", {0.45, 0.2, 0.02}, Eigen::Quaterniond::Identity()}};
  sim::TrialCell cell(spec, catalog(), {});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.45, -0.1, 0.35);
  // Descents of 0.1 and 0.2 m through nothing: they differ by 0.1 m at the
  // cruising speed; the ramp and the slowing add the same to both.
  double took[2] = {0.0, 0.0};
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(cell.move_to(X), trial::MotionStatus::kDone);
    Eigen::Isometry3d low = X;
    low.translation().z() -= 0.1 * (i + 1);
    const double t0 = cell.time_s();
    trial::ContactReport contact;
    ASSERT_EQ(cell.move_linear(low, 60.0, &contact), trial::MotionStatus::kDone) << contact.what;
    took[i] = cell.time_s() - t0;
    EXPECT_LT((cell.tcp().translation() - low.translation()).norm(), 0.002);
  }
  EXPECT_NEAR(took[1] - took[0], 0.1 / real_cell.descent_speed_m_s, 0.01);
  EXPECT_GT(took[0], 1.0);
  EXPECT_LT(took[0], 1.5);
  // The lift is not guarded: minimum jerk at its own peak speed.
  const double t1 = cell.time_s();
  ASSERT_EQ(cell.move_linear(X, std::numeric_limits<double>::infinity(), nullptr), trial::MotionStatus::kDone);
  EXPECT_NEAR(cell.time_s() - t1, 1.875 * 0.2 / sim_cell.linear_speed_m_s, 0.01);
}

// The referee names the object under a grasp's centre, not the object whose
// bounding sphere holds it: a soap bar beside a 28 cm bottle brush's middle
// lies deep inside the brush's sphere.
TEST(TrialCell, TheObjectAimedAtIsTheOneUnderThePoint) {
  sim::SceneSpec spec;
  spec.environment = "table";
  spec.objects = {{"bottle_brush", "bottle_brush_00", {0.40, 0.0, 0.03}, Eigen::Quaterniond::Identity()},
                  {"soap_bar", "soap_bar_01", {0.42, 0.065, 0.02}, Eigen::Quaterniond::Identity()}};
  sim::TrialCell cell(spec, catalog(), {});
  cell.wait(1.0);
  auto com = [&](std::size_t i) {
    const int b = cell.object_bodies()[i];
    return Eigen::Vector3d(cell.data()->xipos[3 * b], cell.data()->xipos[3 * b + 1], cell.data()->xipos[3 * b + 2]);
  };
  ASSERT_LT((com(1) - com(0)).norm(), 0.08);  // well inside the brush's sphere
  EXPECT_EQ(cell.object_near(com(0)), "bottle_brush_00");
  EXPECT_EQ(cell.object_near(com(1)), "soap_bar_01");
  EXPECT_EQ(cell.object_near(com(1) + Eigen::Vector3d(0.0, 0.0, 0.05)), "soap_bar_01");  // above it
  EXPECT_EQ(cell.object_near(com(1) + Eigen::Vector3d(0.0, 0.042, 0.0)), "soap_bar_01");  // just beside its edge
  EXPECT_EQ(cell.object_near(Eigen::Vector3d(0.60, -0.15, 0.01)), "");  // the bare table
}

TEST(SceneGeneration, TheSameSeedGivesTheSameScene) {
  sim::SceneGenConfig c;
  c.objects = 4;
  c.pool = kEasy;
  auto a = sim::generate_scene(c, catalog(), 9, {});
  auto b = sim::generate_scene(c, catalog(), 9, {});
  auto d = sim::generate_scene(c, catalog(), 10, {});
  ASSERT_EQ(a->model()->nq, b->model()->nq);
  bool differs = false;
  for (int i = 0; i < a->model()->nq; ++i) {
    EXPECT_EQ(a->data()->qpos[i], b->data()->qpos[i]) << i;
    if (i < d->model()->nq && a->data()->qpos[i] != d->data()->qpos[i]) differs = true;
  }
  EXPECT_TRUE(differs);
}

TEST(SceneGeneration, AnImpossibleRequestIsASceneError) {
  sim::SceneGenConfig c;
  c.environment = "bin";
  c.arrangement = sim::Arrangement::kSeparated;
  c.objects = 40;
  c.pool = {"foil_roll"};  // 40 rolls of 30 cm do not stand apart in 0.4 x 0.6 m
  c.max_tries = 1;
  EXPECT_THROW(sim::generate_scene(c, catalog(), 1, {}), sim::SceneError);
}

TEST(SceneGeneration, ObjectsSleepOnceTheSceneIsMadeAndTheSceneIsTheSame) {
  sim::SceneGenConfig c;
  c.objects = 4;
  c.pool = kEasy;
  sim::TrialCellConfig off;
  off.sleep.enabled = false;
  auto a = sim::generate_scene(c, catalog(), 9, {});
  auto b = sim::generate_scene(c, catalog(), 9, off);
  ASSERT_NE(a->sleep(), nullptr);
  EXPECT_EQ(b->sleep(), nullptr);
  // The scene is made without sleep either way.
  for (int i = 0; i < a->model()->nq; ++i) EXPECT_EQ(a->data()->qpos[i], b->data()->qpos[i]) << i;
  // At rest with the arm at home, every object falls asleep and the pile
  // stays put.
  a->wait(1.0);
  EXPECT_EQ(a->sleep()->asleep(), 4);
  b->wait(1.0);
  for (std::size_t i = 0; i < a->object_bodies().size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(a->data()->xipos[3 * a->object_bodies()[i] + k], b->data()->xipos[3 * b->object_bodies()[i] + k], 1e-3);
}

TEST(SceneGeneration, AnObjectFlungOutOfTheCellIsStoppedAndRestsOnTheGround) {
  // The case that ended a run of the full reproduce: a screwdriver squeezed
  // out of the fingers at 1.8 m/s, spinning at 66 rad/s about its shaft and
  // wobbling, left the cell; in free flight MuJoCo's Euler integrator spun it
  // up until the accelerations were "huge" and the run ended in an error.
  for (const bool sleep : {true, false}) {
    sim::SceneGenConfig c;
    c.objects = 1;
    c.pool = {"screwdriver"};
    sim::TrialCellConfig config;
    config.sleep.enabled = sleep;
    auto cell = sim::generate_scene(c, catalog(), 3, config);
    const int body = cell->object_bodies()[0];
    const int joint = cell->model()->body_jntadr[body];
    mjtNum* q = cell->data()->qpos + cell->model()->jnt_qposadr[joint];
    mjtNum* v = cell->data()->qvel + cell->model()->jnt_dofadr[joint];
    if (cell->sleep()) cell->set_sleep(config.sleep);  // wakes it
    q[0] = 0.45;
    q[1] = -0.4;
    q[2] = 0.9;
    const mjtNum flung[6] = {-0.3, -1.8, 1.4, 66.0, -56.0, 57.0};  // m/s, rad/s (the logged state)
    std::copy(flung, flung + 6, v);
    EXPECT_EQ(cell->out_of_play(), 0);
    cell->wait(4.0);
    EXPECT_EQ(cell->failure(), "") << "sleep " << sleep;
    EXPECT_EQ(cell->out_of_play(), 1);
    EXPECT_LT(q[2], sim::TrialCell::kOutOfPlayBelow_m);  // on the ground (z = -0.75)
    EXPECT_GT(q[2], -0.76);
    EXPECT_LT(cell->max_object_speed(), 0.01);
    EXPECT_FALSE(cell->objects()[0].in_task_space);
  }
}

TEST(SceneGeneration, PicturesAndDepthFramesDoNotChangeTheRun) {
  // A picture used to bring the simulation's own state up to date
  // (mj_forward), which changed the solver's warm start: the first run of an
  // experiment (the one whose scene is drawn for results/pictures) then went
  // differently from the same run on its own.
  sim::SceneGenConfig c;
  c.objects = 4;
  c.pool = kEasy;
  sim::TrialCellConfig config;
  config.sleep.enabled = false;  // keep the pile's contacts in the solver
  auto a = sim::generate_scene(c, catalog(), 9, config);
  auto b = sim::generate_scene(c, catalog(), 9, config);
  for (int k = 0; k < 5; ++k) {
    a->render_rgb("overview");
    a->capture();
    a->wait(0.05);
    b->capture();
    b->wait(0.05);
  }
  const mjModel* m = a->model();
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(a->data()->qpos[i], b->data()->qpos[i]) << i;
  for (int i = 0; i < m->nv; ++i) EXPECT_EQ(a->data()->qacc_warmstart[i], b->data()->qacc_warmstart[i]) << i;
}

// A frame is the scene's, not the last image's: a segmentation (the true-
// segmentation planner's, the pose census') used to leave back-face culling
// off for the next depth frame, which then saw 14 of 307,200 pixels of a
// table1_1 pile differently (up to 0.11 m); with the noise, a different plan.
TEST(SceneGeneration, ASegmentationOrAPictureDoesNotChangeTheNextDepthFrame) {
  const bench::Experiment e = bench::read_experiment(bench::experiment_path("table1_1_clutter_red_11"));
  sim::TrialCellConfig config;
  config.sleep.enabled = false;
  auto scene = sim::generate_scene(e.scene, catalog(), bench::scene_seed(e, 1), config);
  auto a = sim::copy_scene(*scene, config);
  auto b = sim::copy_scene(*scene, config);
  const trial::DepthFrame first = a->capture();
  b->capture();
  (void)b->object_segmentation();
  b->render_rgb("kinect");
  (void)b->object_segmentation();
  const trial::DepthFrame fa = a->capture(), fb = b->capture();
  EXPECT_EQ(cv::norm(fa.depth, fb.depth, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(first.depth, fa.depth, cv::NORM_INF), 0.0);  // the next frame's own noise
}

TEST(TrialRun, ThreeSeparatedObjectsAreCleared) {
  const bench::Experiment e = separated_three();
  const auto jobs = bench::make_jobs({e});
  ASSERT_EQ(jobs.size(), 1u);
  const auto runs = bench::run_jobs(jobs, catalog(), {});
  ASSERT_EQ(runs.size(), 1u);
  const trial::RunRecord& run = runs[0];
  ASSERT_EQ(run.end, trial::RunEnd::kCleared) << run.error;
  EXPECT_EQ(run.objects, 3);
  int picked = 0;
  for (const auto& a : run.attempts) {
    picked += a.success();
    if (a.success()) {
      EXPECT_EQ(a.object, a.target) << "attempt " << a.attempt;
    }
  }
  EXPECT_GE(picked, 2);
  EXPECT_EQ(run.attempts.back().remaining, 0);
}

TEST(TrialRun, ThreeSeparatedObjectsAreClearedWithoutSleepToo) {
  bench::Experiment e = separated_three();
  e.sleep.enabled = false;
  const auto runs = bench::run_jobs(bench::make_jobs({e}), catalog(), {});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].end, trial::RunEnd::kCleared) << runs[0].error;
}

TEST(TrialRun, TheSameSeedGivesTheSameAttemptLogAlsoOnThreads) {
  bench::Experiment e = separated_three();
  e.scene.objects = 2;
  e.planners = {trial::method_for(PlannerKind::kGdi), trial::method_for(PlannerKind::kCentroid)};
  const auto jobs = bench::make_jobs({e});
  ASSERT_EQ(jobs.size(), 2u);
  bench::RunnerOptions one, two;
  two.threads = 2;
  const std::string a = trial::attempts_fingerprint(bench::run_jobs(jobs, catalog(), one));
  const std::string b = trial::attempts_fingerprint(bench::run_jobs(jobs, catalog(), two));
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 200u);  // attempts were made
  e.seed = 12;
  const auto other = bench::make_jobs({e});
  EXPECT_NE(trial::attempts_fingerprint(bench::run_jobs(other, catalog(), one)), a);
}

TEST(TrialRun, APlannersRunsDoNotDependOnPicturesOrOtherPlanners) {
  // `binpick trial --planner gdi` must give the runs `binpick reproduce` does,
  // though reproduce draws the scene of every experiment's first run and runs
  // other planners first.
  bench::Experiment e = separated_three();
  e.scene.environment = "bin";
  e.scene.arrangement = sim::Arrangement::kClutter;
  e.scene.objects = 4;
  e.sleep.enabled = false;  // the pile's contacts stay in the solver: the warm start matters
  e.planners = {trial::method_for(PlannerKind::kGdi)};
  bench::RunnerOptions alone;
  alone.threads = 1;
  const std::string a = trial::attempts_fingerprint(bench::run_jobs(bench::make_jobs({e}), catalog(), alone));
  e.planners = {trial::method_for(PlannerKind::kCentroid), trial::method_for(PlannerKind::kGdi)};
  bench::RunnerOptions pictures = alone;
  int drawn = 0;
  pictures.on_cell = [&](const bench::RunJob& job, sim::TrialCell& cell) {
    if (job.planner.name != "gdi") return;
    cell.render_rgb("overview");  // as the scene picture does
    ++drawn;
  };
  const auto both = bench::run_jobs(bench::make_jobs({e}), catalog(), pictures);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(drawn, 1);
  EXPECT_EQ(trial::attempts_fingerprint({both[1]}), a);
  EXPECT_GT(a.size(), 100u);
}

}  // namespace
}  // namespace binpick

namespace binpick {
namespace {

// The runner makes a repeat's scene once and copies it for each method
// (sim::copy_scene): a copy must run as a scene made for that method does,
// bit for bit, with sleep and with the noise-free camera too.
TEST(TrialRun, AScenesCopyRunsAsTheSceneMadeForIt) {
  bench::Experiment e = separated_three();
  e.scene.environment = "bin";
  e.scene.arrangement = sim::Arrangement::kClutter;
  e.scene.objects = 4;
  e.limits.max_attempts = 4;
  const std::uint64_t seed = bench::scene_seed(e, 0);
  for (const std::string name : {"gdi", "gdi_share_noise_free"}) {
    const trial::Method method = *trial::method_from_string(name);
    sim::TrialCellConfig config;
    config.sleep = e.sleep;
    if (method.noise_free) config.noise.model = synth::NoiseModel::kNone;
    const auto run = [&](sim::TrialCell& cell) {
      trial::Cell c = cell.cell();
      return trial::run_clear(c, bench::run_config(e, method, seed));
    };
    auto made = sim::generate_scene(e.scene, catalog(), seed, config);
    sim::TrialCellConfig awake = config;
    awake.sleep.enabled = false;
    const auto prototype = sim::generate_scene(e.scene, catalog(), seed, awake);
    auto copy = sim::copy_scene(*prototype, config);
    const trial::RunRecord a = run(*made);
    const trial::RunRecord b = run(*copy);
    EXPECT_EQ(trial::attempts_fingerprint({a}), trial::attempts_fingerprint({b})) << name;
    EXPECT_GE(a.attempts.size(), 2u);
    EXPECT_EQ(copy->config().noise.model, config.noise.model);
    EXPECT_TRUE(copy->config().sleep.enabled);
  }
  // Not from another scene.
  bench::Experiment other = e;
  other.scene.objects = 3;
  sim::TrialCellConfig awake;
  awake.sleep.enabled = false;
  const auto four = sim::generate_scene(e.scene, catalog(), 1, awake);
  const auto three = sim::generate_scene(other.scene, catalog(), 1, awake);
  auto target = std::make_unique<sim::TrialCell>(three->spec(), catalog(), three->config());
  EXPECT_THROW(target->copy_state_from(*four), std::invalid_argument);
}

}  // namespace
}  // namespace binpick
