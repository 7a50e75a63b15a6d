#include "binpick/sim/sleep.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binpick/sim/cell.hpp"

namespace binpick::sim {
namespace {

// A floor, two 8 cm boxes stacked at x = 0 ("low" under "high"), a third
// box ("loose") 0.5 m away, a ball, and a mocap paddle standing for the
// robot, parked far away.
const char* kScene = R"(
<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <body name="low" pos="0 0 0.041"><freejoint/><geom type="box" size="0.04 0.04 0.04" mass="0.2"/></body>
    <body name="high" pos="0 0 0.122"><freejoint/><geom type="box" size="0.04 0.04 0.04" mass="0.2"/></body>
    <body name="loose" pos="0.5 0 0.041"><freejoint/><geom type="box" size="0.04 0.04 0.04" mass="0.2"/></body>
    <body name="ball" pos="-0.5 0 0.03"><freejoint/><geom type="sphere" size="0.03" mass="0.1"/></body>
    <body name="paddle" mocap="true" pos="0 1 0.03"><geom type="box" size="0.01 0.1 0.03"/></body>
  </worldbody>
</mujoco>)";

struct World {
  ModelPtr model = load_model_from_string(kScene, "sleep_test.xml");
  DataPtr data = make_data(model.get());
  mjModel* m = model.get();
  mjData* d = data.get();
  int body(const char* name) const { return mj_name2id(m, mjOBJ_BODY, name); }
  std::vector<int> objects() const { return {body("low"), body("high"), body("loose"), body("ball")}; }
  double z(const char* name) const { return d->xipos[3 * body(name) + 2]; }
  int dof(const char* name) const { return m->jnt_dofadr[m->body_jntadr[body(name)]]; }
  /// Steps until `n` objects sleep or `seconds` pass; returns the time taken.
  double step_until_asleep(Sleep& sleep, int n, double seconds) {
    const double start = d->time;
    while (sleep.asleep() < n && d->time - start < seconds) sleep.step(d);
    return d->time - start;
  }
};

TEST(Sleep, AnObjectAtRestSleepsAndThenStaysExactlyWhereItIs) {
  World w;
  Sleep sleep(w.m, {w.body("loose")}, SleepConfig{});
  const double t = w.step_until_asleep(sleep, 1, 2.0);
  ASSERT_TRUE(sleep.asleep(0)) << "not asleep after " << t << " s";
  EXPECT_GE(t, SleepConfig{}.time_s);  // at rest for that long first
  const int adr = w.m->jnt_qposadr[w.m->body_jntadr[w.body("loose")]];
  const std::vector<mjtNum> before(w.d->qpos + adr, w.d->qpos + adr + 7);
  for (int k = 0; k < 500; ++k) sleep.step(w.d);
  EXPECT_EQ(std::vector<mjtNum>(w.d->qpos + adr, w.d->qpos + adr + 7), before);
  EXPECT_NEAR(w.z("loose"), 0.04, 0.002);  // on the floor, not fallen through it
  // Nothing tests it against the floor any more.
  for (int c = 0; c < w.d->ncon; ++c)
    EXPECT_NE(w.m->geom_bodyid[w.d->contact[c].geom1] == w.body("loose") ||
                  w.m->geom_bodyid[w.d->contact[c].geom2] == w.body("loose"),
              true);
}

TEST(Sleep, AMovingObjectStaysAwake) {
  World w;
  Sleep sleep(w.m, {w.body("ball")}, SleepConfig{});
  w.d->qvel[w.dof("ball")] = 0.3;  // rolls along x
  mj_forward(w.m, w.d);
  w.step_until_asleep(sleep, 1, 1.0);
  EXPECT_FALSE(sleep.asleep(0));
  EXPECT_GT(std::abs(w.d->qvel[w.dof("ball")]), 0.1);
}

TEST(Sleep, AnObjectTouchingTheRobotStaysAwake) {
  World w;
  Sleep sleep(w.m, {w.body("loose")}, SleepConfig{});
  // The paddle presses on the box's top, not moving.
  w.d->mocap_pos[0] = 0.5;
  w.d->mocap_pos[1] = 0.0;
  w.d->mocap_pos[2] = 0.08 + 0.03 - 0.0005;
  mj_forward(w.m, w.d);
  w.step_until_asleep(sleep, 1, 1.0);
  EXPECT_FALSE(sleep.asleep(0));
  // Taken away, the box then sleeps.
  w.d->mocap_pos[1] = 1.0;
  w.step_until_asleep(sleep, 1, 1.0);
  EXPECT_TRUE(sleep.asleep(0));
}

TEST(Sleep, AnObjectLetGoByTheRobotFalls) {
  World w;
  Sleep sleep(w.m, {w.body("loose")}, SleepConfig{});
  // The box rests on the paddle, 0.5 m up, for 1 s, then the paddle is
  // taken away from under it.
  w.d->mocap_pos[0] = 0.5;
  w.d->mocap_pos[1] = 0.0;
  w.d->mocap_pos[2] = 0.5;
  const int adr = w.m->jnt_qposadr[w.m->body_jntadr[w.body("loose")]];
  w.d->qpos[adr + 2] = 0.5 + 0.03 + 0.0405;
  mj_forward(w.m, w.d);
  for (int k = 0; k < 500; ++k) sleep.step(w.d);
  ASSERT_FALSE(sleep.asleep(0));
  ASSERT_GT(w.z("loose"), 0.5);
  w.d->mocap_pos[1] = 1.0;
  for (int k = 0; k < 500; ++k) sleep.step(w.d);
  EXPECT_NEAR(w.z("loose"), 0.04, 0.002);  // on the floor
}

TEST(Sleep, TouchingObjectsSleepTogetherAndWakeTogether) {
  World w;
  Sleep sleep(w.m, {w.body("low"), w.body("high")}, SleepConfig{});
  w.step_until_asleep(sleep, 2, 2.0);
  ASSERT_EQ(sleep.asleep(), 2);
  const double high_z = w.z("high");
  EXPECT_NEAR(high_z, 0.12, 0.003);
  // The paddle comes at the lower box slowly: at the first touch both wake.
  w.d->mocap_pos[0] = -0.0505;
  w.d->mocap_pos[1] = 0.0;
  w.d->mocap_pos[2] = 0.03;
  while (sleep.asleep() == 2 && w.d->mocap_pos[0] < -0.04) {
    w.d->mocap_pos[0] += 0.01 * w.m->opt.timestep;
    sleep.step(w.d);
  }
  EXPECT_EQ(sleep.wakes(), 1u);
  EXPECT_FALSE(sleep.asleep(0));
  EXPECT_FALSE(sleep.asleep(1));
  // The lower box is knocked out at 2 m/s: the box on top falls to the
  // floor (it is not left hanging asleep).
  w.d->mocap_pos[1] = 1.0;
  w.d->qvel[w.dof("low")] = 2.0;
  for (int k = 0; k < 500; ++k) sleep.step(w.d);
  EXPECT_LT(w.z("high"), high_z - 0.02);
}

// One sleeper woken alone (before its pose is written: TrialCell::take_out)
// moves again; the other stays asleep until something touches it.
TEST(Sleep, OneObjectWokenAloneFallsWhereItIsPut) {
  World w;
  Sleep sleep(w.m, {w.body("loose"), w.body("ball")}, SleepConfig{});
  w.step_until_asleep(sleep, 2, 2.0);
  ASSERT_EQ(sleep.asleep(), 2);
  sleep.wake(0);
  sleep.wake(0);  // awake already: nothing
  EXPECT_FALSE(sleep.asleep(0));
  EXPECT_TRUE(sleep.asleep(1));
  EXPECT_EQ(sleep.asleep(), 1);
  const int adr = w.m->jnt_qposadr[w.m->body_jntadr[w.body("loose")]];
  w.d->qpos[adr] = 1.0;
  w.d->qpos[adr + 2] = 0.3;  // put 26 cm above the floor
  for (int k = 0; k < 500; ++k) sleep.step(w.d);
  EXPECT_NEAR(w.d->xipos[3 * w.body("loose")], 1.0, 1e-3);
  EXPECT_NEAR(w.z("loose"), 0.04, 0.002);  // fell and rests on the floor
  EXPECT_TRUE(sleep.asleep(1));
}

TEST(Sleep, AnObjectDroppedOnASleepingStackWakesItAndAllSleepAgain) {
  World w;
  // "loose" starts 3 m over the stack: the stack sleeps (in about 0.5 s)
  // before it lands (0.76 s).
  const int adr = w.m->jnt_qposadr[w.m->body_jntadr[w.body("loose")]];
  w.d->qpos[adr] = 0.0;
  w.d->qpos[adr + 2] = 3.0;
  mj_forward(w.m, w.d);
  Sleep sleep(w.m, {w.body("low"), w.body("high"), w.body("loose")}, SleepConfig{});
  w.step_until_asleep(sleep, 2, 1.0);
  ASSERT_EQ(sleep.asleep(), 2);
  ASSERT_FALSE(sleep.asleep(2));
  EXPECT_EQ(sleep.wakes(), 0u);
  w.step_until_asleep(sleep, 3, 5.0);
  EXPECT_GE(sleep.wakes(), 1u) << "the falling box did not wake the stack";
  EXPECT_EQ(sleep.asleep(), 3);
  EXPECT_LT(w.z("loose"), 0.25);  // landed (on the stack or beside it)
}

TEST(Sleep, ASettledStackEndsWhereItEndsWithoutSleeping) {
  World with, without;
  Sleep sleep(with.m, with.objects(), SleepConfig{});
  for (int k = 0; k < 1500; ++k) {
    sleep.step(with.d);
    mj_step(without.m, without.d);
  }
  EXPECT_GE(sleep.asleep(), 3);  // the ball, on its own, may roll
  for (const char* name : {"low", "high", "loose"})
    for (int k = 0; k < 3; ++k) {
      const int b = with.body(name);
      EXPECT_NEAR(with.d->xipos[3 * b + k], without.d->xipos[3 * b + k], 1e-3) << name;
    }
}

TEST(Sleep, TheModelsContactMasksComeBackWhenItGoes) {
  World w;
  const std::vector<int> contype(w.m->geom_contype, w.m->geom_contype + w.m->ngeom);
  const std::vector<int> conaffinity(w.m->geom_conaffinity, w.m->geom_conaffinity + w.m->ngeom);
  {
    Sleep sleep(w.m, w.objects(), SleepConfig{});
    w.step_until_asleep(sleep, 3, 2.0);
    ASSERT_GE(sleep.asleep(), 3);
  }
  EXPECT_EQ(std::vector<int>(w.m->geom_contype, w.m->geom_contype + w.m->ngeom), contype);
  EXPECT_EQ(std::vector<int>(w.m->geom_conaffinity, w.m->geom_conaffinity + w.m->ngeom), conaffinity);
}

TEST(Sleep, BadBodiesAndSettingsAreRefused) {
  World w;
  EXPECT_THROW(Sleep(w.m, {w.body("paddle")}, SleepConfig{}), std::invalid_argument);  // no free joint
  EXPECT_THROW(Sleep(w.m, {0}, SleepConfig{}), std::invalid_argument);                 // the world
  w.m->opt.integrator = mjINT_RK4;
  EXPECT_THROW(Sleep(w.m, {w.body("low")}, SleepConfig{}), std::invalid_argument);
  w.m->opt.integrator = mjINT_EULER;
  SleepConfig c;
  c.motion_m = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.motion_m = NAN;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = SleepConfig{};
  c.time_s = 0.001;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.time_s = 11.0;
  EXPECT_THROW(Sleep(w.m, {w.body("low")}, c), std::invalid_argument);
}

}  // namespace
}  // namespace binpick::sim
