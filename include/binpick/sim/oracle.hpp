// The oracle: the ceiling of the simulated cell. It plans from the true
// scene, not from the depth image: the objects' poses and collision geometry,
// the bin's walls. For each object in the task-space, highest first, it
// takes a top-down grasp across the narrowest horizontal extent of the
// object's part above the fingertips that the stroke holds (trying wider extents when the fingers would land on
// something), centred on that extent along the closing direction and on the
// centre of mass across it (or, where a neighbour or a wall is in the way
// there, up to 40 mm along the object), the pads at the height of the centre of mass (or, where the neighbours leave no room there, shallower)
// within the fingers' reach. It opens the fingers only as wide as the object
// needs (the attempt's opening rule, see OracleConfig). A grasp whose
// fingers' or palm's swept footprint meets any geometry (neighbours, the
// walls, the target above the fingertips outside its extent) is not offered.
// It is the best a depth-based planner could do in this cell: what it fails
// at, the cell fails at. Simulation only: ground truth never enters core/.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "binpick/sim/trial_cell.hpp"
#include "binpick/trial/interfaces.hpp"

namespace binpick::sim {

/// The gripper as the oracle sees it (models/gripper/gripper_body.xml, open),
/// in metres in the TCP frame: x along the closing direction, z the approach.
struct OracleConfig {
  double stroke_m = 0.085;             ///< the pads' inner faces at +-stroke/2 when open, (0, 0.3]
  double side_margin_m = 0.005;        ///< the object's extent must leave this much a side, [0, 0.05]
  double finger_outer_m = 0.0605;      ///< a finger's outer face from the centre, open, > stroke/2
  double finger_half_width_m = 0.011;  ///< a finger's half extent across the closing direction, (0, 0.1]
  double tip_below_tcp_m = 0.006;      ///< fingertips below the TCP, [0, 0.1]
  double palm_above_tip_m = 0.072;     ///< the palm's underside above the fingertips, (0, 0.5]
  double palm_half_x_m = 0.05;         ///< the palm, (0, 0.3]
  double palm_half_y_m = 0.016;        ///< (0, 0.3]
  double coupling_above_tip_m = 0.132; ///< the coupling's underside above the fingertips, (0, 0.5]
  double coupling_radius_m = 0.038;    ///< the coupling (a cylinder; the flange and wrist above are no wider), (0, 0.3]
  /// How the attempt opens the fingers before the descent (AttemptConfig's
  /// open_fully and opening_margin_m): fully, or to the object's extent plus
  /// the margin. The fingers' footprints are checked where they will be.
  bool open_fully = false;
  double opening_margin_m = 0.02;      ///< [0, 0.1]
  double clearance_m = 0.003;          ///< footprints are grown by this, [0, 0.05]
  double pad_friction = 1.0;           ///< the pads' friction (models/gripper: 1.0), [0, 3]
  double grip_force_n = 50.0;          ///< each finger's squeeze (the attempt's grip_force_n), (0, 300]
  double floor_clearance_m = 0.008;    ///< the TCP at least this above the floor (the attempt's rule), [0, 0.1]
  double min_finger_depth_m = 0.015;   ///< the TCP at least this below the object's top (the attempt's rule), [0, 0.1]
  double wall_clearance_m = 0.005;     ///< in a bin, the fingers' footprints at least this inside the walls (the attempt's rule), [0, 0.1]
  /// The pads at the height of the centre of mass (the oracle's rule); false:
  /// the fingertips as deep as the gripper reaches below the object's top
  /// (config.gripper.max_finger_depth_m, GDI's rule), shallower where that
  /// meets a neighbour.
  bool pads_at_centre_of_mass = true;
  /// When no object has a free grasp, offer the narrowest grasp of each
  /// object blocked by another object (highest first): a finger may push a
  /// neighbour aside, as on a real cell. Never one blocked by the bin.
  bool offer_blocked = true;
  /// Where the pads at the centre of mass would meet a neighbour, try them
  /// shallower: half way to, then at, the attempt's minimum finger depth.
  bool shallower = true;
  /// Where the fingers at the centre of mass would meet a neighbour or a
  /// wall, grasp the object up to this far from it along the object (across
  /// the closing direction), in offset_step_m steps, where it is as wide as
  /// at the centre of mass. The weight's moment about the closing axis at
  /// 40 mm, 0.16 N m for 0.4 kg, is a third of what the pads' torsional
  /// friction holds at a 50 N squeeze (4 contacts x 0.005 m x 25 N). 0: the
  /// centre of mass only.
  double max_offset_m = 0.04;          ///< [0, 0.1]
  double offset_step_m = 0.005;        ///< (0, 0.05]
  int angles = 36;                     ///< closing directions tried over half a turn (and those across the footprint's edges), [4, 360]
  void validate() const;
};

class OraclePlanner final : public trial::GraspPlanner {
 public:
  /// Reads the cell's geometry once; `cell` must outlive the planner.
  explicit OraclePlanner(const TrialCell& cell, const OracleConfig& config = {});
  /// The grasps, highest object first (at most config.top_n, one per
  /// object; score = the object's top height [m]), then those of objects
  /// blocked by a neighbour; the finger depth is at most
  /// config.gripper.max_finger_depth_m.
  /// kNothingAboveBackground when no object is in the task-space,
  /// kEverythingFiltered when no object has a free grasp. `frame` is used
  /// only to place the grasps in the image. Deterministic; `seed` unused.
  PlanResult plan(const PlanConfig& config, const trial::DepthFrame& frame, std::uint64_t seed) override;

 private:
  struct Shape {
    int geom = -1;
    int object = -1;                          ///< index into the cell's objects; -1: the environment
    std::vector<Eigen::Vector3d> local;       ///< points whose convex hull is the geom, geom frame
  };
  const TrialCell& cell_;
  OracleConfig config_;
  std::vector<Shape> shapes_;
};

/// The TCP's height that puts the pads (tip_below_tcp_m above the TCP) at
/// `centre_z` [m, world], kept between `deepest` and min_finger_depth_m below
/// the object's `top` and floor_clearance_m above `floor_z`: the oracle's
/// pad height.
double tcp_z_for_pads_at(double centre_z, double top, double deepest, double floor_z, const OracleConfig& config);

/// Another planner's grasps executed the way the oracle's are (the gap
/// ledger's cross row, results/gap.md: GDI's grasp, the oracle's
/// execution). For each grasp on an object (TrialCell::object_near of its
/// palm point): the finger depth that puts the pads at the height of the
/// object's true centre of mass (tcp_z_for_pads_at, within the gripper's
/// reach, config.gripper.max_finger_depth_m), but no deeper than the planner
/// found the fingers free (its own finger depth, at least the attempt's
/// minimum); and the opening the object needs: twice the farthest it reaches
/// from the palm point along the closing line, above the fingertips (the
/// attempt, told not to open fully, adds its margin). A grasp over no object
/// keeps its own. Simulation only.
class CentreOfMassPads final : public trial::GraspPlanner {
 public:
  /// `cell` must outlive the planner; `inner` nullptr: binpick::plan() on the frame.
  CentreOfMassPads(const TrialCell& cell, const OracleConfig& config, trial::GraspPlanner* inner = nullptr);
  PlanResult plan(const PlanConfig& config, const trial::DepthFrame& frame, std::uint64_t seed) override;

 private:
  const TrialCell& cell_;
  OracleConfig config_;
  trial::GraspPlanner* inner_;
};

}  // namespace binpick::sim
