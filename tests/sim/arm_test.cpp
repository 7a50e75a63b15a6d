// The simulated UR5: its MJCF agrees with the URDF, it reaches the whole
// task-space with the gripper pointing down, and a grasp holds through a
// lift and a fast sideways move.
#include "binpick/sim/arm.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binpick/sim/cell.hpp"

namespace binpick::sim {
namespace {

robot::ArmModel ur5() { return robot::ArmModel::from_urdf_file(data_dir() + "/models/ur5/ur5.urdf"); }

// The TCP at p with the approach straight down and the fingers closing
// along yaw (from world x).
Eigen::Isometry3d pointing_down(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z(0, 0, -1), x(std::cos(yaw), std::sin(yaw), 0);
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = p;
  return X;
}

robot::Joints home() { return ready_joints(); }

TEST(Arm, MjcfForwardKinematicsEqualTheUrdfs) {
  ModelPtr model = load_model(scene_path("bin"));
  DataPtr data = make_data(model.get());
  const robot::ArmModel arm = ur5();
  SimArm sim(model.get(), data.get(), arm);
  const int tool0 = mj_name2id(model.get(), mjOBJ_BODY, "tool0");
  std::mt19937_64 rng(7);
  double worst_m = 0, worst_rad = 0;
  for (int n = 0; n < 1000; ++n) {
    robot::Joints q;
    for (int i = 0; i < robot::kNumJoints; ++i) {
      const auto& l = arm.limits()[i];
      q[i] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
    }
    sim.set_joints(q);
    const Eigen::Isometry3d mj = body_pose(data.get(), tool0);
    const Eigen::Isometry3d urdf = arm.forward(q);
    worst_m = std::max(worst_m, (mj.translation() - urdf.translation()).norm());
    worst_rad = std::max(worst_rad, Eigen::AngleAxisd(mj.linear().transpose() * urdf.linear()).angle());
  }
  EXPECT_LT(worst_m, 1e-6);
  EXPECT_LT(worst_rad, 1e-6);
}

TEST(Arm, ReachesTheWholeTaskSpacePointingDown) {
  for (const std::string& scene : scene_names()) {
    ModelPtr model = load_model(scene_path(scene));
    DataPtr data = make_data(model.get());
    SimArm sim(model.get(), data.get(), ur5());
    sim.set_joints(home());
    const int site = mj_name2id(model.get(), mjOBJ_SITE, "task_space");
    const Eigen::Vector3d centre(data->site_xpos + 3 * site);
    const double hx = model->site_size[3 * site], hy = model->site_size[3 * site + 1];
    int poses = 0;
    for (double fx : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
      for (double fy : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
        for (double height : {0.01, 0.1, 0.25}) {
          for (double yaw_deg : {0.0, 45.0, 90.0, 135.0}) {
            const Eigen::Isometry3d target = pointing_down(
                centre + Eigen::Vector3d(fx * hx, fy * hy, height), yaw_deg * M_PI / 180.0);
            const auto q = sim.solve(target);
            ASSERT_TRUE(q.has_value()) << scene << " unreachable: " << target.translation().transpose()
                                       << " yaw " << yaw_deg;
            // Check with MuJoCo's own kinematics, from home each time.
            sim.set_joints(*q);
            EXPECT_LT((sim.tcp().translation() - target.translation()).norm(), 1e-6);
            EXPECT_NEAR(sim.tcp().linear().col(2).z(), -1.0, 1e-6);
            sim.set_joints(home());
            ++poses;
          }
        }
      }
    }
    EXPECT_EQ(poses, 300);
  }
}

// Grasp `object`, lift it 30 cm, move it 30 cm sideways at the arm's full
// acceleration, hold 2 s: it must stay within 5 mm of where it sat between
// the fingers.
void hold(const std::string& object, double grasp_height, double force_n) {
  ModelPtr model = load_model(data_dir() + "/scenes/hold_test.xml");
  DataPtr data = make_data(model.get());
  SimArm sim(model.get(), data.get(), ur5());
  sim.set_joints(home());
  const int body = mj_name2id(model.get(), mjOBJ_BODY, object.c_str());
  ASSERT_GE(body, 0);
  const Eigen::Vector3d start = body_pose(data.get(), body).translation();
  // The hardest the simulated servos are asked to move: 15 rad/s^2 per joint
  // (three times the default), which reaches about 5 m/s^2 at the TCP.
  const ArmLimits limits{3.14, 15.0};

  auto go = [&](const Eigen::Vector3d& p, const std::function<void()>& each = {}) {
    const auto q = sim.solve(pointing_down(p, M_PI_2));
    ASSERT_TRUE(q.has_value()) << "unreachable " << p.transpose();
    sim.move_to(*q, limits, each);
  };
  sim.command_gripper(0.085, force_n);
  go(Eigen::Vector3d(start.x(), start.y(), grasp_height + 0.15));
  go(Eigen::Vector3d(start.x(), start.y(), grasp_height));
  sim.wait(0.3);
  sim.command_gripper(0.0, force_n);
  sim.wait(0.6);
  ASSERT_GT(sim.gripper_opening(), 0.01) << object << ": closed on nothing";

  const Eigen::Vector3d held = sim.tcp().inverse() * body_pose(data.get(), body).translation();
  double worst = 0.0;
  std::vector<Eigen::Vector3d> path;  // TCP positions, one per step
  auto watch = [&] {
    const Eigen::Vector3d now = sim.tcp().inverse() * body_pose(data.get(), body).translation();
    worst = std::max(worst, (now - held).norm());
    path.push_back(sim.tcp().translation());
  };
  go(Eigen::Vector3d(start.x(), start.y(), grasp_height + 0.30), watch);
  path.clear();
  go(Eigen::Vector3d(start.x() - 0.05, start.y() + (start.y() > 0 ? -0.3 : 0.3), grasp_height + 0.30), watch);
  // Peak TCP acceleration of the sideways move, by central differences over
  // 20 ms (servo jitter would dominate a one-step stencil).
  const std::size_t h = 10;
  const double dt = double(h) * model->opt.timestep;
  double sideways_peak = 0.0;
  for (std::size_t k = h; k + h < path.size(); ++k) {
    sideways_peak = std::max(sideways_peak, ((path[k + h] - 2.0 * path[k] + path[k - h]) / (dt * dt)).norm());
  }
  sim.wait(2.0, watch);
  std::printf("%s: drift %.2f mm, peak TCP acceleration in the sideways move %.1f m/s^2\n", object.c_str(),
              1000 * worst, sideways_peak);
  EXPECT_LT(worst, 0.005) << object;
  EXPECT_GT(body_pose(data.get(), body).translation().z(), start.z() + 0.25) << object << " was dropped";
  EXPECT_GT(sideways_peak, 4.0) << "the move was not fast";
}

TEST(Arm, GripForceStaysInTheGrippersRange) {
  ModelPtr model = load_model(data_dir() + "/scenes/hold_test.xml");
  DataPtr data = make_data(model.get());
  SimArm sim(model.get(), data.get(), ur5());
  EXPECT_THROW(sim.command_gripper(0.0, 5.0), std::invalid_argument);
  EXPECT_THROW(sim.command_gripper(0.0, 300.0), std::invalid_argument);
  EXPECT_NO_THROW(sim.command_gripper(0.0, 235.0));
}

// The 2F-85's grip force is the squeeze the object feels from each finger:
// close on the box and add up the normal forces of each finger's contacts.
TEST(Arm, SqueezesWithTheCommandedGripForce) {
  for (const double force_n : {40.0, 100.0, 200.0}) {
    ModelPtr model = load_model(data_dir() + "/scenes/hold_test.xml");
    DataPtr data = make_data(model.get());
    SimArm sim(model.get(), data.get(), ur5());
    sim.set_joints(home());
    const int box = mj_name2id(model.get(), mjOBJ_BODY, "hold_box");
    const Eigen::Vector3d start = body_pose(data.get(), box).translation();
    sim.command_gripper(0.085, force_n);
    for (const double z : {0.18, 0.03}) sim.move_to(*sim.solve(pointing_down(Eigen::Vector3d(start.x(), start.y(), z), M_PI_2)), ArmLimits{});
    sim.wait(0.3);
    sim.command_gripper(0.0, force_n);
    sim.wait(1.0);
    ASSERT_GT(sim.gripper_opening(), 0.03) << "closed on the box's 50 mm side";
    double squeeze[2] = {0.0, 0.0};
    const int fingers[2] = {mj_name2id(model.get(), mjOBJ_BODY, "finger_left"),
                            mj_name2id(model.get(), mjOBJ_BODY, "finger_right")};
    for (int i = 0; i < data->ncon; ++i) {
      const mjContact& c = data->contact[i];
      const int b1 = model->geom_bodyid[c.geom1], b2 = model->geom_bodyid[c.geom2];
      if (b1 != box && b2 != box) continue;
      mjtNum f[6];
      mj_contactForce(model.get(), data.get(), i, f);
      for (int k = 0; k < 2; ++k)
        if (b1 == fingers[k] || b2 == fingers[k]) squeeze[k] += f[0];
    }
    EXPECT_NEAR(squeeze[0], force_n, 0.05 * force_n) << "left finger";
    EXPECT_NEAR(squeeze[1], force_n, 0.05 * force_n) << "right finger";
  }
}

// The finger drive is stable at the cell's step: fingers held part open (off
// their joint limit, as before a grasp) stay still, and a closing ramp at the
// cell's finger speed (75 mm/s a finger, the trial cell's 150 mm/s opening
// change) is followed without the force flipping sign. With the earlier
// velocity term (200 N s/m, explicit in MuJoCo 2.2.2's Euler) the open fingers
// buzzed at 0.5 m/s and the force flipped every step.
TEST(Arm, GripperDriveIsStableAtTheStep) {
  ModelPtr model = load_model(data_dir() + "/scenes/hold_test.xml");
  DataPtr data = make_data(model.get());
  SimArm sim(model.get(), data.get(), ur5());
  sim.set_joints(home());
  const int act = mj_name2id(model.get(), mjOBJ_ACTUATOR, "gripper");
  const int dof = model->jnt_dofadr[mj_name2id(model.get(), mjOBJ_JOINT, "finger_left")];
  ASSERT_GE(act, 0);
  sim.command_gripper(0.06, 50.0);
  const double start = data->ctrl[act];  // the left finger's command, 12.5 mm in
  sim.wait(0.5);
  double open_speed = 0.0;
  sim.wait(0.5, [&] { open_speed = std::max(open_speed, std::abs(data->qvel[dof])); });
  EXPECT_LT(open_speed, 1e-3) << "open fingers held still move (m/s)";
  double ramp_speed = 0.0, last_force = 0.0;
  int flips = 0;
  const double dt = model->opt.timestep;
  const int steps = static_cast<int>(0.3 / dt);  // 22.5 mm a finger, in the air
  for (int k = 1; k <= steps; ++k) {
    data->ctrl[act] = start + 0.075 * k * dt;
    sim.wait(dt);
    ramp_speed = std::max(ramp_speed, std::abs(data->qvel[dof]));
    const double force = data->actuator_force[act];
    if (k > 1 && force * last_force < 0) ++flips;
    last_force = force;
  }
  EXPECT_LT(ramp_speed, 0.09) << "a finger on the 75 mm/s ramp (m/s)";
  EXPECT_EQ(flips, 0) << "the drive's force changed sign on the ramp";
}

// Each finger's pad is a row of capsules along the finger (MuJoCo 2.2.2's
// box-box contact has bugs); they overlap, so the pad's face has no groove,
// only a cusp at most 3 mm deep: with two capsules 15 mm apart, the 7 mm
// groove between them was a ledge a screwdriver's shaft rested on after the
// fingers opened (table1_2, repeat 6).
TEST(Gripper, ThePadsOfAFingerOverlapWithoutAGroove) {
  ModelPtr model = load_model(data_dir() + "/scenes/hold_test.xml");
  const mjModel* m = model.get();
  for (const char* finger : {"finger_left", "finger_right"}) {
    const int body = mj_name2id(m, mjOBJ_BODY, finger);
    ASSERT_GE(body, 0);
    std::vector<std::pair<double, double>> pads;  // (position along the finger, radius)
    for (int g = 0; g < m->ngeom; ++g) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, g);
      if (m->geom_bodyid[g] == body && name && std::string(name).find("_pad_") != std::string::npos) {
        ASSERT_EQ(m->geom_type[g], mjGEOM_CAPSULE) << name;
        pads.emplace_back(m->geom_pos[3 * g + 2], m->geom_size[3 * g]);
      }
    }
    ASSERT_GE(pads.size(), 2u) << finger;
    std::sort(pads.begin(), pads.end());
    for (std::size_t i = 1; i < pads.size(); ++i) {
      const double d = pads[i].first - pads[i - 1].first, r = std::min(pads[i].second, pads[i - 1].second);
      EXPECT_LT(d - pads[i].second - pads[i - 1].second, 0.0)
          << finger << ": a groove between pads " << i - 1 << " and " << i << " (m)";
      // Between two equal capsules d apart, the face dips r - sqrt(r^2 - d^2 / 4).
      EXPECT_LT(r - std::sqrt(std::max(0.0, r * r - 0.25 * d * d)), 0.003) << finger << ": the cusp's depth (m)";
    }
  }
}

TEST(ArmHold, Box) { hold("hold_box", 0.03, 60.0); }
TEST(ArmHold, Cylinder) { hold("hold_cylinder", 0.06, 60.0); }
TEST(ArmHold, Sphere) { hold("hold_sphere", 0.03, 60.0); }

}  // namespace
}  // namespace binpick::sim
