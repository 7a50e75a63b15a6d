#include "binpick/sim/scene_builder.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace binpick::sim {

namespace fs = std::filesystem;

void SceneSpec::validate() const {
  if (environment != "bin" && environment != "table") {
    throw std::invalid_argument("scene.environment must be 'bin' or 'table', got '" + environment + "'");
  }
  if (!(timestep_s > 0.0 && timestep_s <= 0.01)) {
    throw std::invalid_argument("scene.timestep_s must be in (0, 0.01], got " + std::to_string(timestep_s));
  }
  std::set<std::string> names;
  for (const ObjectPlacement& o : objects) {
    if (o.body_name.empty() || o.body_name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
      throw std::invalid_argument("scene object body name '" + o.body_name + "' must be [a-z0-9_]+");
    }
    if (!names.insert(o.body_name).second) {
      throw std::invalid_argument("scene object body name '" + o.body_name + "' is used twice");
    }
    if (!o.position_m.allFinite() || !o.orientation.coeffs().allFinite()) {
      throw std::invalid_argument("scene object '" + o.body_name + "' has a non-finite pose");
    }
  }
}

std::string scene_xml(const SceneSpec& spec, const objects::Catalog& catalog) {
  spec.validate();
  std::ostringstream assets, bodies;
  for (const ObjectPlacement& o : spec.objects) {
    const objects::CatalogEntry* entry = catalog.find(o.object);
    if (!entry) throw std::invalid_argument("the catalogue has no object '" + o.object + "'");
    const Eigen::Quaterniond q = o.orientation.normalized();
    const objects::ObjectMjcf mjcf =
        objects::object_mjcf(catalog, *entry, o.body_name, o.position_m, Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
    assets << mjcf.assets;
    bodies << mjcf.body;
  }
  // Room for every object resting on others and on the floor, and the arm:
  // about 30 contacts an object (multiccd gives a resting mesh several). MuJoCo 2.2.2 sizes some solver arrays by
  // njmax squared, so this is not made generous; a run that overflows it is
  // told by MuJoCo's contact-full warning, which the trials treat as an error.
  const std::size_t contacts = 200 + 30 * spec.objects.size();
  // Physics options (README, figures): multiccd, without which a mesh
  // resting on a box touches at one point and creeps; no noslip pass (it
  // cost half of a settled pile's step). Object geoms have condim 4; grasps
  // use the pads' condim 4 and friction (priority 1).
  const std::string env = spec.environment == "bin" ? "red_bin" : "wooden_table";
  std::ostringstream xml;
  xml << "<mujoco model=\"binpick cell (" << spec.environment << ", " << spec.objects.size() << " objects)\">\n"
      << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
      << "  <option timestep=\"" << spec.timestep_s
      << "\" cone=\"elliptic\" impratio=\"10\">\n"
      << "    <flag multiccd=\"enable\"/>\n  </option>\n"
      << "  <size nconmax=\"" << contacts << "\" njmax=\"" << 4 * contacts << "\"/>\n"
      << "  <visual>\n    <global offwidth=\"640\" offheight=\"480\"/>\n"
      << "    <map znear=\"0.01\" zfar=\"4\"/>\n    <quality shadowsize=\"4096\" offsamples=\"0\"/>\n  </visual>\n";
  if (spec.arm) {
    xml << "  <include file=\"../models/ur5/ur5_actuators.xml\"/>\n"
        << "  <include file=\"../models/gripper/gripper_actuators.xml\"/>\n";
  }
  xml << "  <include file=\"../models/common/cell.xml\"/>\n";
  if (spec.arm) xml << "  <include file=\"../models/ur5/ur5.xml\"/>\n";
  xml << "  <include file=\"../models/environments/" << env << ".xml\"/>\n"
      << "  <asset>\n" << assets.str() << "  </asset>\n"
      << "  <worldbody>\n" << bodies.str() << "  </worldbody>\n"
      << "</mujoco>\n";
  return xml.str();
}

ModelPtr load_scene(const SceneSpec& spec, const objects::Catalog& catalog) {
  const std::string xml = scene_xml(spec, catalog);
  // <tmp>/binpick-scene-XXXXXX/{models -> data models, scenes/scene.xml}
  std::string pattern = (fs::temp_directory_path() / "binpick-scene-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw ModelError("cannot create a temporary folder for the scene");
  const fs::path dir(pattern);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{dir};
  std::error_code ec;
  fs::create_directory_symlink(fs::path(data_dir()) / "models", dir / "models", ec);
  if (ec) throw ModelError("cannot link the models into " + dir.string() + ": " + ec.message());
  fs::create_directory(dir / "scenes", ec);
  const fs::path file = dir / "scenes" / "scene.xml";
  std::ofstream(file) << xml;
  return load_model(file.string());
}

}  // namespace binpick::sim
