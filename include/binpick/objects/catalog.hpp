// The object catalogue: models/objects/catalog.yaml for the built-in set, and
// the same layout in a user's object folder for imported objects.
//
//   objects:
//     - name: duct_tape_roll
//       category: apc2016            # apc2016 | arc2017 | household | office | user | graded
//       stands_for: "Duck brand duct tape roll"
//       dimensions_m: [0.095, 0.095, 0.05]   # extent of the visual mesh, x y z
//       mass_kg: 0.16
//       friction: 0.8
//       volume_m3: 0.00021            # of the visual mesh (or its hull, see note)
//       inertia_kg_m2: [ixx, iyy, izz, ixy, ixz, iyz]   # about the centre of mass, object frame
//       parts: 8                      # convex collision parts
//       files:
//         visual: duct_tape_roll/visual.obj          # relative to the catalogue
//         collision: [duct_tape_roll/collision_00.obj, ...]
//       source_sha256: ...            # imported objects: hash of the source file
//       note: ...                     # e.g. "not watertight: volume from the hull"
//
// Meshes are in the object frame: origin at the centre of mass, z up, the
// object resting on -z in its natural pose.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace binpick::objects {

struct CatalogEntry {
  std::string name;        ///< [a-z0-9_]+, unique in a catalogue
  std::string category;
  std::string stands_for;  ///< the real item
  Eigen::Vector3d dimensions_m = Eigen::Vector3d::Zero();
  double mass_kg = 0.0;
  double friction = 0.8;
  double volume_m3 = 0.0;
  Eigen::Matrix<double, 6, 1> inertia_kg_m2 = Eigen::Matrix<double, 6, 1>::Zero();  ///< ixx iyy izz ixy ixz iyz
  std::string visual_file;                  ///< relative to the catalogue's folder
  std::vector<std::string> collision_files; ///< relative to the catalogue's folder
  std::string source_sha256;                ///< imported objects only
  std::string note;
  int parts() const { return static_cast<int>(collision_files.size()); }
};

struct Catalog {
  std::string folder;  ///< where the catalogue file lives (files are relative to it)
  std::vector<CatalogEntry> objects;
  const CatalogEntry* find(const std::string& name) const;
};

/// Reads catalog.yaml. Throws std::runtime_error naming the file and the
/// entry for malformed YAML, missing fields, bad values or duplicate names.
Catalog read_catalog(const std::string& path);
/// The catalogue as YAML in the layout above (deterministic bytes).
std::string catalog_yaml(const Catalog& catalog);

/// The catalogue file named by `file_or_folder`: the folder's catalog.yaml
/// for a folder, else the path itself.
std::string catalog_file(const std::string& file_or_folder);

/// The built-in catalogue: <data dir>/models/objects/catalog.yaml.
std::string builtin_catalog_path(const std::string& data_dir);

/// MJCF for one object: `assets` (mesh assets, absolute file paths, names
/// prefixed with `prefix`) and `body` (a free body named `prefix` at `pos`
/// with one geom per convex part, explicit mass and inertia, the entry's
/// friction), to paste into a model's <asset> and <worldbody>.
struct ObjectMjcf {
  std::string assets;
  std::string body;
};
ObjectMjcf object_mjcf(const Catalog& catalog, const CatalogEntry& entry, const std::string& prefix,
                       const Eigen::Vector3d& pos, const Eigen::Vector4d& quat_wxyz = Eigen::Vector4d(1, 0, 0, 0));

}  // namespace binpick::objects
