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
//   gdi_share_true_segmentation_noisy  the same on the Kinect's noisy depth
//   gdi_share_memory  gdi_share with a failure memory (FailureMemory)
//   gdi_share_failure_cap  gdi_share under the failure-cap protocol (Protocol)
//   gdi_share_rank1  gdi_share executing rank 1 only (no fallback to the next ranks)
//   gdi_share_lv_opening  gdi_share opening the fingers to l_v (its planned line in metres)
//   gdi_share_oracle_execution  gdi_share's grasp executed as the oracle's is
//   oracle     the true scene's best top-down grasp (simulation only)
//   oracle_memory  the oracle with a failure memory
//   oracle_gdi_execution  the oracle's grasp executed as GDI's is
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "binpick/core/planner.hpp"
#include "binpick/trial/attempt.hpp"
#include "binpick/trial/run.hpp"

namespace binpick::trial {

/// How a method's grasp is executed: how wide the fingers open before the
/// descent and how deep the pads go. The cross rows of the gap ledger
/// execute one method's grasp the way another's is (results/gap.md).
enum class Execution {
  kOwn,         ///< the method's own: GDI's for the core's planners (GDI+ opens to its planned width), the
                ///< oracle's for the oracle
  kGdi,         ///< GDI's: the full stroke; the fingertips as deep as they are free, up to the gripper's
                ///< max_finger_depth_m below the palm point (and at least the attempt's min_finger_depth_m)
  kOracle,      ///< the oracle's: the object's true extent about the palm point plus the attempt's margin; the
                ///< pads at the height of its true centre of mass, no deeper than the planner found the
                ///< fingers free (sim::CentreOfMassPads; simulation only)
  kLineLength,  ///< the paper's: the fingers opened to l_v (the planned line in metres at the palm's depth),
                ///< no margin; the depth GDI's
};
std::string to_string(Execution e);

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
  /// How its grasp is executed (the cross rows).
  Execution execution = Execution::kOwn;
  /// The ranked grasps offered to the loop when not the protocol's (1: rank
  /// 1 only; a plan whose rank 1 fails the checks is not a trial).
  std::optional<int> top_n;
  std::string description;                  ///< for tables
  /// The plan configuration it runs with, from an experiment's.
  PlanConfig configure(PlanConfig plan) const;
  /// The attempt it runs with, from an experiment's: the oracle opens the
  /// fingers only as wide as the object needs (choosing the opening is part
  /// of planning it); every other method as the experiment says; a method
  /// with an Execution of its own opens as that says.
  AttemptConfig configure(AttemptConfig attempt) const;
  /// Whether the pads go to the true centre of mass's height.
  bool pads_at_centre_of_mass() const;
  /// Whether it reads the simulation's truth or its noise-free depth (it
  /// cannot run on a real cell).
  bool simulation_only() const { return oracle || true_segmentation || noise_free || pads_at_centre_of_mass(); }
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
