#include "binpick/sim/true_segmentation.hpp"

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

}  // namespace binpick::sim
