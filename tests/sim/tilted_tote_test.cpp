// A camera looking into the tote at an angle (the bin cell's kinect_tilted):
// with the task-space a box in the world inside the tote's inner faces, no
// grasp lands on a wall or a rim; without it, grasps do.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <array>
#include <cmath>
#include <iostream>
#include <string>

#include "binpick/core/planner.hpp"
#include "binpick/core/task_space.hpp"
#include "binpick/objects/catalog.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/kinect_noise.hpp"
#include "binpick/sim/trial_cell.hpp"
#include "sim/frame_truth.hpp"

namespace binpick {
namespace {

const objects::Catalog& catalog() {
  static const objects::Catalog c = objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  return c;
}

using test::FrameTruth;
using test::name;
using test::Seen;
using test::finger;

struct Tally {
  int frames = 0, grasps = 0;
  int centre[4] = {0, 0, 0, 0};   // by Seen
  int fingers_on_wall_or_rim = 0;
  std::string where;  // the first few grasps on a wall or rim, for the message
};

void count(const FrameTruth& truth, const PlanResult& result, std::uint64_t seed, const std::string& roi, Tally& t) {
  for (const Grasp& g : result.grasps) {
    ++t.grasps;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    const Seen s = truth.at(g.centre_px, &p);
    ++t.centre[static_cast<int>(s)];
    if ((s == Seen::kWallOrRim || s == Seen::kOutside) && t.where.size() < 600) {
      t.where += "\n  seed " + std::to_string(seed) + " " + roi + " rank " + std::to_string(g.rank) + " at (" +
                 std::to_string(g.centre_px.x) + ", " + std::to_string(g.centre_px.y) + ") px: " + name(s) +
                 ", world (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) +
                 ")";
    }
    for (double side : {-1.0, 1.0}) {
      if (truth.at(finger(g, side)) == Seen::kWallOrRim) ++t.fingers_on_wall_or_rim;
    }
  }
}

// 20 clutter scenes of 6 objects in the bin (seeds 1-20), each seen by
// kinect_tilted with Kinect V1 noise and planned three ways: the task-space
// a world box 1 cm inside the tote's inner faces, from 3 cm under the floor
// to 30 cm above it; the site task_space's floor projected into the image
// (the polygon binpick render writes for the overhead Kinect); the whole
// image.
TEST(TiltedTote, NoGraspOnAWallOrRimWithTheWorldBoxTaskSpaceIn20Frames) {
  sim::SceneGenConfig scene;
  scene.environment = "bin";
  scene.arrangement = sim::Arrangement::kClutter;
  scene.objects = 6;
  synth::KinectNoiseConfig noise;
  noise.model = synth::NoiseModel::kKinectV1;
  const PlanConfig config;

  Tally with_box, with_polygon, whole_image;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto cell = sim::generate_scene(scene, catalog(), seed, {});
    const sim::Frame frame = cell->render_camera("kinect_tilted", {true, false, true});
    const FrameTruth truth = FrameTruth::of(*cell, "kinect_tilted", frame);
    const std::array<Eigen::Vector3d, 4> corners = sim::task_space_corners(cell->model(), cell->data());
    ASSERT_GE(truth.bin_body, 0);

    PlanInput input;
    input.depth = synth::apply_depth_noise(noise, frame.depth, truth.camera.intrinsics, seed);
    input.camera = truth.camera;

    // The walls are in view: the projected floor polygon takes in some of
    // them (the near wall's rim and outer face stand in front of the floor).
    const RegionOfInterest polygon = sim::task_space_roi(cell->model(), cell->data(), truth.camera);
    const cv::Mat1b polygon_mask = make_roi_mask(polygon, input.depth.cols, input.depth.rows);
    int wall_pixels_in_polygon = 0;
    for (int r = 0; r < input.depth.rows; ++r)
      for (int c = 0; c < input.depth.cols; ++c)
        if (polygon_mask(r, c) && truth.at({double(c), double(r)}) == Seen::kWallOrRim) ++wall_pixels_in_polygon;
    EXPECT_GT(wall_pixels_in_polygon, 1000) << "seed " << seed;

    const TaskSpaceBox box = TaskSpaceBox::axis_aligned(truth.floor_min + Eigen::Vector3d(0.01, 0.01, -0.03),
                                                        truth.floor_max + Eigen::Vector3d(-0.01, -0.01, 0.3));
    input.roi = RegionOfInterest({}, task_space_box_mask(box, input.camera, input.depth));
    // The tote form of the same floor gives the same region.
    const cv::Mat1b tote_mask = task_space_box_mask(
        TaskSpaceBox::tote(corners, 0.3, 0.01, 0.03), input.camera,
        input.depth);
    EXPECT_EQ(cv::countNonZero(tote_mask != input.roi.mask), 0) << "seed " << seed;

    const PlanResult boxed = plan(config, input, seed);
    EXPECT_TRUE(boxed.ok()) << "seed " << seed << ": " << boxed.reason;
    count(truth, boxed, seed, "box", with_box);
    ++with_box.frames;

    input.roi = polygon;
    count(truth, plan(config, input, seed), seed, "polygon", with_polygon);
    ++with_polygon.frames;
    input.roi = RegionOfInterest::whole_image();
    count(truth, plan(config, input, seed), seed, "whole image", whole_image);
    ++whole_image.frames;
  }

  auto summary = [](const char* what, const Tally& t) {
    return std::string(what) + ": " + std::to_string(t.grasps) + " grasps in " + std::to_string(t.frames) +
           " frames, centres on an object " + std::to_string(t.centre[0]) + ", the floor " +
           std::to_string(t.centre[1]) + ", a wall or rim " + std::to_string(t.centre[2]) + ", outside the tote " +
           std::to_string(t.centre[3]) + "; finger ends on a wall or rim " + std::to_string(t.fingers_on_wall_or_rim);
  };
  const std::string figures = summary("world box", with_box) + "\n" + summary("image polygon", with_polygon) + "\n" +
                              summary("whole image", whole_image);
  std::cout << figures << "\n";
  EXPECT_EQ(with_box.frames, 20);
  EXPECT_EQ(with_box.grasps, 20 * config.top_n) << figures;
  EXPECT_EQ(with_box.centre[static_cast<int>(Seen::kWallOrRim)], 0) << figures << with_box.where;
  EXPECT_EQ(with_box.centre[static_cast<int>(Seen::kOutside)], 0) << figures << with_box.where;
  // The control: without the box, the same frames do put grasps there
  // (82 of the polygon's 100 and 72 of the whole image's on this machine).
  EXPECT_GT(with_polygon.centre[2] + with_polygon.centre[3], 20 * with_box.centre[2]) << figures;
  EXPECT_GE(with_polygon.centre[2] + with_polygon.centre[3], 20) << figures;
  EXPECT_GE(whole_image.centre[2] + whole_image.centre[3], 20) << figures;
  // A finger's end of the closing line may still see a wall or rim in the
  // image beside an object near it (8 of the box's 200 here: the rim stands
  // between the camera and the finger's place, so a finger coming in along
  // the optical axis would meet it). The box only keeps the centres off the
  // walls; the ends are many fewer than without it (164 and 110).
  EXPECT_LT(5 * with_box.fingers_on_wall_or_rim, with_polygon.fingers_on_wall_or_rim) << figures;
  EXPECT_LT(5 * with_box.fingers_on_wall_or_rim, whole_image.fingers_on_wall_or_rim) << figures;
}

}  // namespace
}  // namespace binpick
