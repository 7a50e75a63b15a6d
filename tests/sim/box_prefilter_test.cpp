#include "binpick/sim/box_prefilter.hpp"

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binpick/sim/cell.hpp"

namespace binpick::sim {
namespace {

// A mesh off its own centre (a wedge, so its vertex box is not about the
// geom's origin), a box, a cylinder, an ellipsoid, a capsule and a sphere,
// each on a free body, over a floor plane and between two walls.
const char* kScene = R"(
<mujoco>
  <option timestep="0.002"><flag multiccd="enable"/></option>
  <asset>
    <mesh name="wedge" vertex="0 0 0  0.08 0 0  0 0.05 0  0 0 0.03  0.08 0 0.03  0 0.05 0.03  0.02 0.01 0.06"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <geom name="wall_a" type="box" size="0.01 0.2 0.1" pos="-0.2 0 0.1"/>
    <geom name="wall_b" type="box" size="0.2 0.01 0.1" pos="0 0.2 0.1" euler="0 0 0.3"/>
    <body pos="0 0 0.3"><freejoint/><geom type="mesh" mesh="wedge" mass="0.1"/></body>
    <body pos="0.05 0.02 0.45"><freejoint/><geom type="mesh" mesh="wedge" mass="0.1" euler="0.4 0.2 0"/></body>
    <body pos="-0.05 0 0.6"><freejoint/><geom type="box" size="0.03 0.02 0.04" mass="0.1"/></body>
    <body pos="0 -0.05 0.75"><freejoint/><geom type="cylinder" size="0.02 0.04" mass="0.1"/></body>
    <body pos="0.04 0.04 0.9"><freejoint/><geom type="ellipsoid" size="0.03 0.02 0.04" mass="0.1"/></body>
    <body pos="-0.03 0.05 1.05"><freejoint/><geom type="capsule" size="0.015 0.03" mass="0.1"/></body>
    <body pos="0.02 -0.03 1.2"><freejoint/><geom type="sphere" size="0.025" mass="0.1"/></body>
  </worldbody>
</mujoco>)";

bool wrapped(int type) { return type == mjGEOM_MESH || type == mjGEOM_CYLINDER || type == mjGEOM_ELLIPSOID; }

TEST(BoxPrefilter, NeverCallsAPairApartWhereMuJoCoFindsAContact) {
  ModelPtr model = load_model_from_string(kScene, "box_prefilter_test.xml");
  DataPtr data = make_data(model.get());
  mjModel* m = model.get();
  mjData* d = data.get();
  const BoxPrefilter filter(m);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> place(-0.09, 0.09), unit(-1.0, 1.0);
  mjContact contacts[mjMAXCONPAIR];
  int pairs = 0, touching = 0, apart = 0, empty = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    // Every free body somewhere in a 18 cm cube about (0, 0, 0.1), turned at random.
    for (int j = 0; j < m->njnt; ++j) {
      mjtNum* q = d->qpos + m->jnt_qposadr[j];
      q[0] = place(rng);
      q[1] = place(rng);
      q[2] = 0.1 + place(rng);
      mjtNum quat[4] = {unit(rng), unit(rng), unit(rng), unit(rng)};
      mju_normalize4(quat);
      std::memcpy(q + 3, quat, sizeof(quat));
    }
    mj_kinematics(m, d);
    for (int g1 = 0; g1 < m->ngeom; ++g1) {
      for (int g2 = 0; g2 < m->ngeom; ++g2) {
        const int t1 = m->geom_type[g1], t2 = m->geom_type[g2];
        if (g1 == g2 || t1 > t2 || !(wrapped(t1) || wrapped(t2)) || t1 == mjGEOM_PLANE) continue;
        if (m->geom_bodyid[g1] == m->geom_bodyid[g2]) continue;
        for (const mjtNum margin : {0.0, 0.005}) {
          // No filter is current: the table's function is MuJoCo's own.
          const int n = mjCOLLISIONFUNC[t1][t2](m, d, contacts, g1, g2, margin);
          const bool said_apart = filter.apart(d, g1, g2, margin);
          ++pairs;
          touching += n > 0;
          empty += n == 0;
          apart += said_apart;
          ASSERT_FALSE(said_apart && n > 0) << "geoms " << g1 << " and " << g2 << " in placement " << trial
                                            << " with margin " << margin << ": " << n << " contacts";
        }
      }
    }
  }
  // Both kinds of pair were met, and the filter answers most of the empty ones.
  EXPECT_GT(touching, pairs / 20);
  EXPECT_GT(apart, empty / 2) << apart << " of " << empty << " pairs without contact found apart";
  EXPECT_EQ(filter.asked(), static_cast<std::uint64_t>(pairs));
  EXPECT_EQ(filter.found_apart(), static_cast<std::uint64_t>(apart));
}

std::vector<mjtNum> drop(bool with_filter, std::uint64_t* found_apart) {
  ModelPtr model = load_model_from_string(kScene, "box_prefilter_test.xml");
  DataPtr data = make_data(model.get());
  const BoxPrefilter filter(model.get());
  const BoxPrefilter::Scope scope(with_filter ? &filter : nullptr);
  for (int k = 0; k < 1500; ++k) mj_step(model.get(), data.get());
  *found_apart = filter.found_apart();
  return std::vector<mjtNum>(data->qpos, data->qpos + model->nq);
}

TEST(BoxPrefilter, ThePileFallsTheSameBitForBit) {
  std::uint64_t unused = 0, found = 0;
  const std::vector<mjtNum> plain = drop(false, &unused);
  const std::vector<mjtNum> filtered = drop(true, &found);
  EXPECT_EQ(unused, 0u);  // not current: never asked
  EXPECT_GT(found, 1000u);
  ASSERT_EQ(plain.size(), filtered.size());
  EXPECT_EQ(std::memcmp(plain.data(), filtered.data(), plain.size() * sizeof(mjtNum)), 0);
  // The objects did fall into a heap (the test is of something).
  EXPECT_LT(filtered[2 + 7 * 6], 0.4);
}

TEST(BoxPrefilter, AScopeIsOfItsThreadAndItsModelOnly) {
  ModelPtr a = load_model_from_string(kScene, "a.xml");
  ModelPtr b = load_model_from_string(kScene, "b.xml");
  DataPtr db = make_data(b.get());
  const BoxPrefilter filter(a.get());
  {
    const BoxPrefilter::Scope scope(&filter);
    for (int k = 0; k < 300; ++k) mj_step(b.get(), db.get());  // another model: not asked
  }
  EXPECT_EQ(filter.asked(), 0u);
}

}  // namespace
}  // namespace binpick::sim
