// The methods a trial compares, by the names the experiments, the logs and
// the tables use: the grasp core's planners, GDI under each reading of the
// paper's equation 2, and the simulation's oracle (the cell's ceiling).
//
//   random, centroid, min_eigen_axis, highest_point   Table III's baselines
//   gdi        GDI as the experiment's plan configuration says (gdi.score)
//   gdi_max    GDI, equation 2 as printed: the largest depth deviation
//   gdi_share  GDI as the text describes it: the share of positive deviations
//   gdi_share_noise_free  gdi_share on the rendered depth without the Kinect's noise
//   gdi_share_true_segmentation  gdi_share_noise_free's stage 5 on the true
//              segmentation (one cluster per visible object; simulation only)
//   gdi_share_memory  gdi_share with a failure memory (FailureMemory)
//   gdi_share_failure_cap  gdi_share under the failure-cap protocol (Protocol)
//   oracle     the true scene's best top-down grasp (simulation only)
//   oracle_memory  the oracle with a failure memory
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "binpick/core/planner.hpp"
#include "binpick/trial/attempt.hpp"
#include "binpick/trial/run.hpp"

namespace binpick::trial {

struct Method {
  std::string name;
  PlannerKind planner = PlannerKind::kGdi;  ///< the core planner (unused by the oracle)
  std::optional<GdiScore> gdi_score;        ///< the reading of equation 2 it forces, if any
  bool oracle = false;                      ///< plans from the simulation's ground truth
  bool noise_free = false;                  ///< sees the rendered depth without the camera's noise
  /// Stages 1-4 replaced by the simulation's true segmentation (GDI only).
  bool true_segmentation = false;
  /// The loop's failure memory it runs with (off but for the `_memory` methods).
  FailureMemory memory;
  /// The protocol it runs under when not the experiment's (the
  /// `_failure_cap` methods).
  std::optional<Protocol> protocol;
  std::string description;                  ///< for tables
  /// The plan configuration it runs with, from an experiment's.
  PlanConfig configure(PlanConfig plan) const;
  /// The attempt it runs with, from an experiment's: the oracle opens the
  /// fingers only as wide as the object needs (choosing the opening is part
  /// of planning it); every other method as the experiment says.
  AttemptConfig configure(AttemptConfig attempt) const;
  /// Its random stream within a scene: methods on the same core planner
  /// share one, so the two GDI readings see the same K and samples.
  std::uint64_t stream() const;
  bool operator==(const Method& other) const { return name == other.name; }
  bool operator!=(const Method& other) const { return name != other.name; }
};

/// Every method, in table order (baselines, the GDI forms, the oracle).
std::vector<Method> all_methods();
/// The method named `name`; std::nullopt for an unknown name.
std::optional<Method> method_from_string(const std::string& name);
/// "random, centroid, ..., oracle", for messages and --help.
std::string method_names();
/// The method that runs core planner `kind` as configured ("gdi", "random", ...).
Method method_for(PlannerKind kind);

}  // namespace binpick::trial
