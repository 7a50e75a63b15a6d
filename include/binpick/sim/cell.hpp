// The MuJoCo cell: loading scene files, where the project's data lives, and
// what the grasp core needs to know of a scene (the camera and the
// task-space).
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "binpick/core/camera.hpp"
#include "binpick/core/roi.hpp"

namespace binpick::sim {

/// A model file is missing or MuJoCo refused it. The message names the file
/// and carries MuJoCo's own error.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using ModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;
using DataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;

/// The folder holding models/ and scenes/: $BINPICK_DATA_DIR when set, else
/// the source tree binpick was built from.
std::string data_dir();

/// The built-in cells: "bin" (scenes/cell_bin.xml) and "table".
std::vector<std::string> scene_names();
/// The file of a built-in cell, or `name_or_path` itself when it is a path.
std::string scene_path(const std::string& name_or_path);

/// Loads an MJCF (or URDF) file. Throws ModelError naming the file when it
/// is missing or MuJoCo rejects it.
ModelPtr load_model(const std::string& path);
/// Loads MJCF text held in memory; `name` stands for the file in messages.
/// Files it refers to are looked up relative to the working folder.
ModelPtr load_model_from_string(const std::string& xml, const std::string& name);
/// State for a model, reset to its reference configuration.
DataPtr make_data(const mjModel* model);

/// Sets the renderer's clip planes in metres (MuJoCo stores them as
/// fractions of the model's extent). Depth is only valid between them.
void set_clip_planes(mjModel* model, double near_m, double far_m);

/// The id of camera `name`; throws ModelError naming the model when absent.
int camera_id(const mjModel* model, const std::string& name);

/// The four corners of the top face of the box site "task_space" (the bin's
/// inner floor), in order around it [m, world]. Throws ModelError when the
/// model has no such site.
std::array<Eigen::Vector3d, 4> task_space_corners(const mjModel* model, const mjData* data);

/// The task-space: the top face of the box site "task_space" projected into
/// `camera`'s image, as the region of interest of the grasp core. Throws
/// ModelError when the model has no such site.
RegionOfInterest task_space_roi(const mjModel* model, const mjData* data, const CameraModel& camera);

}  // namespace binpick::sim
