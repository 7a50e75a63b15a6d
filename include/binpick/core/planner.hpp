// plan(): depth image in, ranked grasps out. The paper's five stages, or one
// of its baselines, behind one call.
//
//   1 sampling   line poses over the task-space              sampling.hpp
//   2 filtering  no-object regions, finger collisions        filtering.hpp
//   3 k-means    on the surviving centres                    clustering.hpp
//   4 axes       major axis per cluster                      axis.hpp
//   5 GDI        rank the cluster rectangles                 gdi.hpp
//     or GDI+    the metric gripper's margins instead        gdi_plus.hpp
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "binpick/core/axis.hpp"
#include "binpick/core/background.hpp"
#include "binpick/core/baselines.hpp"
#include "binpick/core/camera.hpp"
#include "binpick/core/clustering.hpp"
#include "binpick/core/depth_image.hpp"
#include "binpick/core/filtering.hpp"
#include "binpick/core/gdi.hpp"
#include "binpick/core/gdi_plus.hpp"
#include "binpick/core/grasp.hpp"
#include "binpick/core/gripper.hpp"
#include "binpick/core/roi.hpp"
#include "binpick/core/sampling.hpp"

namespace binpick {

enum class PlannerKind { kGdi, kRandom, kCentroid, kMinEigenAxis, kHighestPoint, kGdiPlus };
/// "gdi", "random", "centroid", "min_eigen_axis", "highest_point", "gdi_plus".
const char* to_string(PlannerKind kind);
/// The kind named `name`; std::nullopt for an unknown name.
std::optional<PlannerKind> planner_from_string(const std::string& name);
/// Every planner, in Table III order (GDI, then GDI+, last).
std::vector<PlannerKind> all_planners();
/// GDI and GDI+: the paper's stages 1-4, then an index (the others are baselines).
bool uses_stages(PlannerKind kind);

/// Everything plan() needs to know, with the paper's values as defaults.
struct PlanConfig {
  PlannerKind planner = PlannerKind::kGdi;
  GripperConfig gripper;
  SamplingConfig sampling;
  BackgroundConfig background;
  FilterConfig filter;
  KMeansConfig kmeans;
  AxisConfig axis;
  GdiConfig gdi;
  GdiPlusConfig gdi_plus;         ///< the planner gdi_plus's stage 5
  int top_n = 5;                  ///< grasps returned, [1, 100]; paper shows 5
  int min_region_area_px = 30;    ///< baselines: smallest object region [px], [1, 1e6]
  /// Throws std::invalid_argument naming the offending field (e.g.
  /// "filter.depth_margin_m must be in [0, 1], got -1").
  void validate() const;
};

struct PlanInput {
  DepthImage depth;          ///< metres; 0 or NaN invalid
  CameraModel camera;        ///< intrinsics must match the depth size
  RegionOfInterest roi;      ///< task-space; whole image by default
};

enum class PlanStatus {
  kOk,
  kNothingAboveBackground,  ///< no pixel (or sample) stands above the background
  kEverythingFiltered,      ///< every pose was removed, or every candidate rejected
  kInvalidInput,            ///< the depth holds no valid pixel, or impossible values
};
const char* to_string(PlanStatus status);

/// How many poses and candidates each stage handled.
struct StageCounts {
  int sampled = 0;
  int removed_level1 = 0;
  int removed_level2 = 0;
  int survivors = 0;
  int clusters = 0;
  int candidates = 0;          ///< rectangles evaluated
  int rejected_candidates = 0; ///< rectangles without valid depth, not above the background, or too wide
};

/// Every stage's intermediate data, for pictures and tests.
struct StageData {
  cv::Mat1b roi_mask;
  BackgroundModel background;
  std::vector<GripperLine> samples;     ///< stage 1
  FilterResult filter;                  ///< stage 2
  Clustering clustering;                ///< stage 3, over filter.survivors
  std::vector<ClusterAxis> axes;        ///< stage 4
  std::vector<GdiEvaluation> candidates;///< stage 5, in cluster order
  cv::Mat1b object_mask;                ///< baselines: the object region
};

struct PlanResult {
  PlanStatus status = PlanStatus::kInvalidInput;
  std::string reason;           ///< readable, always set
  std::vector<Grasp> grasps;    ///< best first, at most top_n
  StageCounts counts;
  StageData stages;
  bool ok() const { return status == PlanStatus::kOk; }
};

/// Plans grasps on one depth image. Deterministic for a given seed.
/// Throws std::invalid_argument for an invalid config, camera or region, or a
/// depth image whose size or type does not match the intrinsics; an image
/// without usable content is reported as kInvalidInput.
PlanResult plan(const PlanConfig& config, const PlanInput& input, std::uint64_t seed);

/// A cluster given from outside stages 1-4: a stage ablation (the
/// simulation's true segmentation proposes one per visible object).
struct ClusterProposal {
  cv::Point2d centre;   ///< the rectangle's centre, the palm [px]
  double phi_rad = 0.0; ///< the major axis in the image; the fingers close across it
  int support = 0;      ///< ties in score: larger first (as a cluster's size)
};

/// Stage 5 alone on given clusters: each one's GDI rectangle (GDI+'s closing
/// line for config.planner gdi_plus), the same checks and ranking as plan()'s
/// (config.gdi or config.gdi_plus, config.gripper, the background).
/// kNothingAboveBackground for no clusters. Throws as plan().
PlanResult rank_clusters(const PlanConfig& config, const PlanInput& input, const std::vector<ClusterProposal>& clusters,
                         std::uint64_t seed);

}  // namespace binpick
