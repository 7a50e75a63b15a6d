// Planner configuration as YAML. Every key is optional and overrides the
// default; an unknown key is an error (a typo must not pass silently).
//
//   planner: gdi                 # gdi | random | centroid | min_eigen_axis | highest_point
//   top_n: 5
//   min_region_area_px: 30
//   gripper:    {opening_px, finger_width_m, finger_clearance_m, max_opening_m, max_finger_depth_m}
//   sampling:   {count, method: stratified|independent}
//   background: {method: plane|percentile, percentile, grid_step_px, ransac_iterations, inlier_tolerance_m}
//   filter:     {depth_margin_m, end_depth_difference_m}
//   kmeans:     {clusters, max_iterations, restarts, tolerance_px, max_points}
//   axis:       {formula: standard|paper_printed}
//   gdi:        {score: max_deviation|free_fraction, samples_along, samples_across, insertion_depth_m}
//   roi:        {rectangle: [x0, y0, x1, y1]}  or  {polygon: [[x, y], ...]}   (image pixels)
//          or   {box: {min: [x, y, z], max: [x, y, z]}}                       (world, metres)
//          or   {tote: {corners: [[x, y, z] x 4], height_m, inset_m, below_m}} (world, metres)
//   The world forms need the camera's X_world_camera; a pixel is in the
//   task-space when its depth point lies in the box (core/task_space.hpp).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "binpick/core/planner.hpp"
#include "binpick/core/task_space.hpp"

namespace binpick::io {

struct PlanFile {
  PlanConfig config;
  std::optional<RegionOfInterest> roi;  ///< roi.rectangle or roi.polygon
  std::optional<TaskSpaceBox> task_space_box;  ///< roi.box or roi.tote
  std::string roi_form;  ///< "rectangle", "polygon", "box", "tote"; "" without roi
};

/// Reads and validates a planner configuration. Throws InputError naming the
/// file and the key for malformed YAML, unknown keys, wrong types, NaN and
/// out-of-range values.
PlanFile read_plan_config(const std::string& path);

/// Parses YAML text (`source` names it in messages).
PlanFile parse_plan_config(const std::string& yaml_text, const std::string& source);

/// A planner configuration holding only `roi` (the polygon), preceded by a
/// `# comment` line; read_plan_config reads it back exactly.
std::string roi_config_yaml(const RegionOfInterest& roi, const std::string& comment);

/// A planner configuration holding only `roi.tote` (a tote's inner floor
/// corners, world, metres), preceded by a `# comment` line.
std::string tote_config_yaml(const std::array<Eigen::Vector3d, 4>& corners_world, double height_m, double inset_m,
                             const std::string& comment);

/// The configuration as JSON, for results files.
nlohmann::json plan_config_json(const PlanConfig& config);

}  // namespace binpick::io
