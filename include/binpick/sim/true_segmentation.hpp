// GDI on the true segmentation: a stage ablation for the gap ledger
// (results/gap.md). The paper's stages 1-4 (sampling, filtering, k-means,
// axes) look for the objects and their axes in the depth image; here they
// are replaced by what they look for: one cluster per object the camera
// sees (at least PlanConfig::min_region_area_px pixels of it, in the
// task-space), centred on the centroid of its visible pixels, with the major
// axis of those pixels (stage 4's own moments, over the true segment). Stage
// 5, the GDI on the depth frame with its checks and ranking, is the core's
// (rank_clusters()). What GDI loses against this is what stages 1-4 lose.
// Simulation only: the segmentation is the renderer's ground truth.
#pragma once

#include <cstdint>
#include <vector>

#include "binpick/sim/trial_cell.hpp"
#include "binpick/trial/interfaces.hpp"
#include "binpick/trial/record.hpp"

namespace binpick::sim {

class TrueSegmentationPlanner final : public trial::GraspPlanner {
 public:
  /// `cell` must outlive the planner.
  explicit TrueSegmentationPlanner(TrialCell& cell) : cell_(cell) {}
  /// The GDI grasps of the objects seen in `frame` (taken from the cell
  /// now: nothing may move between the capture and the plan), best first.
  PlanResult plan(const PlanConfig& config, const trial::DepthFrame& frame, std::uint64_t seed) override;

 private:
  TrialCell& cell_;
};

/// Where the sampled poses of `result` (a plan of the five stages on
/// `frame`, captured from `cell` as it is now) went, per object the Kinect
/// sees in the task-space's region: the poses whose centre pixel shows it,
/// stage 2's verdict on each, and the ranked grasps whose palm point is on
/// it (issue 39 item 5). Objects in spec order; empty for a plan without
/// stage 1's samples.
std::vector<trial::ObjectSamples> sample_census(TrialCell& cell, const trial::DepthFrame& frame,
                                                const PlanResult& result);

}  // namespace binpick::sim
