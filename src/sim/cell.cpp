#include "binpick/sim/cell.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace binpick::sim {

namespace fs = std::filesystem;

std::string data_dir() {
  if (const char* dir = std::getenv("BINPICK_DATA_DIR"); dir && *dir) return dir;
  return BINPICK_SOURCE_DIR;
}

std::vector<std::string> scene_names() { return {"bin", "table"}; }

std::string scene_path(const std::string& name_or_path) {
  for (const std::string& name : scene_names()) {
    if (name == name_or_path) return (fs::path(data_dir()) / "scenes" / ("cell_" + name + ".xml")).string();
  }
  return name_or_path;
}

namespace {

// MuJoCo's compiler error on one line: it puts "Object name = ..., line = N"
// on a line of its own.
std::string one_line(std::string error) {
  while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
  for (std::size_t at = 0; (at = error.find('\n', at)) != std::string::npos;) error.replace(at, 1, "; ");
  return error;
}

}  // namespace

ModelPtr load_model(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw ModelError(path + ": no such model file");
  char error[1024] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!model) throw ModelError(path + ": MuJoCo: " + one_line(error));
  return ModelPtr(model, mj_deleteModel);
}

ModelPtr load_model_from_string(const std::string& xml, const std::string& name) {
  // MuJoCo 2.2.2 reads memory only through a virtual file system; mjVFS is
  // large, so it lives on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string file = "model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), static_cast<int>(xml.size())) != 0) {
    throw ModelError(name + ": MuJoCo's virtual file system is full");
  }
  const int index = mj_findFileVFS(vfs.get(), file.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* model = mj_loadXML(file.c_str(), vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!model) throw ModelError(name + ": MuJoCo: " + one_line(error));
  return ModelPtr(model, mj_deleteModel);
}

DataPtr make_data(const mjModel* model) {
  mjData* data = mj_makeData(model);
  if (!data) throw ModelError("MuJoCo could not allocate the simulation state");
  return DataPtr(data, mj_deleteData);
}

void set_clip_planes(mjModel* model, double near_m, double far_m) {
  const double extent = model->stat.extent;
  model->vis.map.znear = static_cast<float>(near_m / extent);
  model->vis.map.zfar = static_cast<float>(far_m / extent);
}

int camera_id(const mjModel* model, const std::string& name) {
  const int id = mj_name2id(model, mjOBJ_CAMERA, name.c_str());
  if (id < 0) throw ModelError("the model has no camera '" + name + "'");
  return id;
}

std::array<Eigen::Vector3d, 4> task_space_corners(const mjModel* model, const mjData* data) {
  const int site = mj_name2id(model, mjOBJ_SITE, "task_space");
  if (site < 0 || model->site_type[site] != mjGEOM_BOX) {
    throw ModelError("the model has no box site 'task_space' marking the task-space");
  }
  const Eigen::Vector3d centre(data->site_xpos + 3 * site);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = data->site_xmat[9 * site + 3 * r + c];
  const double* half = model->site_size + 3 * site;
  std::array<Eigen::Vector3d, 4> corners;
  int i = 0;
  for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    corners[static_cast<std::size_t>(i++)] = centre + R * Eigen::Vector3d(sx * half[0], sy * half[1], half[2]);
  }
  return corners;
}

RegionOfInterest task_space_roi(const mjModel* model, const mjData* data, const CameraModel& camera) {
  const Eigen::Isometry3d X_camera_world = camera.X_world_camera.inverse();
  RegionOfInterest roi;
  for (const Eigen::Vector3d& corner_world : task_space_corners(model, data)) {
    roi.polygon.push_back(project(camera.intrinsics, X_camera_world * corner_world));
  }
  return roi;
}

}  // namespace binpick::sim
