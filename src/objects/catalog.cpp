#include "binpick/objects/catalog.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace binpick::objects {

namespace {

const std::set<std::string> kCategories = {"apc2016", "arc2017", "household", "office", "user", "graded"};
const std::set<std::string> kKeys = {"name",   "category",  "stands_for", "dimensions_m", "mass_kg",
                                     "friction", "volume_m3", "inertia_kg_m2", "parts",    "files",
                                     "source_sha256", "note"};

struct Where {
  std::string file;
  std::string entry;
  [[noreturn]] void fail(const std::string& what, const YAML::Node& node = YAML::Node()) const {
    std::string line;
    if (node.IsDefined() && !node.Mark().is_null()) line = " (line " + std::to_string(node.Mark().line + 1) + ")";
    throw std::runtime_error(file + ": " + entry + ": " + what + line);
  }
};

double number(const Where& w, const YAML::Node& node, const std::string& key) {
  if (!node.IsDefined() || !node.IsScalar()) w.fail(key + ": expected a number", node);
  const std::string& s = node.Scalar();
  double v = 0.0;
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  const auto res = std::from_chars(b, e, v);
  if (res.ec != std::errc() || res.ptr != e || !std::isfinite(v)) w.fail(key + ": '" + s + "' is not a finite number", node);
  return v;
}

std::string text(const Where& w, const YAML::Node& node, const std::string& key) {
  if (!node.IsDefined() || !node.IsScalar()) w.fail(key + ": expected a string", node);
  return node.Scalar();
}

const YAML::Node required(const Where& w, const YAML::Node& map, const std::string& key) {
  const YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) w.fail("missing field '" + key + "'", map);
  return n;
}

void append_number(std::string& s, double x) {
  if (x == 0.0) x = 0.0;
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  s.append(buf, res.ptr);
}

std::string num(double x) {
  std::string s;
  append_number(s, x);
  return s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

}  // namespace

const CatalogEntry* Catalog::find(const std::string& name) const {
  for (const auto& e : objects)
    if (e.name == name) return &e;
  return nullptr;
}

Catalog read_catalog(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": malformed YAML: " + e.msg +
                             (e.mark.is_null() ? std::string() : " (line " + std::to_string(e.mark.line + 1) + ")"));
  }
  Catalog cat;
  cat.folder = std::filesystem::absolute(std::filesystem::path(path)).parent_path().lexically_normal().string();
  Where top{path, "catalogue"};
  if (!root.IsMap()) top.fail("expected a mapping with 'objects'");
  for (const auto& kv : root)
    if (kv.first.Scalar() != "objects") top.fail("unknown key '" + kv.first.Scalar() + "'", kv.first);
  const YAML::Node list = root["objects"];
  if (!list.IsDefined() || !list.IsSequence()) top.fail("'objects' must be a sequence");
  std::set<std::string> names;
  int index = 0;
  for (const auto& item : list) {
    Where w{path, "object " + std::to_string(index)};
    if (!item.IsMap()) w.fail("expected a mapping", item);
    CatalogEntry e;
    e.name = text(w, required(w, item, "name"), "name");
    w.entry = "object " + std::to_string(index) + " '" + e.name + "'";
    if (!valid_name(e.name)) w.fail("name must match [a-z0-9_]+", item["name"]);
    if (!names.insert(e.name).second) w.fail("duplicate name '" + e.name + "'", item["name"]);
    for (const auto& kv : item)
      if (!kKeys.count(kv.first.Scalar())) w.fail("unknown key '" + kv.first.Scalar() + "'", kv.first);
    e.category = text(w, required(w, item, "category"), "category");
    if (!kCategories.count(e.category)) w.fail("unknown category '" + e.category + "'", item["category"]);
    if (item["stands_for"].IsDefined()) e.stands_for = text(w, item["stands_for"], "stands_for");
    const YAML::Node dims = required(w, item, "dimensions_m");
    if (!dims.IsSequence() || dims.size() != 3) w.fail("dimensions_m: expected [x, y, z]", dims);
    for (int k = 0; k < 3; ++k) {
      e.dimensions_m[k] = number(w, dims[k], "dimensions_m");
      if (!(e.dimensions_m[k] > 0.0)) w.fail("dimensions_m must be positive", dims);
    }
    e.mass_kg = number(w, required(w, item, "mass_kg"), "mass_kg");
    if (!(e.mass_kg > 0.0)) w.fail("mass_kg must be positive", item["mass_kg"]);
    if (item["friction"].IsDefined()) e.friction = number(w, item["friction"], "friction");
    if (!(e.friction > 0.0)) w.fail("friction must be positive", item["friction"]);
    e.volume_m3 = number(w, required(w, item, "volume_m3"), "volume_m3");
    if (!(e.volume_m3 > 0.0)) w.fail("volume_m3 must be positive", item["volume_m3"]);
    const YAML::Node inertia = required(w, item, "inertia_kg_m2");
    if (!inertia.IsSequence() || inertia.size() != 6)
      w.fail("inertia_kg_m2: expected [ixx, iyy, izz, ixy, ixz, iyz]", inertia);
    for (int k = 0; k < 6; ++k) e.inertia_kg_m2[k] = number(w, inertia[k], "inertia_kg_m2");
    for (int k = 0; k < 3; ++k)
      if (!(e.inertia_kg_m2[k] > 0.0)) w.fail("inertia_kg_m2: principal moments must be positive", inertia);
    const YAML::Node files = required(w, item, "files");
    if (!files.IsMap()) w.fail("files: expected a mapping with visual and collision", files);
    for (const auto& kv : files)
      if (kv.first.Scalar() != "visual" && kv.first.Scalar() != "collision")
        w.fail("files: unknown key '" + kv.first.Scalar() + "'", kv.first);
    e.visual_file = text(w, required(w, files, "visual"), "files.visual");
    const YAML::Node coll = required(w, files, "collision");
    if (!coll.IsSequence() || coll.size() == 0) w.fail("files.collision: expected a non-empty list", coll);
    for (const auto& c : coll) e.collision_files.push_back(text(w, c, "files.collision"));
    if (item["parts"].IsDefined()) {
      const double parts = number(w, item["parts"], "parts");
      if (parts != static_cast<double>(e.parts()))
        w.fail("parts (" + item["parts"].Scalar() + ") differs from the number of collision files (" +
                   std::to_string(e.parts()) + ")",
               item["parts"]);
    }
    if (item["source_sha256"].IsDefined()) e.source_sha256 = text(w, item["source_sha256"], "source_sha256");
    if (item["note"].IsDefined()) e.note = text(w, item["note"], "note");
    cat.objects.push_back(std::move(e));
    ++index;
  }
  return cat;
}

std::string catalog_yaml(const Catalog& catalog) {
  std::string s = "# binpick object catalogue (see include/binpick/objects/catalog.hpp)\nobjects:\n";
  for (const auto& e : catalog.objects) {
    s += "  - name: " + e.name + "\n";
    s += "    category: " + e.category + "\n";
    s += "    stands_for: " + quoted(e.stands_for) + "\n";
    s += "    dimensions_m: [" + num(e.dimensions_m[0]) + ", " + num(e.dimensions_m[1]) + ", " +
         num(e.dimensions_m[2]) + "]\n";
    s += "    mass_kg: " + num(e.mass_kg) + "\n";
    s += "    friction: " + num(e.friction) + "\n";
    s += "    volume_m3: " + num(e.volume_m3) + "\n";
    s += "    inertia_kg_m2: [";
    for (int k = 0; k < 6; ++k) s += (k ? ", " : "") + num(e.inertia_kg_m2[k]);
    s += "]\n";
    s += "    parts: " + std::to_string(e.parts()) + "\n";
    s += "    files:\n";
    s += "      visual: " + quoted(e.visual_file) + "\n";
    s += "      collision: [";
    for (std::size_t k = 0; k < e.collision_files.size(); ++k) s += (k ? ", " : "") + quoted(e.collision_files[k]);
    s += "]\n";
    if (!e.source_sha256.empty()) s += "    source_sha256: " + quoted(e.source_sha256) + "\n";
    if (!e.note.empty()) s += "    note: " + quoted(e.note) + "\n";
  }
  return s;
}

std::string catalog_file(const std::string& file_or_folder) {
  if (std::filesystem::is_directory(file_or_folder))
    return (std::filesystem::path(file_or_folder) / "catalog.yaml").string();
  return file_or_folder;
}

std::string builtin_catalog_path(const std::string& data_dir) { return data_dir + "/models/objects/catalog.yaml"; }

ObjectMjcf object_mjcf(const Catalog& catalog, const CatalogEntry& entry, const std::string& prefix,
                       const Eigen::Vector3d& pos, const Eigen::Vector4d& quat_wxyz) {
  namespace fs = std::filesystem;
  auto abs_path = [&](const std::string& rel) {
    return xml_escape(fs::absolute(fs::path(catalog.folder) / rel).lexically_normal().string());
  };
  ObjectMjcf out;
  out.assets += "<mesh name=\"" + prefix + "_visual\" file=\"" + abs_path(entry.visual_file) + "\"/>\n";
  for (std::size_t k = 0; k < entry.collision_files.size(); ++k) {
    char part[32];
    std::snprintf(part, sizeof part, "_part_%02d", static_cast<int>(k));
    out.assets += "<mesh name=\"" + prefix + part + "\" file=\"" + abs_path(entry.collision_files[k]) + "\"/>\n";
  }
  // A colour from the name, deterministic.
  unsigned h = 2166136261u;
  for (char c : entry.name) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  const double r = 0.25 + 0.7 * static_cast<double>(h & 0xff) / 255.0;
  const double g = 0.25 + 0.7 * static_cast<double>((h >> 8) & 0xff) / 255.0;
  const double b = 0.25 + 0.7 * static_cast<double>((h >> 16) & 0xff) / 255.0;
  const auto& I = entry.inertia_kg_m2;
  std::string& s = out.body;
  s += "<body name=\"" + prefix + "\" pos=\"" + num(pos.x()) + " " + num(pos.y()) + " " + num(pos.z()) + "\" quat=\"" +
       num(quat_wxyz[0]) + " " + num(quat_wxyz[1]) + " " + num(quat_wxyz[2]) + " " + num(quat_wxyz[3]) + "\">\n";
  s += "  <freejoint/>\n";
  s += "  <inertial pos=\"0 0 0\" mass=\"" + num(entry.mass_kg) + "\" fullinertia=\"" + num(I[0]) + " " + num(I[1]) +
       " " + num(I[2]) + " " + num(I[3]) + " " + num(I[4]) + " " + num(I[5]) + "\"/>\n";
  for (std::size_t k = 0; k < entry.collision_files.size(); ++k) {
    char part[32];
    std::snprintf(part, sizeof part, "_part_%02d", static_cast<int>(k));
    s += "  <geom type=\"mesh\" mesh=\"" + prefix + part + "\" friction=\"" + num(entry.friction) +
         " 0.005 0.0001\" condim=\"4\" group=\"3\"/>\n";
  }
  s += "  <geom type=\"mesh\" mesh=\"" + prefix + "_visual\" contype=\"0\" conaffinity=\"0\" group=\"1\" rgba=\"" +
       num(std::round(r * 1000) / 1000) + " " + num(std::round(g * 1000) / 1000) + " " +
       num(std::round(b * 1000) / 1000) + " 1\"/>\n";
  s += "</body>\n";
  return out;
}

}  // namespace binpick::objects
