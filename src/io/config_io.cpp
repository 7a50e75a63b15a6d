#include "binpick/io/config_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "binpick/io/error.hpp"
#include "yaml_scalars.hpp"

namespace binpick::io {
namespace {

namespace fs = std::filesystem;
using detail::fail;

/// One configurable value, addressed by its dotted key ("filter.depth_margin_m").
/// The same table drives the reader and the JSON writer, so the two always
/// use the same names.
struct Field {
  std::string key;
  double* real = nullptr;
  int* integer = nullptr;
  // Enumerations: parse returns false for an unknown name.
  std::function<bool(const std::string&)> parse;
  std::function<std::string()> name;
  std::string choices;
};

template <typename E>
Field enum_field(std::string key, E* target, std::vector<std::pair<E, std::string>> names) {
  Field f;
  f.key = std::move(key);
  for (const auto& [value, text] : names) f.choices += (f.choices.empty() ? "" : ", ") + text;
  f.parse = [target, names](const std::string& text) {
    for (const auto& [value, candidate] : names) {
      if (candidate == text) {
        *target = value;
        return true;
      }
    }
    return false;
  };
  f.name = [target, names] {
    for (const auto& [value, candidate] : names) {
      if (value == *target) return candidate;
    }
    return std::string("unknown");
  };
  return f;
}

/// Each value with the core's name for it (to_string), so files and the
/// core's messages spell enumerations alike.
template <typename E>
std::vector<std::pair<E, std::string>> named(const std::vector<E>& values) {
  std::vector<std::pair<E, std::string>> names;
  for (E value : values) names.emplace_back(value, to_string(value));
  return names;
}

Field real_field(std::string key, double* target) {
  Field f;
  f.key = std::move(key);
  f.real = target;
  return f;
}

Field int_field(std::string key, int* target) {
  Field f;
  f.key = std::move(key);
  f.integer = target;
  return f;
}

/// Every field of `c`, pointing into it.
std::vector<Field> fields(PlanConfig& c) {
  Field planner = enum_field("planner", &c.planner, named(all_planners()));
  // The core's own parser decides which names are planners.
  planner.parse = [&c](const std::string& text) {
    const std::optional<PlannerKind> kind = planner_from_string(text);
    if (kind) c.planner = *kind;
    return kind.has_value();
  };

  return {
      planner,
      int_field("top_n", &c.top_n),
      int_field("min_region_area_px", &c.min_region_area_px),
      real_field("gripper.opening_px", &c.gripper.opening_px),
      real_field("gripper.finger_width_m", &c.gripper.finger_width_m),
      real_field("gripper.finger_clearance_m", &c.gripper.finger_clearance_m),
      real_field("gripper.max_opening_m", &c.gripper.max_opening_m),
      real_field("gripper.max_finger_depth_m", &c.gripper.max_finger_depth_m),
      int_field("sampling.count", &c.sampling.count),
      enum_field("sampling.method", &c.sampling.method,
                 named(std::vector<SamplingMethod>{SamplingMethod::kStratified,
                                                   SamplingMethod::kIndependent})),
      enum_field("background.method", &c.background.method,
                 named(std::vector<BackgroundMethod>{BackgroundMethod::kPlane,
                                                     BackgroundMethod::kPercentile})),
      real_field("background.percentile", &c.background.percentile),
      int_field("background.grid_step_px", &c.background.grid_step_px),
      int_field("background.ransac_iterations", &c.background.ransac_iterations),
      real_field("background.inlier_tolerance_m", &c.background.inlier_tolerance_m),
      real_field("filter.depth_margin_m", &c.filter.depth_margin_m),
      real_field("filter.end_depth_difference_m", &c.filter.end_depth_difference_m),
      int_field("kmeans.clusters", &c.kmeans.clusters),
      int_field("kmeans.max_iterations", &c.kmeans.max_iterations),
      int_field("kmeans.restarts", &c.kmeans.restarts),
      real_field("kmeans.tolerance_px", &c.kmeans.tolerance_px),
      int_field("kmeans.max_points", &c.kmeans.max_points),
      enum_field(
          "axis.formula", &c.axis.formula,
          named(std::vector<AxisFormula>{AxisFormula::kStandard, AxisFormula::kPaperPrinted})),
      enum_field("gdi.score", &c.gdi.score,
                 named(std::vector<GdiScore>{GdiScore::kMaxDeviation, GdiScore::kFreeFraction})),
      int_field("gdi.samples_along", &c.gdi.samples_along),
      int_field("gdi.samples_across", &c.gdi.samples_across),
      real_field("gdi.insertion_depth_m", &c.gdi.insertion_depth_m),
      real_field("gdi_plus.finger_thickness_m", &c.gdi_plus.finger_thickness_m),
      real_field("gdi_plus.opening_margin_m", &c.gdi_plus.opening_margin_m),
      real_field("gdi_plus.min_insertion_m", &c.gdi_plus.min_insertion_m),
      real_field("gdi_plus.insertion_depth_m", &c.gdi_plus.insertion_depth_m),
      real_field("gdi_plus.side_clearance_m", &c.gdi_plus.side_clearance_m),
      real_field("gdi_plus.edge_slack_m", &c.gdi_plus.edge_slack_m),
      real_field("gdi_plus.floor_noise_m", &c.gdi_plus.floor_noise_m),
      real_field("gdi_plus.palm_length_m", &c.gdi_plus.palm_length_m),
      real_field("gdi_plus.palm_width_m", &c.gdi_plus.palm_width_m),
      real_field("gdi_plus.palm_height_m", &c.gdi_plus.palm_height_m),
  };
}

std::string section_of(const std::string& key) {
  const std::size_t dot = key.find('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

/// "a, b, c": the keys allowed directly under `section` ("" = top level).
std::string keys_under(const std::vector<Field>& table, const std::string& section) {
  std::vector<std::string> names;
  std::set<std::string> sections;
  for (const Field& f : table) {
    const std::string s = section_of(f.key);
    if (section.empty()) {
      if (s.empty()) {
        names.push_back(f.key);
      } else if (sections.insert(s).second) {
        names.push_back(s);
      }
    } else if (s == section) {
      names.push_back(f.key.substr(section.size() + 1));
    }
  }
  if (section.empty()) names.emplace_back("roi");
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

void set_field(const std::string& source, const Field& f, const YAML::Node& value) {
  if (f.real) {
    *f.real = detail::to_double(source, f.key, value);
  } else if (f.integer) {
    *f.integer = detail::to_int(source, f.key, value);
  } else {
    const std::string text = detail::to_string_value(source, f.key, value);
    if (!f.parse(text)) {
      fail(source, f.key, value, "unknown value '" + text + "', expected one of " + f.choices);
    }
  }
}

cv::Point2d read_point(const std::string& source, const std::string& key, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 2) {
    fail(source, key, node, "expected a point [x, y], got " + detail::describe_node(node));
  }
  return {detail::to_double(source, key + "[0]", node[0]),
          detail::to_double(source, key + "[1]", node[1])};
}

// The core's message without its own prefix: the key says what it is about.
std::string without_prefix(const std::string& what, const std::string& prefix) {
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

Eigen::Vector3d read_point3(const std::string& source, const std::string& key, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 3) {
    fail(source, key, node, "expected a point [x, y, z] in metres, got " + detail::describe_node(node));
  }
  return {detail::to_double(source, key + "[0]", node[0]), detail::to_double(source, key + "[1]", node[1]),
          detail::to_double(source, key + "[2]", node[2])};
}

// The world forms' sub-keys: each given once, none unknown.
std::map<std::string, YAML::Node> read_sub_keys(const std::string& source, const std::string& key,
                                                const YAML::Node& value, const std::vector<std::string>& allowed,
                                                const std::vector<std::string>& required) {
  std::string names;
  for (const auto& a : allowed) names += (names.empty() ? "" : ", ") + a;
  if (!value.IsMap()) fail(source, key, value, "expected a mapping of " + names + ", got " + detail::describe_node(value));
  std::map<std::string, YAML::Node> out;
  for (const auto& item : value) {
    const std::string dotted = detail::key_name(source, key, item.first);
    const std::string name = dotted.substr(key.size() + 1);
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      fail(source, dotted, item.first, "unknown key (" + key + " has " + names + ")");
    }
    if (!out.emplace(name, item.second).second) fail(source, dotted, item.first, "duplicate key");
  }
  for (const auto& r : required) {
    if (out.count(r) == 0) fail(source, key, value, "missing " + r + " (" + key + " has " + names + ")");
  }
  return out;
}

void read_roi(const std::string& source, const YAML::Node& node, PlanFile& file) {
  if (!node.IsMap() || node.size() != 1) {
    fail(source, "roi", node, "expected a mapping with exactly one of rectangle, polygon, box, tote");
  }
  const auto entry = *node.begin();
  const std::string key = detail::key_name(source, "roi", entry.first);
  const YAML::Node value = entry.second;
  file.roi_form = key.substr(4);
  if (key == "roi.rectangle") {
    if (!value.IsSequence() || value.size() != 4) {
      fail(source, key, value,
           "expected [x0, y0, x1, y1], got " + detail::describe_node(value) +
               (value.IsSequence() ? " of " + std::to_string(value.size()) + " values"
                                   : std::string()));
    }
    double v[4];
    for (std::size_t i = 0; i < 4; ++i) {
      v[i] = detail::to_double(source, key + "[" + std::to_string(i) + "]", value[i]);
    }
    if (!(v[0] < v[2] && v[1] < v[3])) {
      fail(source, key, value, "needs x0 < x1 and y0 < y1");
    }
    file.roi = RegionOfInterest::rectangle(v[0], v[1], v[2], v[3]);
    return;
  }
  if (key == "roi.polygon") {
    if (!value.IsSequence() || value.size() < 3) {
      fail(source, key, value,
           "expected a sequence of at least 3 points [[x, y], ...], got " +
               detail::describe_node(value) +
               (value.IsSequence() ? " of " + std::to_string(value.size()) + " points"
                                   : std::string()));
    }
    RegionOfInterest roi;
    for (std::size_t i = 0; i < value.size(); ++i) {
      roi.polygon.push_back(read_point(source, key + "[" + std::to_string(i) + "]", value[i]));
    }
    file.roi = roi;
    return;
  }
  if (key == "roi.box") {
    const auto sub = read_sub_keys(source, key, value, {"min", "max"}, {"min", "max"});
    const Eigen::Vector3d lo = read_point3(source, key + ".min", sub.at("min"));
    const Eigen::Vector3d hi = read_point3(source, key + ".max", sub.at("max"));
    try {
      file.task_space_box = TaskSpaceBox::axis_aligned(lo, hi);
    } catch (const std::invalid_argument& e) {
      fail(source, key, value, without_prefix(e.what(), "task-space box: "));
    }
    return;
  }
  if (key == "roi.tote") {
    const auto sub =
        read_sub_keys(source, key, value, {"corners", "height_m", "inset_m", "below_m"}, {"corners"});
    const YAML::Node corners = sub.at("corners");
    if (!corners.IsSequence() || corners.size() != 4) {
      fail(source, key + ".corners", corners,
           "expected the 4 corners of the tote's inner floor [[x, y, z], ...] in order around it, got " +
               detail::describe_node(corners) +
               (corners.IsSequence() ? " of " + std::to_string(corners.size()) + " points" : std::string()));
    }
    std::array<Eigen::Vector3d, 4> c;
    for (std::size_t i = 0; i < 4; ++i) {
      c[i] = read_point3(source, key + ".corners[" + std::to_string(i) + "]", corners[i]);
    }
    auto number = [&](const std::string& name, double fallback) {
      return sub.count(name) ? detail::to_double(source, key + "." + name, sub.at(name)) : fallback;
    };
    const double height = number("height_m", TaskSpaceBox::kToteHeight_m);
    const double inset = number("inset_m", TaskSpaceBox::kToteInset_m);
    const double below = number("below_m", TaskSpaceBox::kToteBelow_m);
    try {
      file.task_space_box = TaskSpaceBox::tote(c, height, inset, below);
    } catch (const std::invalid_argument& e) {
      fail(source, key, value, without_prefix(e.what(), "tote: "));
    }
    return;
  }
  fail(source, key, entry.first, "unknown key (expected rectangle, polygon, box or tote)");
}

/// JSON number, or null where JSON has no number (NaN, infinity).
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

PlanFile parse_plan_config(const std::string& yaml_text, const std::string& source) {
  // const: operator[] on a non-const node would insert the keys it looks up.
  const YAML::Node root = [&] {
    try {
      return YAML::Load(yaml_text);
    } catch (const YAML::Exception& e) {
      throw InputError(source, detail::yaml_error_text(e));
    }
  }();

  PlanFile file;
  const std::vector<Field> table = fields(file.config);
  if (root.IsNull()) return file;  // an empty file: every default
  if (!root.IsMap()) {
    throw InputError(
        source, "expected a mapping of configuration keys, got " + detail::describe_node(root));
  }

  std::set<std::string> sections;
  for (const Field& f : table) {
    if (!section_of(f.key).empty()) sections.insert(section_of(f.key));
  }
  auto find_field = [&table](const std::string& key) -> const Field* {
    for (const Field& f : table) {
      if (f.key == key) return &f;
    }
    return nullptr;
  };

  std::set<std::string> seen;
  for (const auto& entry : root) {
    const std::string key = detail::key_name(source, "", entry.first);
    if (!seen.insert(key).second) fail(source, key, entry.first, "duplicate key");
    const YAML::Node value = entry.second;
    if (key == "roi") {
      read_roi(source, value, file);
    } else if (sections.count(key) > 0) {
      if (!value.IsMap()) {
        fail(source, key, value, "expected a mapping, got " + detail::describe_node(value));
      }
      std::set<std::string> seen_in_section;
      for (const auto& item : value) {
        const std::string dotted = detail::key_name(source, key, item.first);
        if (!seen_in_section.insert(dotted).second) {
          fail(source, dotted, item.first, "duplicate key");
        }
        const Field* f = find_field(dotted);
        if (!f) {
          fail(source, dotted, item.first,
               "unknown key (" + key + " has " + keys_under(table, key) + ")");
        }
        set_field(source, *f, item.second);
      }
    } else if (const Field* f = find_field(key)) {
      set_field(source, *f, value);
    } else {
      fail(source, key, entry.first, "unknown key (expected " + keys_under(table, "") + ")");
    }
  }

  try {
    file.config.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(source, e.what());
  }
  return file;
}

PlanFile read_plan_config(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InputError(path, "file not found");
  if (fs::is_directory(status)) throw InputError(path, "is a directory, not a config YAML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file for reading");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "read error");
  return parse_plan_config(text, path);
}

nlohmann::json plan_config_json(const PlanConfig& config) {
  PlanConfig copy = config;  // the field table points into a mutable config
  nlohmann::json out = nlohmann::json::object();
  for (const Field& f : fields(copy)) {
    nlohmann::json value;
    if (f.real) {
      value = number(*f.real);
    } else if (f.integer) {
      value = *f.integer;
    } else {
      value = f.name();
    }
    const std::string section = section_of(f.key);
    if (section.empty()) {
      out[f.key] = value;
    } else {
      out[section][f.key.substr(section.size() + 1)] = value;
    }
  }
  return out;
}

std::string roi_config_yaml(const RegionOfInterest& roi, const std::string& comment) {
  std::ostringstream yaml;
  yaml.precision(17);
  yaml << "# " << comment << "\nroi:\n  polygon: [";
  for (std::size_t i = 0; i < roi.polygon.size(); ++i) {
    yaml << (i ? ", " : "") << "[" << roi.polygon[i].x << ", " << roi.polygon[i].y << "]";
  }
  yaml << "]\n";
  return yaml.str();
}

std::string tote_config_yaml(const std::array<Eigen::Vector3d, 4>& corners_world, double height_m, double inset_m,
                             const std::string& comment) {
  std::ostringstream yaml;
  yaml.precision(12);  // millimetres and far below; 17 digits would show 0.29999999999999999
  yaml << "# " << comment << "\nroi:\n  tote:\n    corners: [";
  for (std::size_t i = 0; i < corners_world.size(); ++i) {
    const Eigen::Vector3d& c = corners_world[i];
    yaml << (i ? ", " : "") << "[" << c.x() << ", " << c.y() << ", " << c.z() << "]";
  }
  yaml << "]\n    height_m: " << height_m << "\n    inset_m: " << inset_m << "\n";
  return yaml.str();
}

}  // namespace binpick::io
