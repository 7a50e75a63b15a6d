// The attempt and the clear-the-bin loop against fakes of the cell's
// interfaces: a synthetic depth camera, an arm that moves instantly (or cannot
// reach), a gripper and a referee that the test scripts.
#include <gtest/gtest.h>

#include <map>

#include "binpick/sim/synthetic_scene.hpp"
#include "binpick/trial/attempt.hpp"
#include "binpick/trial/run.hpp"

namespace binpick::trial {
namespace {

class FakeCell : public DepthSource, public Arm, public Gripper, public Referee {
 public:
  explicit FakeCell(int objects) {
    scene_ = synth::builtin_scene("separated");
    for (int i = 0; i < objects; ++i) present_.push_back("object_" + std::to_string(i));
  }
  // DepthSource
  DepthFrame capture() override {
    ++captures;
    DepthFrame f;
    f.depth = synth::render(scene_).depth;
    f.camera = scene_.camera;
    f.roi = scene_.roi;
    return f;
  }
  // Arm
  bool reachable(const Eigen::Isometry3d&) const override { return reach; }
  MotionStatus move_to(const Eigen::Isometry3d& X) override {
    tcp_ = X;
    ++moves;
    return MotionStatus::kDone;
  }
  MotionStatus move_linear(const Eigen::Isometry3d& X, double, ContactReport* c) override {
    tcp_ = X;
    ++moves;
    if (hit_floor && c) {
      c->with_environment = true;
      c->force_n = 50;
      c->what = "pad on floor";
      return MotionStatus::kContact;
    }
    return MotionStatus::kDone;
  }
  MotionStatus move_home() override {
    tcp_ = Eigen::Isometry3d::Identity();
    return MotionStatus::kDone;
  }
  Eigen::Isometry3d home_tcp() const override { return Eigen::Isometry3d::Identity(); }
  Eigen::Isometry3d tcp() const override { return tcp_; }
  // Gripper
  void open(double o) override {
    if (holding_ && sticky) stuck_ = held_;  // stays in the opened fingers
    else if (holding_) dropped_.push_back(held_);  // released (over the drop box: the fake arm is always there)
    opening_ = o;
    holding_ = false;
  }
  void close(double) override {
    // Scripted: succeed or close on nothing, in turn.
    const bool grab = script.empty() ? true : script[static_cast<std::size_t>(closes++ % static_cast<int>(script.size()))];
    holding_ = grab && !present_.empty();
    opening_ = holding_ ? 0.03 : 0.0;
    if (holding_) {
      held_ = present_.back();
      present_.pop_back();
      if (knock && !present_.empty()) {  // the fingers push a neighbour out of the task-space
        knocked_.push_back(present_.front());
        present_.erase(present_.begin());
      }
    }
  }
  double opening() const override { return opening_; }
  bool holding() const override { return holding_; }
  double max_opening() const override { return 0.085; }
  // Referee
  std::vector<ObjectView> objects() const override {
    std::vector<ObjectView> v;
    for (std::size_t i = 0; i < present_.size(); ++i)
      v.push_back({present_[i], true, false, false, true, Eigen::Vector3d(0.1 * static_cast<double>(i), 0.0, 0.0)});
    // Where a released object landed: the drop box, the ground beside it,
    // or back in the task-space.
    for (const auto& n : dropped_)
      v.push_back({n, landing == Landing::kTaskSpace, landing == Landing::kBox, false, true});
    for (const auto& n : knocked_) v.push_back({n, false, false, false, true});
    if (holding_) v.push_back({held_, false, false, true, true});
    if (!stuck_.empty()) v.push_back({stuck_, false, false, true, true});
    if (!tag_along.empty()) v.push_back({tag_along, false, false, true, true});
    return v;
  }
  std::string object_near(const Eigen::Vector3d&) const override { return present_.empty() ? "" : present_.back(); }
  void wait(double) override {}
  std::string failure() override { return ""; }
  double time_s() const override { return 0.0; }
  void take_out(const std::string& object) override {
    taken_out.push_back(object);
    if (object == stuck_) stuck_.clear();
    if (object == tag_along) tag_along.clear();
  }

  Cell cell() {
    Cell c;
    c.depth = this;
    c.arm = this;
    c.gripper = this;
    c.referee = this;
    c.workspace.walls = false;
    return c;
  }

  enum class Landing { kBox, kOutside, kTaskSpace };
  Landing landing = Landing::kBox;
  bool reach = true;
  bool hit_floor = false;
  bool knock = false;
  bool sticky = false;    // a held object stays in the opened fingers
  std::string tag_along;  // another object in the gripper, there until taken out
  std::vector<std::string> taken_out;
  std::vector<bool> script;
  int captures = 0, moves = 0, closes = 0;

 private:
  synth::Scene scene_;
  Eigen::Isometry3d tcp_ = Eigen::Isometry3d::Identity();
  double opening_ = 0.085;
  bool holding_ = false;
  std::string held_, stuck_;
  std::vector<std::string> present_, dropped_, knocked_;
};

AttemptPlan gdi_plan() {
  AttemptPlan p;
  p.config.kmeans.clusters = 3;
  p.seed = 1;
  return p;
}

TEST(Attempt, AGraspTheArmCannotReachIsRecordedAsUnreachableAndNothingMoves) {
  FakeCell fake(3);
  fake.reach = false;
  Cell cell = fake.cell();
  const AttemptRecord r = run_attempt(cell, gdi_plan(), {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kUnreachable);
  EXPECT_NE(r.reason.find("no joint solution"), std::string::npos) << r.reason;
  EXPECT_EQ(fake.moves, 0);
  EXPECT_EQ(r.remaining, 3);
  EXPECT_GT(r.score, 0.0);  // the grasp that was rejected is logged
}

TEST(Attempt, HittingTheFloorOnTheWayDownIsACollision) {
  FakeCell fake(3);
  fake.hit_floor = true;
  Cell cell = fake.cell();
  const AttemptRecord r = run_attempt(cell, gdi_plan(), {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kCollision);
  EXPECT_NE(r.reason.find("pad on floor"), std::string::npos) << r.reason;
}

TEST(Attempt, ASuccessfulPickEndsInTheDropBox) {
  FakeCell fake(2);
  Cell cell = fake.cell();
  const AttemptRecord r = run_attempt(cell, gdi_plan(), {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  EXPECT_EQ(r.reason, "");
  EXPECT_EQ(r.object, "object_1");
  EXPECT_EQ(r.remaining, 1);
  EXPECT_EQ(r.rank, 1);
  EXPECT_EQ(r.knocked_out, 0);
  EXPECT_EQ(fake.taken_out, std::vector<std::string>{"object_1"});  // the drop box is emptied
}

// A planner that offers the core's grasps as pushes (as the oracle offers
// the grasps whose fingers meet a neighbour): the record says so.
TEST(Attempt, RecordsWhetherTheGraspTriedWasAPush) {
  struct Pushing : GraspPlanner {
    bool push = true;
    PlanResult plan(const PlanConfig& config, const DepthFrame& f, std::uint64_t seed) override {
      PlanResult r = binpick::plan(config, PlanInput{f.depth, f.camera, f.roi}, seed);
      for (Grasp& g : r.grasps) g.push = push;
      return r;
    }
  } pushing;
  FakeCell fake(2);
  Cell cell = fake.cell();
  cell.planner = &pushing;
  const AttemptRecord a = run_attempt(cell, gdi_plan(), {}, 1);
  EXPECT_EQ(a.outcome, Outcome::kSuccess) << a.reason;
  EXPECT_TRUE(a.push);
  pushing.push = false;
  const AttemptRecord b = run_attempt(cell, gdi_plan(), {}, 2);
  EXPECT_EQ(b.outcome, Outcome::kSuccess) << b.reason;
  EXPECT_FALSE(b.push);
}

TEST(Attempt, ANeighbourPushedOutOfTheTaskSpaceIsKnockedOut) {
  FakeCell fake(3);
  fake.knock = true;
  Cell cell = fake.cell();
  const AttemptRecord r = run_attempt(cell, gdi_plan(), {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  EXPECT_EQ(r.knocked_out, 1);
  EXPECT_EQ(r.remaining, 1);
}

// An object that stays in the opened fingers is not picked: the operator
// takes it out of the gripper and of the cell, and the next attempt starts
// with the gripper empty.
TEST(Attempt, AnObjectLeftInTheOpenedFingersFailsAndIsTakenOutByHand) {
  FakeCell fake(2);
  fake.sticky = true;
  Cell cell = fake.cell();
  const AttemptRecord r = run_attempt(cell, gdi_plan(), {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kDroppedOutside) << r.reason;
  EXPECT_NE(r.reason.find("stayed in the opened fingers"), std::string::npos) << r.reason;
  EXPECT_EQ(r.object, "object_1");
  EXPECT_EQ(fake.taken_out, std::vector<std::string>{"object_1"});
  EXPECT_EQ(r.remaining, 1);
  EXPECT_EQ(r.knocked_out, 0);
  for (const auto& v : fake.objects()) EXPECT_FALSE(v.in_gripper) << v.name;
  fake.sticky = false;
  const AttemptRecord next = run_attempt(cell, gdi_plan(), {}, 2);
  EXPECT_EQ(next.outcome, Outcome::kSuccess) << next.reason;
  EXPECT_EQ(next.object, "object_0");
  EXPECT_EQ(next.remaining, 0);
}

// Another object carried along and still in the opened fingers is taken
// out too; the one picked is picked.
TEST(Attempt, AnotherObjectLeftInTheFingersIsTakenOutAndThePickStands) {
  FakeCell fake(2);
  fake.tag_along = "carried_along";
  Cell cell = fake.cell();
  const AttemptRecord r = run_attempt(cell, gdi_plan(), {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << r.reason;
  EXPECT_EQ(r.object, "object_1");
  EXPECT_EQ(fake.taken_out, (std::vector<std::string>{"carried_along", "object_1"}));
  for (const auto& v : fake.objects()) EXPECT_FALSE(v.in_gripper) << v.name;
}

// Let go over the drop box is picked, wherever it lands out of play (the
// reason says when that is beside the box); one that falls back into the
// task-space is not.
TEST(Attempt, WhereAReleasedObjectLandsDecidesOnlyWhenItIsBackInPlay) {
  FakeCell outside(2);
  outside.landing = FakeCell::Landing::kOutside;
  Cell c1 = outside.cell();
  const AttemptRecord a = run_attempt(c1, gdi_plan(), {}, 1);
  EXPECT_EQ(a.outcome, Outcome::kSuccess);
  EXPECT_EQ(a.reason, kLandedOutside);
  FakeCell back(2);
  back.landing = FakeCell::Landing::kTaskSpace;
  Cell c2 = back.cell();
  const AttemptRecord b = run_attempt(c2, gdi_plan(), {}, 1);
  EXPECT_EQ(b.outcome, Outcome::kDroppedOutside);
  EXPECT_NE(b.reason.find("fell back into the task-space"), std::string::npos) << b.reason;
  EXPECT_EQ(b.remaining, 2);
  EXPECT_TRUE(back.taken_out.empty());  // not picked: it stays
}

TEST(Attempt, ClosingOnNothingIsItsOwnReason) {
  FakeCell fake(2);
  fake.script = {false};
  Cell cell = fake.cell();
  const AttemptRecord r = run_attempt(cell, gdi_plan(), {}, 1);
  EXPECT_EQ(r.outcome, Outcome::kClosedOnNothing);
  EXPECT_EQ(r.remaining, 2);
}

TEST(Attempt, FootprintOutsideTheWallsIsRejectedBeforeMoving) {
  Grasp g;
  g.centre_world_m = Eigen::Vector3d(0.45 + 0.19, 0.0, 0.05);  // 1 cm from the far wall
  g.approach_world = -Eigen::Vector3d::UnitZ();
  g.closing_world = Eigen::Vector3d::UnitX();                  // fingers towards the wall
  g.opening_m = 0.06;
  Workspace w;  // the red bin
  AttemptConfig c;
  std::string why;
  EXPECT_FALSE(footprint_clear(grasp_motion(g, c, w, 0.0), c, w, &why));
  EXPECT_NE(why.find("x = "), std::string::npos) << why;
  g.closing_world = Eigen::Vector3d::UnitY();  // along the wall: the fingers fit
  g.centre_world_m.x() = 0.45 + 0.17;
  EXPECT_TRUE(footprint_clear(grasp_motion(g, c, w, 0.0), c, w, &why)) << why;
  w.walls = false;  // the table: no walls
  g.closing_world = Eigen::Vector3d::UnitX();
  EXPECT_TRUE(footprint_clear(grasp_motion(g, c, w, 0.0), c, w, &why));
}

// Over the rim is over the rim for the fingertips (6 mm below the TCP), with
// the wall clearance: a standing flashlight by the far wall gripped 15 mm
// below its 172 mm top put the fingertips 1 mm over the 150 mm rim, and the
// pad met the rim at 319 N five times in a row.
TEST(Attempt, FingertipsJustOverTheRimAreStillCheckedAgainstTheWalls) {
  Grasp g;
  g.centre_world_m = Eigen::Vector3d(0.62, -0.258, 0.172);
  g.approach_world = -Eigen::Vector3d::UnitZ();
  g.closing_world = Eigen::Vector3d::UnitX();  // fingers towards the far wall, 30 mm away
  g.opening_m = 0.037;
  g.finger_depth_m = 0.015;
  Workspace w;  // the red bin, rim at 0.15 m
  AttemptConfig c;
  c.open_fully = false;
  std::string why;
  const GraspMotion m = grasp_motion(g, c, w, 0.0);
  ASSERT_NEAR(m.grasp.translation().z(), 0.157, 1e-9);  // the TCP over the rim, the fingertips 1 mm over it
  EXPECT_FALSE(footprint_clear(m, c, w, &why));
  EXPECT_NE(why.find("x = "), std::string::npos) << why;
  g.centre_world_m.z() = 0.19;  // fingertips 19 mm over the rim: clear of the walls
  EXPECT_TRUE(footprint_clear(grasp_motion(g, c, w, 0.0), c, w, &why)) << why;
}

TEST(Attempt, TheGraspIsNeverBelowTheFloorAndTurnsTheShortWay) {
  Grasp g;
  g.centre_world_m = Eigen::Vector3d(0.45, 0.0, 0.005);
  g.approach_world = -Eigen::Vector3d::UnitZ();
  g.closing_world = Eigen::Vector3d(-1, 0, 0);
  g.finger_depth_m = 0.03;
  AttemptConfig c;
  Workspace w;
  const GraspMotion m = grasp_motion(g, c, w, 0.0);
  EXPECT_NEAR(m.grasp.translation().z(), c.floor_clearance_m, 1e-12);
  EXPECT_GT(m.grasp.linear().col(0).x(), 0.99);  // -x turned to +x: nearer the wrist's yaw 0
  EXPECT_NEAR(m.grasp.linear().col(2).z(), -1.0, 1e-12);
  EXPECT_NEAR(m.pre_grasp.translation().z(), c.lift_height_m, 1e-12);
}

TEST(Run, ClearsAndCountsLikeThePaper) {
  FakeCell fake(4);
  fake.script = {true, false, true};  // S F S S F ...
  Cell cell = fake.cell();
  RunConfig rc;
  rc.seed = 3;
  rc.plan.kmeans.clusters = 3;
  const RunRecord run = run_clear(cell, rc);
  ASSERT_EQ(run.end, RunEnd::kCleared);
  ASSERT_EQ(run.objects, 4);
  std::string outcomes;
  for (const auto& a : run.attempts) outcomes += a.success() ? 'S' : 'F';
  EXPECT_EQ(outcomes, "SFSSFS");
  const RunMetrics m = metrics(run);
  EXPECT_EQ(m.op, 3);  // successes within the first NoT = 4 attempts
  EXPECT_EQ(m.mt, 6);
  EXPECT_NEAR(m.alpha, 0.75, 1e-12);
  EXPECT_NEAR(m.beta, 4.0 / 6.0, 1e-12);
  // Each attempt plans with its own seed and a K drawn from [6, 12].
  EXPECT_NE(run.attempts[0].seed, run.attempts[1].seed);
}

// The paper's protocol: failures in a row do not end a run; 3 x the
// objects trials do, and a success in between changes nothing of that.
TEST(Run, ThePapersProtocolTriesUntilClearedOrThreeTimesTheObjects) {
  FakeCell fake(3);
  fake.script = {false};  // every grasp closes on nothing
  Cell cell = fake.cell();
  RunConfig rc;
  ASSERT_EQ(rc.limits.protocol, Protocol::kPaper);
  rc.limits.max_consecutive_failures = 4;
  const RunRecord run = run_clear(cell, rc);
  EXPECT_EQ(run.end, RunEnd::kAttemptCap);
  EXPECT_EQ(run.attempts.size(), 9u);
  EXPECT_EQ(metrics(run).mt, 9);
  FakeCell late(2);
  late.script = {false, false, false, false, true, true};  // four failures (the cap above), then two picks
  Cell late_cell = late.cell();
  const RunRecord cleared = run_clear(late_cell, rc);
  EXPECT_EQ(cleared.end, RunEnd::kCleared);
  EXPECT_EQ(metrics(cleared).mt, 6);
  EXPECT_EQ(metrics(cleared).op, 0);
}

TEST(Run, StopsAtTheConsecutiveFailureCap) {
  FakeCell fake(3);
  fake.script = {false};  // every grasp closes on nothing
  Cell cell = fake.cell();
  RunConfig rc;
  rc.limits.protocol = Protocol::kFailureCap;
  rc.limits.max_consecutive_failures = 4;
  const RunRecord run = run_clear(cell, rc);
  EXPECT_EQ(run.end, RunEnd::kFailureCap);
  ASSERT_EQ(run.attempts.size(), 4u);
  EXPECT_EQ(run.attempts[0].outcome, Outcome::kClosedOnNothing);
  EXPECT_TRUE(run.attempts[0].executed);
  const RunMetrics m = metrics(run);
  EXPECT_FALSE(m.cleared);
  EXPECT_EQ(m.attempts, 4);
  EXPECT_EQ(m.mt, rc.limits.attempt_cap(3));  // not cleared: MT is the cap
}

TEST(Run, APlanWithNoExecutableGraspIsNotATrialAndEnoughOfThemEndTheRun) {
  FakeCell fake(3);
  fake.reach = false;  // every grasp fails the checks before the arm moves
  Cell cell = fake.cell();
  RunConfig rc;
  rc.limits.max_consecutive_failures = 4;
  const RunRecord run = run_clear(cell, rc);
  EXPECT_EQ(run.end, RunEnd::kNoExecutableGrasp);
  ASSERT_EQ(run.attempts.size(), 4u);  // logged, each with a fresh image and seed
  EXPECT_EQ(fake.captures, 4);
  EXPECT_NE(run.attempts[0].seed, run.attempts[1].seed);
  for (const auto& a : run.attempts) {
    EXPECT_EQ(a.outcome, Outcome::kUnreachable);
    EXPECT_FALSE(a.executed);
  }
  EXPECT_EQ(fake.moves, 0);
  const RunMetrics m = metrics(run);
  EXPECT_EQ(m.attempts, 0);
  EXPECT_EQ(m.op, 0);
  EXPECT_EQ(m.mt, rc.limits.attempt_cap(3));
  EXPECT_EQ(m.alpha, 0.0);  // the objects left still count against it

  // Counted as trials (binpick before 0.2): the same attempts are failed
  // trials and the failure cap ends the run.
  FakeCell old(3);
  old.reach = false;
  Cell old_cell = old.cell();
  rc.limits.count_unexecuted = true;
  rc.limits.protocol = Protocol::kFailureCap;
  const RunRecord counted = run_clear(old_cell, rc);
  EXPECT_EQ(counted.end, RunEnd::kFailureCap);
  EXPECT_EQ(metrics(counted).attempts, 4);
}

TEST(Run, AFailureMemoryTriesAFailedGraspsRegionLastForItsTrials) {
  // Every grasp closes on nothing and leaves the scene as it was.
  auto positions = [](const RunRecord& run) {
    std::vector<Eigen::Vector2d> p;
    for (const auto& a : run.attempts)
      if (a.executed) p.push_back(a.grasp_position_m.head<2>());
    return p;
  };
  RunConfig rc;
  rc.seed = 5;
  rc.k.k_min = rc.k.k_max = 5;
  rc.limits.protocol = Protocol::kFailureCap;
  rc.limits.max_consecutive_failures = 4;
  FakeCell plain(5);
  plain.script = {false};
  Cell plain_cell = plain.cell();
  const RunRecord without = run_clear(plain_cell, rc);
  for (const auto& a : without.attempts) EXPECT_EQ(a.moved_m, 0.0);  // nothing moved
  // Without the memory some grasp comes back within 30 mm of a failed one.
  const auto p0 = positions(without);
  ASSERT_EQ(p0.size(), 4u);
  double nearest = 1e9;
  for (std::size_t i = 0; i < p0.size(); ++i)
    for (std::size_t j = i + 1; j < p0.size(); ++j) nearest = std::min(nearest, (p0[i] - p0[j]).norm());
  EXPECT_LT(nearest, 0.03);

  rc.memory = {3, 0.03};
  FakeCell remembering(5);
  remembering.script = {false};
  Cell remembering_cell = remembering.cell();
  const RunRecord with = run_clear(remembering_cell, rc);
  const auto p1 = positions(with);
  ASSERT_EQ(p1.size(), 4u);  // four failed trials end the run
  // Each of the next 3 trials stays 30 mm away from each failed grasp.
  for (std::size_t i = 0; i < p1.size(); ++i)
    for (std::size_t j = i + 1; j < p1.size() && j <= i + 3; ++j)
      EXPECT_GE((p1[i] - p1[j]).norm(), 0.03) << "trials " << i + 1 << " and " << j + 1;
  // The first attempt is the same with or without it.
  EXPECT_EQ(with.attempts[0].grasp_position_m, without.attempts[0].grasp_position_m);

  // Where every ranked grasp is near a failed one, the best of them is
  // tried: the memory orders, it never leaves the arm idle.
  FakeCell lone(1);
  lone.script = {false};
  Cell lone_cell = lone.cell();
  rc.plan.top_n = 1;
  const RunRecord one = run_clear(lone_cell, rc);
  EXPECT_EQ(one.end, RunEnd::kAttemptCap);  // 2 x 1 + 2 trials, none idle
  ASSERT_EQ(one.attempts.size(), 4u);
  for (const auto& a : one.attempts) EXPECT_TRUE(a.executed) << a.reason;

  FailureMemory bad{101, 0.03};
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  bad = {3, 0.0};
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(Metrics, OnlyTrialsFillTheFirstNoTAttempts) {
  RunRecord run;
  run.objects = 2;
  AttemptRecord idle;
  idle.outcome = Outcome::kWallCollision;
  idle.executed = false;
  AttemptRecord picked;
  picked.outcome = Outcome::kSuccess;
  run.attempts = {idle, idle, picked, picked};
  RunMetrics m = metrics(run);
  EXPECT_EQ(m.attempts, 2);
  EXPECT_EQ(m.op, 2);
  EXPECT_EQ(m.mt, 2);
  EXPECT_NEAR(m.alpha, 1.0, 1e-12);
  EXPECT_NEAR(m.beta, 1.0, 1e-12);
  run.limits.count_unexecuted = true;
  m = metrics(run);
  EXPECT_EQ(m.attempts, 4);
  EXPECT_EQ(m.op, 0);  // the two successes come after the first NoT = 2 attempts
  EXPECT_NEAR(m.beta, 0.5, 1e-12);
}

TEST(KPolicy, DrawsFromTheRangeOrCountsTheObjects) {
  KPolicy k;
  std::map<int, int> seen;
  for (std::uint64_t s = 0; s < 400; ++s) ++seen[k.choose(s, 20)];
  EXPECT_EQ(seen.begin()->first, 6);
  EXPECT_EQ(seen.rbegin()->first, 12);
  EXPECT_EQ(seen.size(), 7u);
  k.per_object = true;
  EXPECT_EQ(k.choose(1, 5), 5);
  EXPECT_EQ(k.choose(1, 0), 1);
}

}  // namespace
}  // namespace binpick::trial
