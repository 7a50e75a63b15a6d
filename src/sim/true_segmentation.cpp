#include "binpick/sim/true_segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "binpick/core/axis.hpp"
#include "binpick/core/roi.hpp"

namespace binpick::sim {

PlanResult TrueSegmentationPlanner::plan(const PlanConfig& config, const trial::DepthFrame& frame, std::uint64_t seed) {
  const cv::Mat1i objects = cell_.object_segmentation();
  const cv::Mat1b roi = make_roi_mask(frame.roi, objects.cols, objects.rows);
  const std::vector<trial::ObjectView> views = cell_.objects();
  // Each object's visible pixels inside the task-space's region.
  std::vector<std::vector<cv::Point2d>> pixels(views.size());
  for (int r = 0; r < objects.rows; ++r)
    for (int c = 0; c < objects.cols; ++c) {
      const int o = objects(r, c);
      if (o >= 0 && roi(r, c) && views[static_cast<std::size_t>(o)].in_task_space)
        pixels[static_cast<std::size_t>(o)].push_back(cv::Point2d(c, r));
    }
  std::vector<ClusterProposal> clusters;
  for (const auto& p : pixels) {
    if (static_cast<int>(p.size()) < config.min_region_area_px) continue;
    const ClusterAxis axis = axis_of_points(config.axis, p);
    clusters.push_back({axis.centroid, axis.phi_rad, static_cast<int>(p.size())});
  }
  PlanResult result = rank_clusters(config, PlanInput{frame.depth, frame.camera, frame.roi}, clusters, seed);
  result.reason = "true segmentation: " + std::to_string(clusters.size()) + " objects seen; " + result.reason;
  return result;
}

std::vector<trial::ObjectSamples> sample_census(TrialCell& cell, const trial::DepthFrame& frame,
                                                const PlanResult& result) {
  const std::vector<GripperLine>& samples = result.stages.samples;
  const std::vector<PoseVerdict>& verdicts = result.stages.filter.verdicts;
  if (samples.empty() || verdicts.size() != samples.size()) return {};
  const cv::Mat1i objects = cell.object_segmentation();
  const cv::Mat1b roi = make_roi_mask(frame.roi, objects.cols, objects.rows);
  const std::vector<trial::ObjectView> views = cell.objects();
  std::vector<trial::ObjectSamples> out(views.size());
  const auto object_at = [&](const cv::Point2d& p) {
    const int c = static_cast<int>(std::lround(p.x)), r = static_cast<int>(std::lround(p.y));
    return c >= 0 && r >= 0 && c < objects.cols && r < objects.rows ? objects(r, c) : -1;
  };
  for (int r = 0; r < objects.rows; ++r)
    for (int c = 0; c < objects.cols; ++c)
      if (objects(r, c) >= 0 && roi(r, c)) ++out[static_cast<std::size_t>(objects(r, c))].pixels;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int o = object_at(samples[i].centre);
    if (o < 0) continue;
    trial::ObjectSamples& s = out[static_cast<std::size_t>(o)];
    ++s.sampled;
    switch (verdicts[i]) {
      case PoseVerdict::kKept: ++s.kept; break;
      case PoseVerdict::kCentreInvalid: ++s.centre_invalid; break;
      case PoseVerdict::kBelowMargin: ++s.below_margin; break;
      case PoseVerdict::kEndOutsideImage:
      case PoseVerdict::kEndInvalid: ++s.end_invalid; break;
      case PoseVerdict::kEndDepthsDiffer: ++s.ends_differ; break;
    }
  }
  for (const Grasp& g : result.grasps)
    if (const int o = object_at(g.centre_px); o >= 0) ++out[static_cast<std::size_t>(o)].grasps;
  // Each object's top at its centre of mass: a ray straight down onto its geoms.
  const mjModel* m = cell.model();
  const double floor_z = cell.workspace().floor_z_m;
  for (std::size_t i = 0; i < views.size(); ++i) {
    out[i].object = views[i].name;
    double top = -std::numeric_limits<double>::infinity();
    const Eigen::Vector3d from = views[i].position_m + Eigen::Vector3d(0, 0, 1.0);
    for (int g = 0; g < m->ngeom; ++g)
      if (cell.geom_object(g) == static_cast<int>(i)) top = std::max(top, cell.surface_below(g, from));
    out[i].top_m = std::isfinite(top) ? top - floor_z : std::numeric_limits<double>::quiet_NaN();
  }
  // The objects the camera sees in the region.
  out.erase(std::remove_if(out.begin(), out.end(), [](const trial::ObjectSamples& s) { return s.pixels == 0; }),
            out.end());
  return out;
}

}  // namespace binpick::sim
