// GDI+ on frames the cell renders as a real cell would see them (issue 15,
// item 3): the overhead Kinect with its own noise model and with others (a
// Gaussian; the structured-light model with a shorter and a longer
// baseline), the camera at an angle over the tote, and objects thinner than
// the depth margin. Judged against the ground truth of each frame: where a
// grasp's palm is and where the open fingers go down (the span it measured
// beside the target's silhouette is printed, not judged).
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "binpick/core/planner.hpp"
#include "binpick/core/task_space.hpp"
#include "binpick/objects/catalog.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/kinect_noise.hpp"
#include "binpick/sim/trial_cell.hpp"
#include "sim/frame_truth.hpp"

namespace binpick {
namespace {

using test::FrameTruth;
using test::Seen;

const objects::Catalog& catalog() {
  static const objects::Catalog c = objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  return c;
}

constexpr int kFrames = 10;

// The experiments' plan (scenes/experiments: l_v 30 px, depth margin 25 mm,
// fingertips at most 40 mm down) with GDI+'s stage 5.
PlanConfig gdi_plus_config() {
  PlanConfig c;
  c.planner = PlannerKind::kGdiPlus;
  c.gripper.max_finger_depth_m = 0.04;
  return c;
}

// The target's silhouette along the grasp's closing line in the noise-free
// frame [m]: from the palm pixel out to each side, the last pixel of the
// body seen at the palm (a gap of up to 2 px, a neighbour's edge or a
// dropout, is walked over), at the palm's depth.
double true_span_m(const FrameTruth& truth, const Grasp& g, int target) {
  double ends[2] = {0, 0};
  for (int s = 0; s < 2; ++s) {
    int gap = 0;
    for (double d = 0; d < 200 && gap <= 2; d += 1.0) {
      if (truth.body_at(test::along_closing_line(g, s == 0 ? -1.0 : 1.0, d)) == target) {
        ends[s] = d;
        gap = 0;
      } else {
        ++gap;
      }
    }
  }
  const double px_per_m = g.opening_px / std::max(g.opening_m, 1e-6);
  return (ends[0] + ends[1] + 1.0) / px_per_m;
}

struct Tally {
  int frames = 0, frames_with_grasp = 0, grasps = 0;
  int centre[4] = {0, 0, 0, 0};  // by Seen
  int fingers_clear = 0;         // both open fingers reach their planned depth in the true scene
  std::vector<double> span_error_mm;  // planned span less the target's silhouette along the line
  std::string where;  // the first few misses, for the message

  std::string text(const std::string& what) const {
    std::vector<double> e = span_error_mm;
    std::sort(e.begin(), e.end());
    const auto at = [&e](double q) {
      return e.empty() ? NAN : e[static_cast<std::size_t>(q * static_cast<double>(e.size() - 1))];
    };
    return what + ": grasps in " + std::to_string(frames_with_grasp) + " of " + std::to_string(frames) +
           " frames, " + std::to_string(grasps) + " grasps; palm on an object " + std::to_string(centre[0]) +
           ", the floor " + std::to_string(centre[1]) + ", a wall or rim " + std::to_string(centre[2]) +
           ", outside " + std::to_string(centre[3]) + "; span less silhouette (mm) p10 " + std::to_string(at(0.1)) +
           ", median " + std::to_string(at(0.5)) + ", p90 " + std::to_string(at(0.9)) +
           "; both open fingers reach their depth " + std::to_string(fingers_clear);
  }
};

void count(const FrameTruth& truth, const PlanConfig& config, const PlanResult& result, std::uint64_t seed,
           Tally& t) {
  ++t.frames;
  if (!result.grasps.empty()) ++t.frames_with_grasp;
  for (const Grasp& g : result.grasps) {
    ++t.grasps;
    const Seen s = truth.at(g.centre_px);
    ++t.centre[static_cast<int>(s)];
    const int target = truth.body_at(g.centre_px);
    if (s != Seen::kObject) {
      if (t.where.size() < 500)
        t.where += "\n  seed " + std::to_string(seed) + " rank " + std::to_string(g.rank) + ": palm on " +
                   test::name(s);
      continue;
    }
    t.span_error_mm.push_back(1000.0 * (g.opening_m - true_span_m(truth, g, target)));
    // Where the open fingers go down: their middle, half the opening (span
    // + margin, at most the stroke) plus half a finger from the palm.
    const double px_per_m = g.opening_px / std::max(g.opening_m, 1e-6);
    const double open_m = std::min(g.opening_m + config.gdi_plus.opening_margin_m, config.gripper.max_opening_m);
    const double d_px = (0.5 * open_m + 0.5 * config.gdi_plus.finger_thickness_m) * px_per_m;
    // In the true scene, along the camera's rays there (the grasp's
    // approach), nothing stands above the fingertips' planned depth (3 mm
    // allowed: GDI+'s floor_noise_m): not the target, not a neighbour.
    const double tips_m = truth.depth_at(g.centre_px) + g.finger_depth_m - config.gdi_plus.floor_noise_m;
    const auto clear = [&](double side) {
      const float z = static_cast<float>(truth.depth_at(test::along_closing_line(g, side, d_px)));
      return !is_valid_depth(z) || z >= tips_m;
    };
    if (clear(-1) && clear(1)) ++t.fingers_clear;
  }
}

// The frame as a planner gets it: `noise` on the rendered depth, the
// camera's model; the region of interest is the caller's.
PlanInput noisy_input(const FrameTruth& truth, const sim::Frame& frame, const synth::KinectNoiseConfig& noise,
                      std::uint64_t seed) {
  PlanInput input;
  input.camera = truth.camera;
  input.depth = synth::apply_depth_noise(noise, frame.depth, truth.camera.intrinsics, seed);
  return input;
}

struct Condition {
  std::string name;
  std::string camera = "kinect";
  synth::KinectNoiseConfig noise;
};

std::vector<Condition> overhead_conditions() {
  std::vector<Condition> c(5);
  c[0].name = "Kinect V1 (baseline 75 mm)";
  c[1].name = "structured light, baseline 50 mm";
  c[1].noise.baseline_m = 0.05;
  c[2].name = "structured light, baseline 150 mm";
  c[2].noise.baseline_m = 0.15;
  c[3].name = "Gaussian, 2.7 mm";
  c[3].noise.model = synth::NoiseModel::kGaussian;
  c[3].noise.gaussian_sigma_m = 0.0027;
  c[4].name = "Gaussian, 6 mm";
  c[4].noise.model = synth::NoiseModel::kGaussian;
  c[4].noise.gaussian_sigma_m = 0.006;
  return c;
}

// 10 clutter scenes of 6 objects in the bin (objects at least 25 mm in
// their smallest dimension: the depth margin's), the overhead Kinect's frame
// under each noise model, planned on the task-space polygon as the trials
// plan.
TEST(GdiPlusFrames, OverheadUnderFiveNoiseModelsPalmsOnObjectsFingersReachTheirDepth) {
  sim::SceneGenConfig scene;
  scene.objects = 6;
  scene.min_smallest_dimension_m = 0.025;
  const PlanConfig config = gdi_plus_config();
  const std::vector<Condition> conditions = overhead_conditions();
  std::vector<Tally> tally(conditions.size());
  for (std::uint64_t seed = 1; seed <= kFrames; ++seed) {
    auto cell = sim::generate_scene(scene, catalog(), seed, {});
    const sim::Frame frame = cell->render_camera("kinect", {true, false, true});
    const FrameTruth truth = FrameTruth::of(*cell, "kinect", frame);
    for (std::size_t i = 0; i < conditions.size(); ++i) {
      PlanInput input = noisy_input(truth, frame, conditions[i].noise, seed);
      input.roi = sim::task_space_roi(cell->model(), cell->data(), truth.camera);
      count(truth, config, plan(config, input, seed), seed, tally[i]);
    }
  }
  std::string figures;
  for (std::size_t i = 0; i < conditions.size(); ++i) figures += tally[i].text(conditions[i].name) + "\n";
  std::cout << figures;
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const Tally& t = tally[i];
    SCOPED_TRACE(conditions[i].name);
    // A grasp in (nearly) every frame, and every palm on an object.
    EXPECT_GE(t.frames_with_grasp, kFrames - 1) << figures;
    EXPECT_EQ(t.centre[static_cast<int>(Seen::kObject)], t.grasps) << figures << t.where;
    // Where GDI+ puts the open fingers, the true scene lets them down to the
    // depth it planned (every grasp here, under all five models). The span
    // it measures is where a finger gets 15 mm below the palm point, inside
    // the silhouette of a rounded side (median 5-12 mm narrower); the 20 mm
    // it opens wider covers that.
    EXPECT_GE(10 * t.fingers_clear, 9 * t.grasps) << figures;
  }
}

// The same scenes seen by kinect_tilted (an angle over the tote, its walls
// in view), the task-space a world box 1 cm inside the tote's inner faces.
TEST(GdiPlusFrames, TiltedCameraOverTheTotePalmsOnObjectsNotOnWalls) {
  sim::SceneGenConfig scene;
  scene.objects = 6;
  scene.min_smallest_dimension_m = 0.025;
  const PlanConfig config = gdi_plus_config();
  Tally t;
  for (std::uint64_t seed = 1; seed <= kFrames; ++seed) {
    auto cell = sim::generate_scene(scene, catalog(), seed, {});
    const sim::Frame frame = cell->render_camera("kinect_tilted", {true, false, true});
    const FrameTruth truth = FrameTruth::of(*cell, "kinect_tilted", frame);
    PlanInput input = noisy_input(truth, frame, synth::KinectNoiseConfig{}, seed);
    const TaskSpaceBox box = TaskSpaceBox::axis_aligned(truth.floor_min + Eigen::Vector3d(0.01, 0.01, -0.03),
                                                        truth.floor_max + Eigen::Vector3d(-0.01, -0.01, 0.3));
    input.roi = RegionOfInterest({}, task_space_box_mask(box, input.camera, input.depth));
    count(truth, config, plan(config, input, seed), seed, t);
  }
  const std::string figures = t.text("kinect_tilted, Kinect V1");
  std::cout << figures << "\n";
  EXPECT_GE(t.frames_with_grasp, kFrames - 1) << figures;
  EXPECT_EQ(t.centre[static_cast<int>(Seen::kObject)], t.grasps) << figures << t.where;
  // Where the fingers go down GDI+ is less sure at an angle: 25 of 36 grasps
  // here, where the overhead frames give all (and the same tilted frames
  // without noise 25 of 25). The Kinect's noise grows with the slant of a
  // surface to the rays, and at an angle every top face is slanted; GDI+
  // reads depth along the rays as the overhead camera's height (README:
  // GDI+). A floor under that figure, not a target.
  EXPECT_GE(10 * t.fingers_clear, 6 * t.grasps) << figures;
}

// Objects thinner than the depth margin (25 mm) alone in the bin: stage 2's
// first level keeps only line poses whose centre stands 25 mm above the
// background, so GDI+ (stages 1-4 kept) hardly sees such an object; where it
// sees none it must say why, and never put a palm on the floor (here: 2 of
// 10 frames give grasps, their palms on the objects; the 8 others keep a
// few noisy poses whose clusters GDI+ rejects, mostly as wider than the
// stroke: no edge within reach).
TEST(GdiPlusFrames, ObjectsThinnerThanTheDepthMarginGiveNoGraspOnTheFloor) {
  std::vector<std::string> thin;
  for (const auto& e : catalog().objects) {
    if (e.dimensions_m.minCoeff() < 0.025) thin.push_back(e.name);
  }
  ASSERT_GE(thin.size(), 3u);
  sim::SceneGenConfig scene;
  scene.objects = 3;
  scene.pool = thin;
  const PlanConfig config = gdi_plus_config();
  Tally t;
  int said_why = 0;
  for (std::uint64_t seed = 1; seed <= kFrames; ++seed) {
    auto cell = sim::generate_scene(scene, catalog(), seed, {});
    const sim::Frame frame = cell->render_camera("kinect", {true, false, true});
    const FrameTruth truth = FrameTruth::of(*cell, "kinect", frame);
    PlanInput input = noisy_input(truth, frame, synth::KinectNoiseConfig{}, seed);
    input.roi = sim::task_space_roi(cell->model(), cell->data(), truth.camera);
    const PlanResult result = plan(config, input, seed);
    if (result.grasps.empty() && !result.reason.empty()) ++said_why;
    if (result.grasps.empty()) std::cout << "seed " << seed << ": " << result.reason << "\n";
    count(truth, config, result, seed, t);
  }
  const std::string figures = t.text("thin objects (" + std::to_string(thin.size()) + " of the catalogue)");
  std::cout << figures << "\n";
  EXPECT_EQ(t.centre[static_cast<int>(Seen::kFloor)], 0) << figures << t.where;
  EXPECT_EQ(t.centre[static_cast<int>(Seen::kWallOrRim)], 0) << figures << t.where;
  EXPECT_EQ(said_why, t.frames - t.frames_with_grasp) << figures;
}

}  // namespace
}  // namespace binpick
