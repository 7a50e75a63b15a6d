// The UR5 URDF read by ArmModel: its forward kinematics against an independent standard-DH
// implementation, the Jacobian against finite differences, the masses and limits against
// FACTS.md, and clear errors for bad URDF input.
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "binpick/robot/kinematics.hpp"
#include "binpick/robot/ur_ik.hpp"

namespace fs = std::filesystem;
using binpick::robot::ArmModel;
using binpick::robot::Joints;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Standard DH, written out as the textbook 4 x 4 matrix (independent of the library's code):
// A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Matrix4d dh_matrix(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0.0, sa, ca, d,                  //
      0.0, 0.0, 0.0, 1.0;
  return A;
}

// UR5 (CB3) from FACTS.md.
Eigen::Matrix4d ur5_dh_fk(const Joints& q) {
  const double d[6] = {0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
  const double alpha[6] = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) T = T * dh_matrix(q[i], d[i], a[i], alpha[i]);
  return T;
}

double rotation_error(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rb) {
  return Eigen::AngleAxisd(Ra.transpose() * Rb).angle();
}

Joints random_joints(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Joints q;
  for (int i = 0; i < 6; ++i) q[i] = u(rng);
  return q;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Replaces the first occurrence of `from`, failing the test if there is none.
std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

ArmModel load_ur5() { return ArmModel::from_urdf_file(BINPICK_UR5_URDF); }

// A per-test scratch folder for broken URDF files.
class BadUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("binpick_robot_" + std::to_string(::getpid()) + "_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

  // Loading `path` throws std::runtime_error whose message names the file and contains `what`.
  static void expect_error(const std::string& path, const std::string& what) {
    try {
      (void)ArmModel::from_urdf_file(path);
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message;
    }
  }

  fs::path dir_;
};

}  // namespace

TEST(ArmModel, ReadsTheUr5Chain) {
  const ArmModel ur5 = load_ur5();
  const ArmModel& m = ur5;
  EXPECT_EQ(m.robot_name(), "ur5");
  EXPECT_EQ(m.source(), BINPICK_UR5_URDF);
  const std::array<std::string, 6> joints = {"shoulder_pan_joint", "shoulder_lift_joint",
                                             "elbow_joint",        "wrist_1_joint",
                                             "wrist_2_joint",      "wrist_3_joint"};
  const std::array<std::string, 6> links = {"shoulder_link", "upper_arm_link", "forearm_link",
                                            "wrist_1_link",  "wrist_2_link",   "wrist_3_link"};
  EXPECT_EQ(m.joint_names(), joints);
  EXPECT_EQ(m.link_names(), links);
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(m.joint_axis(i).isApprox(Eigen::Vector3d::UnitZ())) << i;
  }
  EXPECT_TRUE(m.X_link6_tip().isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_NO_THROW(binpick::robot::check_matches_dh(m, binpick::robot::UrDh{}));
}

TEST(ArmModel, ForwardKinematicsEqualsStandardDh) {
  const ArmModel ur5 = load_ur5();
  std::mt19937_64 rng(20240601);
  double max_pos = 0.0, max_rot = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const Joints q = random_joints(rng, -2 * kPi, 2 * kPi);
    const Eigen::Isometry3d X = ur5.forward(q);
    const Eigen::Matrix4d T = ur5_dh_fk(q);
    max_pos = std::max(max_pos, (X.translation() - T.block<3, 1>(0, 3)).norm());
    max_rot = std::max(max_rot, rotation_error(X.linear(), T.block<3, 3>(0, 0)));
  }
  EXPECT_LT(max_pos, 1e-9);
  EXPECT_LT(max_rot, 1e-9);
  RecordProperty("max_position_error_m", std::to_string(max_pos));
  RecordProperty("max_rotation_error_rad", std::to_string(max_rot));
}

TEST(ArmModel, ZeroPoseIsTheStretchedArm) {
  const ArmModel ur5 = load_ur5();
  // At q = 0 the UR5 lies along -x: x = a2 + a3, y = -(d4 + d6), z = d1 - d5.
  const Eigen::Vector3d p = ur5.forward(Joints::Zero()).translation();
  EXPECT_NEAR(p.x(), -0.425 - 0.39225, 1e-12);
  EXPECT_NEAR(p.y(), -(0.10915 + 0.0823), 1e-12);
  EXPECT_NEAR(p.z(), 0.089159 - 0.09465, 1e-12);
}

TEST(ArmModel, LinkFramesEndAtTheTool) {
  const ArmModel ur5 = load_ur5();
  std::mt19937_64 rng(7);
  for (int n = 0; n < 100; ++n) {
    const Joints q = random_joints(rng, -kPi, kPi);
    const auto frames = ur5.link_frames(q);
    EXPECT_TRUE((frames[5] * ur5.X_link6_tip()).isApprox(ur5.forward(q), 1e-14));
    // Link 2's frame is on the shoulder, at the height d1 on the base axis, for every q.
    EXPECT_NEAR((frames[1].translation() - Eigen::Vector3d(0, 0, 0.089159)).norm(), 0.0, 1e-12);
  }
}

TEST(ArmModel, JacobianMatchesFiniteDifferences) {
  const ArmModel ur5 = load_ur5();
  std::mt19937_64 rng(11);
  const double h = 1e-6;
  for (int n = 0; n < 200; ++n) {
    const Joints q = random_joints(rng, -2 * kPi, 2 * kPi);
    const binpick::robot::Jacobian J = ur5.jacobian(q);
    for (int i = 0; i < 6; ++i) {
      Joints qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Xp = ur5.forward(qp);
      const Eigen::Isometry3d Xm = ur5.forward(qm);
      const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
      // Spatial angular velocity: the rotation taking Xm to Xp, expressed in the base frame.
      const Eigen::AngleAxisd dR(Xp.linear() * Xm.linear().transpose());
      const Eigen::Vector3d w = dR.angle() * dR.axis() / (2 * h);
      EXPECT_LT((J.block<3, 1>(0, i) - v).norm(), 1e-6) << "joint " << i;
      EXPECT_LT((J.block<3, 1>(3, i) - w).norm(), 1e-6) << "joint " << i;
    }
  }
}

TEST(ArmModel, MassesAndComsMatchFacts) {
  const ArmModel ur5 = load_ur5();
  struct Expected {
    const char* link;
    double mass;
    Eigen::Vector3d com;
  };
  // FACTS.md "UR5 (CB3)"; the base COM is not published (ours: the base cylinder's centre).
  const Expected expected[] = {
      {"base_link", 4.0, {0, 0, 0.035}},
      {"shoulder_link", 3.7, {0, -0.00193, -0.02561}},
      {"upper_arm_link", 8.393, {-0.2125, 0, 0.11336}},
      {"forearm_link", 2.275, {-0.24225, 0, 0.0265}},
      {"wrist_1_link", 1.219, {0, -0.01634, -0.0018}},
      {"wrist_2_link", 1.219, {0, 0.01634, -0.0018}},
      {"wrist_3_link", 0.1879, {0, 0, -0.001159}},
  };
  const auto& inertials = ur5.inertials();
  ASSERT_EQ(inertials.size(), 7U);  // tool0 is a massless frame
  for (std::size_t i = 0; i < 7; ++i) {
    const auto& in = inertials[i];
    EXPECT_EQ(in.link, expected[i].link);
    EXPECT_DOUBLE_EQ(in.mass, expected[i].mass) << in.link;
    EXPECT_LT((in.com - expected[i].com).norm(), 1e-12) << in.link;
    // Physically valid inertia: symmetric, positive definite, triangle inequality.
    EXPECT_TRUE(in.inertia.isApprox(in.inertia.transpose())) << in.link;
    const Eigen::Vector3d ev =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(in.inertia).eigenvalues();
    EXPECT_GT(ev.minCoeff(), 0.0) << in.link;
    EXPECT_LE(ev[2], ev[0] + ev[1] + 1e-15) << in.link;
  }
  // The arm COMs lie along the links (x between the proximal joint and the next one), which is
  // what tells the frames the COMs are quoted in: each link's proximal joint frame.
  EXPECT_GT(inertials[2].com.x(), -0.425);
  EXPECT_LT(inertials[2].com.x(), 0.0);
  EXPECT_GT(inertials[3].com.x(), -0.39225);
  EXPECT_LT(inertials[3].com.x(), 0.0);
}

TEST(ArmModel, LimitsMatchFacts) {
  const ArmModel ur5 = load_ur5();
  const auto& limits = ur5.limits();
  for (int i = 0; i < 6; ++i) {
    const double range = i == 2 ? kPi : 2 * kPi;  // the elbow is limited to +-pi
    EXPECT_NEAR(limits[i].lower, -range, 1e-12) << i;
    EXPECT_NEAR(limits[i].upper, range, 1e-12) << i;
    EXPECT_NEAR(limits[i].velocity, kPi, 1e-12) << i;  // 180 deg/s
    EXPECT_DOUBLE_EQ(limits[i].effort, i < 3 ? 150.0 : 28.0) << i;
  }
}

TEST(ArmModel, DhCheckCatchesDrift) {
  const ArmModel ur5 = load_ur5();
  binpick::robot::UrDh dh;
  dh.a2 = -0.42;
  try {
    binpick::robot::check_matches_dh(ur5, dh);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(BINPICK_UR5_URDF), std::string::npos) << e.what();
  }
  dh = binpick::robot::UrDh{};
  dh.d5 += 2e-9;
  EXPECT_THROW(binpick::robot::check_matches_dh(ur5, dh), std::runtime_error);
  dh.d5 = binpick::robot::UrDh{}.d5 + 1e-10;
  EXPECT_NO_THROW(binpick::robot::check_matches_dh(ur5, dh));
}

TEST(ArmModel, ReadsFromAString) {
  const ArmModel ur5 = load_ur5();
  const ArmModel m = ArmModel::from_urdf_string(read_text(BINPICK_UR5_URDF), "inline");
  EXPECT_EQ(m.source(), "inline");
  const Joints q = (Joints() << 0.1, -0.2, 0.3, -0.4, 0.5, -0.6).finished();
  EXPECT_TRUE(m.forward(q).isApprox(ur5.forward(q), 1e-15));
}

TEST_F(BadUrdf, MissingFile) {
  expect_error((dir_ / "no_such_robot.urdf").string(), "cannot open");
}

TEST_F(BadUrdf, MalformedXml) {
  expect_error(write("broken.urdf", "<robot name=\"ur5\"><link name=\"base_link\">"),
               "not a valid URDF");
}

// urdfdom's reason is the message's, and nothing else is printed (its own
// handler printed every reason and its source line to stderr).
TEST_F(BadUrdf, UrdfdomsReasonIsInTheMessageAndNotOnStderr) {
  testing::internal::CaptureStderr();
  expect_error(write("nolimits.urdf", "<robot name=\"arm\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" "
                                      "type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>"),
               "not a valid URDF: Joint [j] is of type REVOLUTE but it does not specify limits");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

// Found by fuzz_urdf (tests/fuzz/regressions/urdf/joint_whose_child_is_its_parent_leaks):
// urdfdom's shared_ptr tree of a URDF with a loop outlived the model (a leak
// under ASan); and a loop above the tip would have been walked for ever.
TEST_F(BadUrdf, LoopsAreNeitherLeakedNorWalkedForEver) {
  const auto joint = [](const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
           "\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  };
  const std::string links = "<link name=\"base_link\"/><link name=\"a\"/><link name=\"tool0\"/><link name=\"y\"/>";
  // tool0 and y each the other's parent, apart from the tree under base_link.
  expect_error(write("loop.urdf", "<robot name=\"arm\">" + links + joint("j0", "base_link", "a") +
                                      joint("j1", "tool0", "y") + joint("j2", "y", "tool0") + "</robot>"),
               "the links above 'tool0' form a loop");
  // A joint whose child is its parent.
  expect_error(write("self.urdf", "<robot name=\"arm\">" + links + joint("j0", "base_link", "a") +
                                      joint("j1", "a", "tool0") + joint("j2", "y", "y") + "</robot>"),
               "6-joint arm is needed");
}

// Found by fuzz_urdf (tests/fuzz/regressions/urdf/utf8_lead_byte_at_the_end_overreads):
// TinyXML read past the end of a text ending in a UTF-8 lead byte. Text that
// is not UTF-8 is refused before it is parsed, saying where.
TEST_F(BadUrdf, TextThatIsNotUtf8IsRefusedSayingWhere) {
  const std::string good = read_text(BINPICK_UR5_URDF);
  expect_error(write("lead_at_end.urdf", good + "\xC9\xC9\xC9"), "not UTF-8 text: byte 0xC9 at offset " +
                                                                      std::to_string(good.size()));
  expect_error(write("latin1.urdf", "<robot name=\"caf\xE9\"/>"), "byte 0xE9 at offset 16");
  expect_error(write("nul.urdf", std::string("<robot name=\"a\"/>\0<x/>", 22)), "byte 0x00 at offset 17");
  expect_error(write("overlong.urdf", "<robot name=\"\xC0\xAF\"/>"), "byte 0xC0");
  expect_error(write("surrogate.urdf", "<robot name=\"\xED\xA0\x80\"/>"), "byte 0xED");
  // Well-formed multi-byte text is not refused for its encoding.
  try {
    (void)ArmModel::from_urdf_string("<robot name=\"caf\xC3\xA9 \xE2\x80\x94 \xF0\x9F\xA4\x96\"/>", "utf8");
    ADD_FAILURE() << "a URDF without links was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).find("UTF-8"), std::string::npos) << e.what();
  }
}

TEST_F(BadUrdf, NotAUrdf) {
  expect_error(write("other.xml", "<?xml version=\"1.0\"?><scene><box/></scene>"),
               "not a valid URDF");
}

TEST_F(BadUrdf, FiveJointChain) {
  // Freeze wrist 3: the chain base_link -> tool0 then has five revolute joints.
  const std::string text =
      replace_once(read_text(BINPICK_UR5_URDF), "<joint name=\"wrist_3_joint\" type=\"revolute\">",
                   "<joint name=\"wrist_3_joint\" type=\"fixed\">");
  expect_error(write("five.urdf", text), "has 5 revolute joints");
}

TEST_F(BadUrdf, PrismaticJoint) {
  const std::string text =
      replace_once(read_text(BINPICK_UR5_URDF), "<joint name=\"elbow_joint\" type=\"revolute\">",
                   "<joint name=\"elbow_joint\" type=\"prismatic\">");
  expect_error(write("prismatic.urdf", text), "prismatic");
}

TEST_F(BadUrdf, NoToolFrame) {
  std::string text = read_text(BINPICK_UR5_URDF);
  text = replace_once(text, "<child link=\"tool0\"/>", "<child link=\"tool_other\"/>");
  text = replace_once(text, "<link name=\"tool0\"/>", "<link name=\"tool_other\"/>");
  expect_error(write("no_tool0.urdf", text), "no link named 'tool0'");
}
