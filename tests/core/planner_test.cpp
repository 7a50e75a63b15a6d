#include "binpick/core/planner.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "binpick/sim/synthetic_scene.hpp"
#include "core/test_depth.hpp"

namespace binpick {
namespace {

double deg(double rad) { return rad * 180.0 / M_PI; }

PlanInput input_of(const synth::Scene& scene, double noise_sigma_m = 0.0) {
  PlanInput input;
  input.depth = synth::render(scene).depth;
  if (noise_sigma_m > 0) synth::add_gaussian_noise(input.depth, noise_sigma_m, 11);
  input.camera = scene.camera;
  input.roi = scene.roi;
  return input;
}

synth::Scene box_scene(double yaw_rad) {
  synth::Scene scene = synth::builtin_scene("box");
  scene.shapes = {synth::resting_box(0.0, 0.0, yaw_rad, {0.10, 0.03, 0.03})};
  return scene;
}

class IsolatedBox : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(IsolatedBox, ClosesAcrossTheShortSideAtTheCentre) {
  const auto [yaw_deg, noise] = GetParam();
  const double yaw = yaw_deg * M_PI / 180.0;
  PlanConfig config;
  config.kmeans.clusters = 1;  // K = the number of objects when separated
  const PlanResult r = plan(config, input_of(box_scene(yaw), noise), 0);
  ASSERT_TRUE(r.ok()) << r.reason;
  const Grasp& g = r.grasps.front();
  // The box's minor axis in the world, and the angle between two lines.
  const Eigen::Vector3d minor(std::cos(yaw + M_PI_2), std::sin(yaw + M_PI_2), 0.0);
  const double off = deg(std::acos(std::min(1.0, std::abs(minor.dot(g.closing_world)))));
  EXPECT_LT(off, 5.0) << "closing " << g.closing_world.transpose();
  EXPECT_LT(g.centre_world_m.head<2>().norm(), 0.01) << g.centre_world_m.transpose();
  EXPECT_NEAR(g.centre_world_m.z(), 0.03, 0.005);
  // Top-down approach, an opening of l_v at the palm depth, and room for
  // the fingers beside a 3 cm tall box.
  EXPECT_NEAR(g.approach_world.z(), -1.0, 1e-9);
  EXPECT_NEAR(g.opening_m, 30.0 * g.gdi.z_centre_m / 525.0, 1e-9);
  EXPECT_GT(g.finger_depth_m, 0.02);
  // Eq. 2 as printed takes the largest of 64 deviations: with noise it
  // reads high by about 2.5 sigma. The default score (the text's share of
  // positive deviations) finds every finger sample free beside the box.
  EXPECT_NEAR(g.gdi.max_deviation_m, 0.03 + 2.5 * noise, 0.004 + 2.0 * noise);
  EXPECT_EQ(config.gdi.score, GdiScore::kFreeFraction);
  EXPECT_DOUBLE_EQ(g.score, 1.0);
  config.gdi.score = GdiScore::kMaxDeviation;
  const PlanResult printed = plan(config, input_of(box_scene(yaw), noise), 0);
  ASSERT_TRUE(printed.ok()) << printed.reason;
  EXPECT_NEAR(printed.grasps.front().score, 0.03 + 2.5 * noise, 0.004 + 2.0 * noise);
}

INSTANTIATE_TEST_SUITE_P(Yaws, IsolatedBox,
                         ::testing::Combine(::testing::Values(0.0, 30.0, 60.0, 90.0, 135.0),
                                            ::testing::Values(0.0, 0.0027)));

TEST(Plan, SeparatedObjectsGetOneTopGraspEach) {
  const synth::Scene scene = synth::builtin_scene("separated");
  const cv::Mat1i labels = synth::render(scene).labels;
  PlanConfig config;
  config.kmeans.clusters = static_cast<int>(scene.shapes.size());
  config.top_n = config.kmeans.clusters;
  const PlanResult r = plan(config, input_of(scene), 0);
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_EQ(r.grasps.size(), scene.shapes.size());
  std::set<int> objects;
  for (const Grasp& g : r.grasps) {
    objects.insert(labels(int(std::lround(g.centre_px.y)), int(std::lround(g.centre_px.x))));
  }
  EXPECT_EQ(objects.size(), scene.shapes.size());
  EXPECT_EQ(objects.count(-1), 0u) << "a grasp on the floor";
}

// A segmentation image as the task-space: one object's pixels, grown so the
// floor around it is in (the background is fitted inside the region), keep
// every grasp on that object.
TEST(Plan, AMaskKeepsTheGraspsInsideIt) {
  const synth::Scene scene = synth::builtin_scene("separated");
  const cv::Mat1i labels = synth::render(scene).labels;
  PlanInput input = input_of(scene);
  input.roi = {};
  cv::Mat1b object;
  cv::compare(labels, 0, object, cv::CMP_EQ);
  cv::dilate(object, input.roi.mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {31, 31}));
  PlanConfig config;
  config.top_n = 5;
  const PlanResult r = plan(config, input, 0);
  ASSERT_TRUE(r.ok()) << r.reason;
  for (const Grasp& g : r.grasps) {
    EXPECT_EQ(labels(int(std::lround(g.centre_px.y)), int(std::lround(g.centre_px.x))), 0)
        << "grasp " << g.rank << " off the masked object";
  }
  EXPECT_EQ(cv::countNonZero(r.stages.roi_mask), cv::countNonZero(input.roi.mask));
}

// Stage 5 alone on clusters given from outside (the simulation's true
// segmentation): the box's centre with its major axis gives plan()'s grasp;
// the axis across the box closes along its 10 cm side and scores lower; a
// cluster on the floor is rejected; none proposed is nothing to plan on.
TEST(RankClusters, GivenClustersAreScoredRankedAndCheckedAsPlanDoes) {
  const PlanInput input = input_of(box_scene(0.0));
  PlanConfig config;
  config.kmeans.clusters = 1;
  const PlanResult planned = plan(config, input, 0);
  ASSERT_TRUE(planned.ok()) << planned.reason;
  const cv::Point2d centre = planned.stages.clustering.centroids[0];
  const double phi = planned.stages.axes[0].phi_rad;
  const PlanResult r = rank_clusters(
      config, input, {{centre + cv::Point2d(200, 0), phi, 10}, {centre, phi + M_PI_2, 10}, {centre, phi, 10}}, 0);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.counts.candidates, 3);
  EXPECT_EQ(r.counts.rejected_candidates, 1);  // on the floor
  ASSERT_EQ(r.grasps.size(), 2u);
  EXPECT_NEAR(r.grasps[0].closing_world.dot(planned.grasps[0].closing_world), 1.0, 1e-12);
  EXPECT_NEAR((r.grasps[0].centre_world_m - planned.grasps[0].centre_world_m).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.grasps[0].score, planned.grasps[0].score);
  EXPECT_GT(r.grasps[0].score, r.grasps[1].score);
  EXPECT_TRUE(r.stages.samples.empty());
  const PlanResult none = rank_clusters(config, input, {}, 0);
  EXPECT_EQ(none.status, PlanStatus::kNothingAboveBackground);
}

TEST(Plan, RanksByScoreAndNumbersFromOne) {
  PlanConfig config;
  const PlanResult r = plan(config, input_of(synth::builtin_scene("clutter")), 0);
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_LE(r.grasps.size(), 5u);
  for (std::size_t i = 0; i < r.grasps.size(); ++i) {
    EXPECT_EQ(r.grasps[i].rank, int(i) + 1);
    if (i > 0) {
      EXPECT_GE(r.grasps[i - 1].score, r.grasps[i].score);
    }
  }
  EXPECT_EQ(r.counts.sampled, config.sampling.count);
  EXPECT_EQ(r.counts.sampled, r.counts.removed_level1 + r.counts.removed_level2 + r.counts.survivors);
  EXPECT_EQ(r.counts.clusters, config.kmeans.clusters);
  EXPECT_EQ(r.stages.candidates.size(), std::size_t(r.counts.clusters));
}

TEST(Plan, SameSeedSameResultOtherSeedOtherSamples) {
  const PlanInput input = input_of(synth::builtin_scene("clutter"), 0.0027);
  const PlanResult a = plan(PlanConfig{}, input, 5);
  const PlanResult b = plan(PlanConfig{}, input, 5);
  const PlanResult c = plan(PlanConfig{}, input, 6);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].centre_px, b.grasps[i].centre_px);
    EXPECT_EQ(a.grasps[i].theta_rad, b.grasps[i].theta_rad);
    EXPECT_EQ(a.grasps[i].score, b.grasps[i].score);
  }
  EXPECT_EQ(a.stages.clustering.labels, b.stages.clustering.labels);
  EXPECT_NE(a.stages.samples.front().centre, c.stages.samples.front().centre);
}

TEST(Plan, AFloorAloneHasNothingAboveTheBackground) {
  PlanInput input{test::flat(1.3f), test::kinect_camera(), {}};
  const PlanResult r = plan(PlanConfig{}, input, 0);
  EXPECT_EQ(r.status, PlanStatus::kNothingAboveBackground);
  const std::string removed = "level 1 removed " + std::to_string(PlanConfig{}.sampling.count);
  EXPECT_NE(r.reason.find(removed), std::string::npos) << r.reason;
  EXPECT_TRUE(r.grasps.empty());
}

TEST(Plan, EveryPoseFilteredWhenTheFingersSeeNoDepth) {
  // A small disc ringed by invalid depth: every pose on it has its ends in
  // the ring.
  DepthImage depth = test::flat(1.3f);
  cv::circle(depth, {320, 240}, 40, cv::Scalar(0.0), cv::FILLED);
  cv::circle(depth, {320, 240}, 5, cv::Scalar(1.2), cv::FILLED);
  PlanInput input{depth, test::kinect_camera(), RegionOfInterest::rectangle(270, 190, 370, 290)};
  const PlanResult r = plan(PlanConfig{}, input, 0);
  EXPECT_EQ(r.status, PlanStatus::kEverythingFiltered) << r.reason;
  EXPECT_GT(r.counts.removed_level2, 0);
  EXPECT_EQ(r.counts.survivors, 0);
}

TEST(Plan, UnusableDepthIsInvalidInput) {
  PlanInput input{test::flat(0.0f), test::kinect_camera(), {}};
  EXPECT_EQ(plan(PlanConfig{}, input, 0).status, PlanStatus::kInvalidInput);
  input.depth = test::flat(1.3f);
  input.depth(10, 10) = -1.0f;
  const PlanResult r = plan(PlanConfig{}, input, 0);
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_NE(r.reason.find("negative"), std::string::npos);
}

TEST(Plan, SizeMismatchAndBadConfigThrow) {
  PlanInput input{test::flat(1.3f, 320, 240), test::kinect_camera(), {}};
  try {
    plan(PlanConfig{}, input, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("640 x 480"), std::string::npos) << e.what();
  }
  PlanConfig config;
  config.top_n = 0;
  input.depth = test::flat(1.3f);
  EXPECT_THROW(plan(config, input, 0), std::invalid_argument);
}

TEST(Plan, WorldFrameFollowsTheCameraPose) {
  const synth::Scene scene = box_scene(0.3);
  const PlanInput input = input_of(scene);
  PlanConfig config;
  config.kmeans.clusters = 1;
  const PlanResult r = plan(config, input, 0);
  ASSERT_TRUE(r.ok());
  const Grasp& g = r.grasps.front();
  EXPECT_LT((input.camera.X_world_camera * g.centre_camera_m - g.centre_world_m).norm(), 1e-12);
  const Eigen::Matrix3d R = g.X_world_grasp.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-9);
}

// GDI+ on the same box: the fingers close across its 3 cm side at its
// middle, the gripper opens to that width (not l_v), and the fingers go in
// the wanted 15 mm; a cluster whose axis is wrong (across the box) closes the
// right way still, both directions being tried.
TEST(Plan, GdiPlusClosesAcrossTheBoxAtItsWidth) {
  for (const double yaw_deg : {0.0, 30.0, 90.0, 135.0}) {
    const double yaw = yaw_deg * M_PI / 180.0;
    const PlanInput input = input_of(box_scene(yaw));
    PlanConfig config;
    config.planner = PlannerKind::kGdiPlus;
    config.kmeans.clusters = 1;
    const PlanResult r = plan(config, input, 0);
    ASSERT_TRUE(r.ok()) << yaw_deg << " deg: " << r.reason;
    const Grasp& g = r.grasps.front();
    const Eigen::Vector3d minor(std::cos(yaw + M_PI_2), std::sin(yaw + M_PI_2), 0.0);
    EXPECT_LT(deg(std::acos(std::min(1.0, std::abs(minor.dot(g.closing_world))))), 5.0) << yaw_deg << " deg";
    EXPECT_LT(g.centre_world_m.head<2>().norm(), 0.01) << g.centre_world_m.transpose();
    EXPECT_NEAR(g.opening_m, 0.03, 0.006) << yaw_deg << " deg";
    EXPECT_NEAR(g.finger_depth_m, config.gdi_plus.insertion_depth_m, 1e-9);
    EXPECT_DOUBLE_EQ(g.score, 1.0);
    EXPECT_NE(r.reason.find("best gdi_plus"), std::string::npos) << r.reason;
    const ClusterProposal wrong{r.stages.clustering.centroids[0], r.stages.axes[0].phi_rad + M_PI_2, 10};
    const PlanResult turned = rank_clusters(config, input, {wrong}, 0);
    ASSERT_TRUE(turned.ok()) << turned.reason;
    EXPECT_GT(std::abs(turned.grasps.front().closing_world.dot(minor)), std::cos(5.0 * M_PI / 180.0));
  }
}

TEST(Plan, EveryBaselinePlansBehindTheSameInterface) {
  const synth::Scene scene = synth::builtin_scene("separated");
  const cv::Mat1i labels = synth::render(scene).labels;
  for (PlannerKind kind : all_planners()) {
    PlanConfig config;
    config.planner = kind;
    const PlanResult r = plan(config, input_of(scene), 3);
    ASSERT_TRUE(r.ok()) << to_string(kind) << ": " << r.reason;
    EXPECT_FALSE(r.grasps.empty());
    if (kind != PlannerKind::kRandom) {
      const Grasp& g = r.grasps.front();
      EXPECT_GE(labels(int(std::lround(g.centre_px.y)), int(std::lround(g.centre_px.x))), 0)
          << to_string(kind) << " rank 1 is not on an object";
    }
  }
}

TEST(Plan, RectanglesWiderThanTheGripperAreRejected) {
  // l_v = 30 px is 7.3 cm at the box top; a gripper opening 5 cm cannot.
  PlanConfig config;
  config.kmeans.clusters = 1;
  config.gripper.max_opening_m = 0.05;
  const PlanResult r = plan(config, input_of(box_scene(0.0)), 0);
  EXPECT_EQ(r.status, PlanStatus::kEverythingFiltered);
  EXPECT_EQ(r.counts.rejected_candidates, 1);
  EXPECT_NE(r.reason.find("wider than the gripper"), std::string::npos) << r.reason;
}

TEST(Plan, PlannerNamesRoundTrip) {
  for (PlannerKind kind : all_planners()) EXPECT_EQ(planner_from_string(to_string(kind)), kind);
  EXPECT_FALSE(planner_from_string("gpd").has_value());
}

}  // namespace
}  // namespace binpick
