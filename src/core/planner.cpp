#include "binpick/core/planner.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/core.hpp>

#include "rng.hpp"
#include "validate.hpp"

namespace binpick {

const char* to_string(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::kGdi: return "gdi";
    case PlannerKind::kRandom: return "random";
    case PlannerKind::kCentroid: return "centroid";
    case PlannerKind::kMinEigenAxis: return "min_eigen_axis";
    case PlannerKind::kHighestPoint: return "highest_point";
    case PlannerKind::kGdiPlus: return "gdi_plus";
  }
  return "?";
}

std::vector<PlannerKind> all_planners() {
  return {PlannerKind::kRandom, PlannerKind::kCentroid, PlannerKind::kMinEigenAxis,
          PlannerKind::kHighestPoint, PlannerKind::kGdi, PlannerKind::kGdiPlus};
}

bool uses_stages(PlannerKind kind) { return kind == PlannerKind::kGdi || kind == PlannerKind::kGdiPlus; }

std::optional<PlannerKind> planner_from_string(const std::string& name) {
  for (PlannerKind kind : all_planners()) {
    if (name == to_string(kind)) return kind;
  }
  return std::nullopt;
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kNothingAboveBackground: return "nothing_above_background";
    case PlanStatus::kEverythingFiltered: return "everything_filtered";
    case PlanStatus::kInvalidInput: return "invalid_input";
  }
  return "?";
}

void PlanConfig::validate() const {
  gripper.validate();
  sampling.validate();
  background.validate();
  filter.validate();
  kmeans.validate();
  gdi.validate();
  gdi_plus.validate();
  detail::check_int_range("top_n", top_n, 1, 100);
  detail::check_int_range("min_region_area_px", min_region_area_px, 1, 1000000);
}

namespace {

// Seed streams: each random stage draws from its own sub-seed.
enum Stream : std::uint64_t { kBackgroundStream = 1, kSamplingStream, kKMeansStream, kBaselineStream };

void check_input(const PlanInput& input) {
  input.camera.validate();
  const Intrinsics& K = input.camera.intrinsics;
  if (input.depth.empty()) throw std::invalid_argument("the depth image is empty");
  if (input.depth.cols != K.width || input.depth.rows != K.height) {
    std::ostringstream s;
    s << "the depth image is " << input.depth.cols << " x " << input.depth.rows
      << " but the intrinsics say " << K.width << " x " << K.height;
    throw std::invalid_argument(s.str());
  }
}

std::string count_summary(const StageCounts& c) {
  std::ostringstream s;
  s << c.sampled << " poses sampled, level 1 removed " << c.removed_level1 << ", level 2 removed "
    << c.removed_level2 << ", " << c.survivors << " survived";
  if (c.clusters > 0) {
    s << "; " << c.clusters << " clusters, " << c.rejected_candidates << " rectangles rejected";
  }
  return s.str();
}

// A GDI candidate; best first, ties by larger cluster, then cluster order.
struct Ranked {
  GdiEvaluation evaluation;
  double score;
  int support;
  int order;
};

void rank_into(const PlanConfig& config, const PlanInput& input, std::vector<Ranked> ranked,
               PlanResult& result) {
  std::sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.support != b.support) return a.support > b.support;
    return a.order < b.order;
  });
  for (const Ranked& r : ranked) {
    if (static_cast<int>(result.grasps.size()) == config.top_n) break;
    Grasp g = make_grasp(input.camera, config.gripper, r.evaluation, r.score, r.support);
    g.rank = static_cast<int>(result.grasps.size()) + 1;
    result.grasps.push_back(std::move(g));
  }
}

// Stage 5: the GDI of each cluster's rectangle, closing across the axis. A
// rectangle whose palm is not above the background (a centroid that fell
// between two objects) is rejected like a level-1 pose, and so is one whose
// opening l_v is wider at the palm depth than the gripper opens. GDI+
// instead: the better of the cluster's two closing lines by the metric
// gripper (gdi_plus.hpp), rejected where it has none.
void rank_proposals(const PlanConfig& config, const PlanInput& input, const std::vector<ClusterProposal>& proposals,
                    PlanResult& result) {
  StageData& st = result.stages;
  StageCounts& counts = result.counts;
  const Intrinsics& K = input.camera.intrinsics;
  const bool plus = config.planner == PlannerKind::kGdiPlus;
  std::map<std::string, int> plus_rejects;  // GDI+: why, for the reason text
  std::vector<Ranked> ranked;
  for (std::size_t i = 0; i < proposals.size(); ++i) {
    const ClusterProposal& p = proposals[i];
    const double background = st.background.depth_at(p.centre.x, p.centre.y);
    GdiEvaluation e;
    if (plus) {
      const double height = background - palm_depth(input.depth, p.centre);
      const GdiPlusEvaluation best =
          evaluate_gdi_plus_best(config.gdi_plus, config.gripper, K, input.depth, p.centre, p.phi_rad, height);
      if (!best.valid()) ++plus_rejects[to_string(best.reject)];
      e = best.as_gdi();
    } else {
      e = evaluate_gdi(config.gdi, config.gripper, K, input.depth, p.centre, p.phi_rad + M_PI_2);
    }
    const bool above = e.valid && background - e.z_centre_m > config.filter.depth_margin_m;
    const bool fits = e.valid && (plus || pixels_to_metres(K, config.gripper.opening_px, e.z_centre_m) <=
                                              config.gripper.max_opening_m);
    st.candidates.push_back(e);
    ++counts.candidates;
    if (!above || !fits) {
      ++counts.rejected_candidates;
      continue;
    }
    ranked.push_back({e, e.score, p.support, static_cast<int>(i)});
  }
  rank_into(config, input, std::move(ranked), result);
  std::string summary = counts.sampled > 0 ? count_summary(counts)
                                           : std::to_string(counts.candidates) + " proposed, " +
                                                 std::to_string(counts.rejected_candidates) + " rejected";
  if (!plus_rejects.empty()) {
    std::string why;
    for (const auto& [text, n] : plus_rejects) why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + text;
    summary += " (" + why + ")";
  }
  if (result.grasps.empty()) {
    result.status = PlanStatus::kEverythingFiltered;
    result.reason = "every cluster rectangle was rejected (no valid depth, not above the background, or wider than the "
                    "gripper opens" + std::string(plus ? ", or no room for the fingers" : "") +
                    "): " +
                    summary;
    return;
  }
  result.status = PlanStatus::kOk;
  std::ostringstream s;
  s << result.grasps.size() << " grasps, best "
    << (plus ? "gdi_plus" : to_string(config.gdi.score)) << " "
    << result.grasps.front().score << ": " << summary;
  result.reason = s.str();
}

void plan_gdi(const PlanConfig& config, const PlanInput& input, std::uint64_t seed, PlanResult& result) {
  StageData& st = result.stages;
  StageCounts& counts = result.counts;

  // Stages 1 and 2.
  st.samples = sample_line_poses(config.sampling, config.gripper.opening_px, st.roi_mask,
                                 detail::derive_seed(seed, kSamplingStream));
  st.filter = filter_line_poses(config.filter, input.depth, st.background, st.samples);
  counts.sampled = static_cast<int>(st.samples.size());
  counts.removed_level1 = st.filter.removed_level1;
  counts.removed_level2 = st.filter.removed_level2;
  counts.survivors = static_cast<int>(st.filter.survivors.size());
  if (counts.survivors == 0) {
    result.status = counts.removed_level2 == 0 ? PlanStatus::kNothingAboveBackground
                                               : PlanStatus::kEverythingFiltered;
    result.reason = (counts.removed_level2 == 0
                         ? "no sampled pose stands above the background by the depth margin: "
                         : "every sampled pose was filtered: ") +
                    count_summary(counts);
    return;
  }

  // Stage 3: k-means on the survivors' centres.
  std::vector<cv::Point2d> centres;
  centres.reserve(st.filter.survivors.size());
  for (int i : st.filter.survivors) centres.push_back(st.samples[i].centre);
  st.clustering = kmeans(config.kmeans, centres, detail::derive_seed(seed, kKMeansStream));
  counts.clusters = st.clustering.clusters();

  // Stage 4: one axis per cluster.
  st.axes = assign_axes(config.axis, st.samples, st.filter.survivors, st.clustering);

  // Stage 5.
  std::vector<ClusterProposal> proposals;
  proposals.reserve(st.axes.size());
  for (const ClusterAxis& axis : st.axes)
    proposals.push_back({st.clustering.centroids[axis.cluster], axis.phi_rad, st.clustering.sizes[axis.cluster]});
  rank_proposals(config, input, proposals, result);
}

void plan_baseline(const PlanConfig& config, const PlanInput& input, std::uint64_t seed,
                   PlanResult& result) {
  StageData& st = result.stages;
  const Intrinsics& K = input.camera.intrinsics;
  const std::uint64_t baseline_seed = detail::derive_seed(seed, kBaselineStream);
  st.object_mask = above_background_mask(input.depth, st.background, st.roi_mask,
                                         config.filter.depth_margin_m);

  std::vector<PixelGrasp> proposals;
  if (config.planner == PlannerKind::kRandom) {
    proposals = random_grasps(input.depth, st.roi_mask, config.top_n, baseline_seed);
  } else if (config.planner == PlannerKind::kHighestPoint) {
    proposals = highest_point_grasps(input.depth, st.background, st.object_mask,
                                     config.min_region_area_px, config.top_n);
  } else {
    const auto regions = object_regions(st.object_mask, config.min_region_area_px);
    proposals = config.planner == PlannerKind::kCentroid
                    ? centroid_grasps(regions, config.top_n, baseline_seed)
                    : min_eigen_axis_grasps(regions, config.top_n);
  }
  if (proposals.empty()) {
    result.status = PlanStatus::kNothingAboveBackground;
    result.reason = std::string("no object region of at least ") +
                    std::to_string(config.min_region_area_px) +
                    " px stands above the background by the depth margin";
    return;
  }
  // Proposals keep the baseline's own order and score. The rectangle gives the
  // palm depth and finger depths for the 3D grasp; its GDI is only recorded.
  for (const PixelGrasp& p : proposals) {
    if (static_cast<int>(result.grasps.size()) == config.top_n) break;
    const GdiEvaluation e =
        evaluate_gdi(config.gdi, config.gripper, K, input.depth, p.centre, p.theta_rad);
    ++result.counts.candidates;
    if (std::isnan(e.z_centre_m)) {
      ++result.counts.rejected_candidates;
      continue;
    }
    Grasp g = make_grasp(input.camera, config.gripper, e, p.score, 0);
    g.rank = static_cast<int>(result.grasps.size()) + 1;
    result.grasps.push_back(std::move(g));
  }
  if (result.grasps.empty()) {
    result.status = PlanStatus::kEverythingFiltered;
    result.reason = "no proposal had valid depth at its palm";
    return;
  }
  result.status = PlanStatus::kOk;
  result.reason = std::to_string(result.grasps.size()) + " " + to_string(config.planner) + " grasps";
}

// What every planner does first: the checks, the region of interest and the
// background. False (with the result's status and reason) when the input
// holds nothing to plan on.
bool prepare(const PlanConfig& config, const PlanInput& input, std::uint64_t seed, PlanResult& result) {
  config.validate();
  check_input(input);
  const Intrinsics& K = input.camera.intrinsics;
  result.stages.roi_mask = make_roi_mask(input.roi, K.width, K.height);
  input.roi.validate_mask(result.stages.roi_mask);

  const std::string problem = depth_problem(summarize_depth(input.depth));
  if (!problem.empty()) {
    result.status = PlanStatus::kInvalidInput;
    result.reason = "depth image: " + problem;
    return false;
  }
  result.stages.background = estimate_background(config.background, input.depth,
                                                 result.stages.roi_mask,
                                                 detail::derive_seed(seed, kBackgroundStream));
  if (!result.stages.background.valid) {
    result.status = PlanStatus::kInvalidInput;
    result.reason = "no valid depth inside the region of interest";
    return false;
  }
  return true;
}

}  // namespace

PlanResult plan(const PlanConfig& config, const PlanInput& input, std::uint64_t seed) {
  PlanResult result;
  if (!prepare(config, input, seed, result)) return result;
  if (uses_stages(config.planner)) {
    plan_gdi(config, input, seed, result);
  } else {
    plan_baseline(config, input, seed, result);
  }
  return result;
}

PlanResult rank_clusters(const PlanConfig& config, const PlanInput& input, const std::vector<ClusterProposal>& clusters,
                         std::uint64_t seed) {
  PlanResult result;
  if (!prepare(config, input, seed, result)) return result;
  if (clusters.empty()) {
    result.status = PlanStatus::kNothingAboveBackground;
    result.reason = "no cluster proposed";
    return result;
  }
  rank_proposals(config, input, clusters, result);
  return result;
}

}  // namespace binpick
