#include "binpick/bench/experiment.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <exception>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include <opencv2/core/utility.hpp>
#include <yaml-cpp/yaml.h>

#include "binpick/io/config_io.hpp"
#include "binpick/io/error.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/oracle.hpp"
#include "binpick/sim/true_segmentation.hpp"
#include "core/rng.hpp"
#include "io/yaml_scalars.hpp"

namespace binpick::bench {

using namespace binpick::trial;  // the loop this runner drives
namespace {

namespace fs = std::filesystem;
using io::detail::fail;
using io::detail::to_double;
using io::detail::to_int;
using io::detail::to_string_value;

void check_keys(const std::string& file, const std::string& where, const YAML::Node& node,
                const std::set<std::string>& allowed) {
  if (!node.IsMap()) fail(file, where, node, "expected a mapping, got " + io::detail::describe_node(node));
  for (const auto& kv : node) {
    // (YAML allows a mapping, a sequence or null as a key, "? {a: 1}: 2":
    // key_name refuses them; found by fuzz_experiment.)
    const std::string dotted = io::detail::key_name(file, where, kv.first);
    if (!allowed.count(kv.first.Scalar())) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(file, dotted, kv.first, "unknown key (expected one of: " + list + ")");
    }
  }
}

bool to_bool(const std::string& file, const std::string& key, const YAML::Node& node) {
  const std::string v = node.IsDefined() && node.IsScalar() ? node.Scalar() : "";
  if (v == "true") return true;
  if (v == "false") return false;
  fail(file, key, node, "expected true or false, got " + io::detail::describe_node(node));
}

// Reads `node[key]` into `value` when present, checking the range.
template <typename T, typename Read>
void optional_field(const YAML::Node& node, const std::string& key, T& value, Read read) {
  if (node[key]) value = read(node[key]);
}

}  // namespace

Experiment with_planners(Experiment e, const std::vector<trial::Method>& planners) {
  e.planners = planners;
  std::vector<trial::Method> band;
  for (const trial::Method& m : e.band.planners)
    if (std::find(planners.begin(), planners.end(), m) != planners.end()) band.push_back(m);
  e.band.planners = band;
  if (band.empty()) e.band.draws = 0;
  return e;
}

std::string Band::text() const {
  char out[256];
  std::snprintf(out, sizeof out,
                "friction x U(%.2f, %.2f), object mass x U(%.2f, %.2f), depth noise x U(%.2f, %.2f), the camera's "
                "pose off by U(-%.0f, %.0f) mm an axis and up to %.1f deg about a random axis",
                1 - cell.friction, 1 + cell.friction, 1 - cell.mass, 1 + cell.mass, 1 - cell.noise, 1 + cell.noise,
                1000 * cell.camera_m, 1000 * cell.camera_m, cell.camera_deg);
  return out;
}

void Experiment::validate() const {
  if (!std::regex_match(name, std::regex("[a-z0-9_]+")))
    throw std::invalid_argument("name must be [a-z0-9_]+, got '" + name + "'");
  if (table != "I" && table != "II" && table != "III" && table != "extra")
    throw std::invalid_argument("table must be I, II, III or extra, got '" + table + "'");
  scene.validate();
  if (planners.empty()) throw std::invalid_argument("planners must name at least one planner");
  if (repeats < 1 || repeats > 1000) throw std::invalid_argument("repeats must be in [1, 1000], got " + std::to_string(repeats));
  plan.validate();
  k.validate();
  attempt.validate();
  limits.validate();
  sleep.validate();
  if (band.draws < 0 || band.draws > 1000)
    throw std::invalid_argument("band.draws must be in [0, 1000], got " + std::to_string(band.draws));
  if (band.repeats < 0 || band.repeats > 1000)
    throw std::invalid_argument("band.repeats must be in [0, 1000], got " + std::to_string(band.repeats));
  if (band.on() && band.planners.empty()) throw std::invalid_argument("band.planners must name at least one planner");
  for (std::size_t i = 0; band.on() && i < band.planners.size(); ++i) {
    const trial::Method& m = band.planners[i];
    if (std::find(planners.begin(), planners.end(), m) == planners.end())
      throw std::invalid_argument("band.planners: " + m.name + " is not one of the experiment's planners");
    if (std::find(band.planners.begin(), band.planners.begin() + static_cast<long>(i), m) !=
        band.planners.begin() + static_cast<long>(i))
      throw std::invalid_argument("band.planners: " + m.name + " twice");
  }
  band.cell.validate();
}

nlohmann::json Experiment::to_json() const {
  nlohmann::json j;
  j["name"] = name;
  j["title"] = title;
  j["table"] = table;
  j["label"] = label;
  j["source"] = source;
  j["environment"] = scene.environment;
  j["arrangement"] = sim::to_string(scene.arrangement);
  j["objects"] = scene.objects;
  if (scene.arrangement == sim::Arrangement::kSeparated) {  // clutter does not use them
    j["separation"] = sim::to_string(scene.separation);
    j["min_gap_m"] = scene.min_gap_m;
    j["wall_gap_m"] = scene.wall_gap_m;
  }
  if (scene.drop_spread != 1.0) j["drop_spread"] = scene.drop_spread;  // written only where set: old files' bytes stay
  if (scene.keep_first) j["keep_first"] = true;
  if (!grid.empty()) {
    nlohmann::json g = nlohmann::json::array();
    for (const auto& [key, value] : grid) g.push_back({key, value});
    j["grid"] = g;
  }
  j["pool"] = {{"names", scene.pool},
               {"max_middle_dimension_m", scene.max_middle_dimension_m},
               {"min_smallest_dimension_m", scene.min_smallest_dimension_m}};
  std::vector<std::string> p;
  for (const Method& method : planners) p.push_back(method.name);
  j["planners"] = p;
  j["repeats"] = repeats;
  j["seed"] = seed;
  if (paper) j["paper"] = {{"not", paper->not_}, {"op", paper->op}, {"mt", paper->mt}, {"alpha", paper->alpha_pct}, {"beta", paper->beta_pct}};
  j["k"] = k.per_object ? nlohmann::json{{"per_object", true}} : nlohmann::json{{"min", k.k_min}, {"max", k.k_max}};
  j["limits"] = {{"protocol", trial::to_string(limits.protocol)},
                 {"max_attempts", limits.max_attempts},
                 {"max_consecutive_failures", limits.max_consecutive_failures},
                 {"count_unexecuted", limits.count_unexecuted}};
  j["attempt"] = {{"approach_height_m", attempt.approach_height_m}, {"lift_height_m", attempt.lift_height_m},
                  {"grip_force_n", attempt.grip_force_n}, {"open_fully", attempt.open_fully},
                  {"opening_margin_m", attempt.opening_margin_m},
                  {"descent_force_limit_n", attempt.descent_force_limit_n},
                  {"floor_clearance_m", attempt.floor_clearance_m}, {"wall_clearance_m", attempt.wall_clearance_m},
                  {"min_finger_depth_m", attempt.min_finger_depth_m}};
  j["sleep"] = {{"enabled", sleep.enabled}, {"motion_m", sleep.motion_m}, {"time_s", sleep.time_s}};
  if (band.on()) {  // written only where set: old files' bytes stay
    std::vector<std::string> bp;
    for (const Method& method : band.planners) bp.push_back(method.name);
    j["band"] = {{"draws", band.draws},           {"repeats", band.repeats},       {"planners", bp},
                 {"friction", band.cell.friction}, {"mass", band.cell.mass},       {"noise", band.cell.noise},
                 {"camera_m", band.cell.camera_m}, {"camera_deg", band.cell.camera_deg}};
  }
  j["plan"] = io::plan_config_json(plan);
  return j;
}

namespace {

// An experiment from its YAML (a file's, a grid point's or a sweep's copy):
// `path` names it in messages; `stem`, when set, is the name it must have
// (a file's stem); `copy`: a sweep's copy, which also carries its source and
// grid.
Experiment parse_experiment(const YAML::Node& root, const std::string& path, const std::optional<std::string>& stem,
                            bool copy) {
  std::set<std::string> keys = {"name",  "title", "table", "label",     "environment", "arrangement", "objects",
                                "planners", "repeats", "seed", "paper", "k", "pool", "limits", "attempt", "sleep",
                                "plan", "separation", "min_gap_m", "wall_gap_m", "drop_spread", "keep_first",
                                "band"};
  if (copy) keys.insert({"source", "grid"});
  check_keys(path, "", root, keys);
  Experiment e;
  e.source = path;
  if (stem) e.name = *stem;
  optional_field(root, "name", e.name, [&](const YAML::Node& n) { return to_string_value(path, "name", n); });
  if (stem && e.name != *stem)
    fail(path, "name", root["name"], "must be the file's stem '" + *stem + "', got '" + e.name + "'");
  if (copy) {
    optional_field(root, "source", e.source, [&](const YAML::Node& n) { return to_string_value(path, "source", n); });
    if (const YAML::Node g = root["grid"]) {
      if (!g.IsSequence()) fail(path, "grid", g, "expected a list of [key, value] pairs");
      for (std::size_t i = 0; i < g.size(); ++i) {
        if (!g[i].IsSequence() || g[i].size() != 2) fail(path, "grid", g[i], "expected a [key, value] pair");
        e.grid.emplace_back(to_string_value(path, "grid", g[i][0]), to_string_value(path, "grid", g[i][1]));
      }
    }
  }
  optional_field(root, "drop_spread", e.scene.drop_spread,
                 [&](const YAML::Node& n) { return to_double(path, "drop_spread", n); });
  optional_field(root, "keep_first", e.scene.keep_first,
                 [&](const YAML::Node& n) { return to_bool(path, "keep_first", n); });
  optional_field(root, "title", e.title, [&](const YAML::Node& n) { return to_string_value(path, "title", n); });
  optional_field(root, "table", e.table, [&](const YAML::Node& n) { return to_string_value(path, "table", n); });
  optional_field(root, "label", e.label, [&](const YAML::Node& n) { return to_string_value(path, "label", n); });
  optional_field(root, "environment", e.scene.environment,
                 [&](const YAML::Node& n) { return to_string_value(path, "environment", n); });
  if (root["arrangement"]) {
    const std::string a = to_string_value(path, "arrangement", root["arrangement"]);
    if (a == "clutter") e.scene.arrangement = sim::Arrangement::kClutter;
    else if (a == "separated") e.scene.arrangement = sim::Arrangement::kSeparated;
    else fail(path, "arrangement", root["arrangement"], "expected clutter or separated, got '" + a + "'");
  }
  optional_field(root, "objects", e.scene.objects, [&](const YAML::Node& n) { return to_int(path, "objects", n); });
  if (root["separation"]) {
    const std::string v = to_string_value(path, "separation", root["separation"]);
    if (v == "strict") e.scene.separation = sim::Separation::kStrict;
    else if (v == "crowded") e.scene.separation = sim::Separation::kCrowded;
    else fail(path, "separation", root["separation"], "expected strict or crowded, got '" + v + "'");
  } else if (copy) {
    e.scene.separation = sim::Separation::kCrowded;  // a sweep's copy from before the strict rule
  }
  optional_field(root, "min_gap_m", e.scene.min_gap_m, [&](const YAML::Node& n) { return to_double(path, "min_gap_m", n); });
  optional_field(root, "wall_gap_m", e.scene.wall_gap_m, [&](const YAML::Node& n) { return to_double(path, "wall_gap_m", n); });
  if (root["planners"]) {
    const YAML::Node n = root["planners"];
    if (!n.IsSequence() || n.size() == 0) fail(path, "planners", n, "expected a list of planner names");
    e.planners.clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string name = to_string_value(path, "planners", n[i]);
      const auto method = method_from_string(name);
      if (!method) fail(path, "planners", n[i], "unknown planner '" + name + "' (" + method_names() + ")");
      e.planners.push_back(*method);
    }
  }
  optional_field(root, "repeats", e.repeats, [&](const YAML::Node& n) { return to_int(path, "repeats", n); });
  if (root["seed"]) {
    const int s = to_int(path, "seed", root["seed"]);
    if (s < 0) fail(path, "seed", root["seed"], "must be >= 0, got " + std::to_string(s));
    e.seed = static_cast<std::uint64_t>(s);
  }
  if (const YAML::Node p = root["paper"]) {
    check_keys(path, "paper", p, {"not", "op", "mt", "alpha", "beta"});
    PaperRow row;
    row.not_ = to_int(path, "paper.not", p["not"]);
    row.op = to_int(path, "paper.op", p["op"]);
    row.mt = to_int(path, "paper.mt", p["mt"]);
    row.alpha_pct = to_double(path, "paper.alpha", p["alpha"]);
    row.beta_pct = to_double(path, "paper.beta", p["beta"]);
    e.paper = row;
  }
  if (const YAML::Node k = root["k"]) {
    check_keys(path, "k", k, {"min", "max", "per_object"});
    optional_field(k, "min", e.k.k_min, [&](const YAML::Node& n) { return to_int(path, "k.min", n); });
    optional_field(k, "max", e.k.k_max, [&](const YAML::Node& n) { return to_int(path, "k.max", n); });
    optional_field(k, "per_object", e.k.per_object, [&](const YAML::Node& n) { return to_bool(path, "k.per_object", n); });
  }
  if (const YAML::Node p = root["pool"]) {
    check_keys(path, "pool", p, {"names", "max_middle_dimension_m", "min_smallest_dimension_m"});
    if (const YAML::Node n = p["names"]) {
      if (!n.IsSequence()) fail(path, "pool.names", n, "expected a list of catalogue names");
      for (std::size_t i = 0; i < n.size(); ++i) e.scene.pool.push_back(to_string_value(path, "pool.names", n[i]));
    }
    optional_field(p, "max_middle_dimension_m", e.scene.max_middle_dimension_m,
                   [&](const YAML::Node& n) { return to_double(path, "pool.max_middle_dimension_m", n); });
    optional_field(p, "min_smallest_dimension_m", e.scene.min_smallest_dimension_m,
                   [&](const YAML::Node& n) { return to_double(path, "pool.min_smallest_dimension_m", n); });
  }
  if (copy) e.limits.protocol = trial::Protocol::kFailureCap;  // a sweep's copy from before the protocols were named
  if (const YAML::Node l = root["limits"]) {
    check_keys(path, "limits", l, {"protocol", "max_attempts", "max_consecutive_failures", "count_unexecuted"});
    if (l["protocol"]) {
      const std::string v = to_string_value(path, "limits.protocol", l["protocol"]);
      const std::optional<trial::Protocol> p = trial::protocol_from_string(v);
      if (!p) fail(path, "limits.protocol", l["protocol"], "expected paper or failure_cap, got '" + v + "'");
      e.limits.protocol = *p;
    }
    optional_field(l, "max_attempts", e.limits.max_attempts, [&](const YAML::Node& n) { return to_int(path, "limits.max_attempts", n); });
    optional_field(l, "max_consecutive_failures", e.limits.max_consecutive_failures,
                   [&](const YAML::Node& n) { return to_int(path, "limits.max_consecutive_failures", n); });
    optional_field(l, "count_unexecuted", e.limits.count_unexecuted,
                   [&](const YAML::Node& n) { return to_bool(path, "limits.count_unexecuted", n); });
  }
  if (const YAML::Node a = root["attempt"]) {
    check_keys(path, "attempt", a,
               {"approach_height_m", "lift_height_m", "grip_force_n", "opening_margin_m", "descent_force_limit_n",
                "floor_clearance_m", "wall_clearance_m", "min_finger_depth_m", "open_fully"});
    optional_field(a, "open_fully", e.attempt.open_fully,
                   [&](const YAML::Node& n) { return to_bool(path, "attempt.open_fully", n); });
    auto d = [&](const char* key, double& v) {
      optional_field(a, key, v, [&](const YAML::Node& n) { return to_double(path, std::string("attempt.") + key, n); });
    };
    d("approach_height_m", e.attempt.approach_height_m);
    d("lift_height_m", e.attempt.lift_height_m);
    d("grip_force_n", e.attempt.grip_force_n);
    d("opening_margin_m", e.attempt.opening_margin_m);
    d("descent_force_limit_n", e.attempt.descent_force_limit_n);
    d("floor_clearance_m", e.attempt.floor_clearance_m);
    d("wall_clearance_m", e.attempt.wall_clearance_m);
    d("min_finger_depth_m", e.attempt.min_finger_depth_m);
  }
  if (const YAML::Node s = root["sleep"]) {
    check_keys(path, "sleep", s, {"enabled", "motion_m", "time_s"});
    optional_field(s, "enabled", e.sleep.enabled, [&](const YAML::Node& n) { return to_bool(path, "sleep.enabled", n); });
    optional_field(s, "motion_m", e.sleep.motion_m,
                   [&](const YAML::Node& n) { return to_double(path, "sleep.motion_m", n); });
    optional_field(s, "time_s", e.sleep.time_s, [&](const YAML::Node& n) { return to_double(path, "sleep.time_s", n); });
  }
  if (const YAML::Node b = root["band"]) {
    check_keys(path, "band", b, {"draws", "repeats", "planners", "friction", "mass", "noise", "camera_m", "camera_deg"});
    optional_field(b, "draws", e.band.draws, [&](const YAML::Node& n) { return to_int(path, "band.draws", n); });
    optional_field(b, "repeats", e.band.repeats, [&](const YAML::Node& n) { return to_int(path, "band.repeats", n); });
    if (const YAML::Node n = b["planners"]) {
      if (!n.IsSequence()) fail(path, "band.planners", n, "expected a list of planner names");
      for (std::size_t i = 0; i < n.size(); ++i) {
        const std::string name = to_string_value(path, "band.planners", n[i]);
        const auto method = method_from_string(name);
        if (!method) fail(path, "band.planners", n[i], "unknown planner '" + name + "' (" + method_names() + ")");
        e.band.planners.push_back(*method);
      }
    }
    auto d = [&](const char* key, double& v) {
      optional_field(b, key, v, [&](const YAML::Node& n) { return to_double(path, std::string("band.") + key, n); });
    };
    d("friction", e.band.cell.friction);
    d("mass", e.band.cell.mass);
    d("noise", e.band.cell.noise);
    d("camera_m", e.band.cell.camera_m);
    d("camera_deg", e.band.cell.camera_deg);
  }
  if (const YAML::Node p = root["plan"]) {
    YAML::Emitter out;
    out << p;
    // The planner configuration reader names keys relative to `plan`.
    e.plan = io::parse_plan_config(out.c_str(), path + " (plan)").config;
  }
  try {
    e.validate();
  } catch (const std::invalid_argument& x) {
    throw io::InputError(path, x.what());
  }
  return e;
}

YAML::Node load_yaml_file(const std::string& path) {
  if (!fs::is_regular_file(path)) throw io::InputError(path, "no such experiment file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw io::InputError(path, io::detail::yaml_error_text(e));
  }
}

}  // namespace

Experiment read_experiment(const std::string& path) {
  return parse_experiment(load_yaml_file(path), path, fs::path(path).stem().string(), false);
}

Experiment experiment_from_json(const nlohmann::json& j, const std::string& where) {
  YAML::Node root;
  try {
    root = YAML::Load(j.dump());  // JSON is YAML
  } catch (const YAML::Exception& e) {
    throw io::InputError(where, io::detail::yaml_error_text(e));
  }
  return parse_experiment(root, where, std::nullopt, true);
}

GridAxis parse_grid_axis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument("--grid '" + text + "': expected KEY=VALUE[,VALUE...]");
  GridAxis axis;
  axis.key = text.substr(0, eq);
  if (!std::regex_match(axis.key, std::regex("[a-z_]+(\\.[a-z_]+)*")))
    throw std::invalid_argument("--grid '" + text + "': the key must be dotted names like plan.gdi.score");
  int depth = 0;
  std::string value;
  for (const char c : text.substr(eq + 1)) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      axis.values.push_back(value);
      value.clear();
    } else {
      value += c;
    }
  }
  axis.values.push_back(value);
  std::set<std::string> seen;
  for (const auto& v : axis.values) {
    if (v.empty()) throw std::invalid_argument("--grid '" + text + "': an empty value");
    if (!seen.insert(v).second) throw std::invalid_argument("--grid '" + text + "': '" + v + "' twice");
  }
  return axis;
}

namespace {

// The name part of a grid point: lower case, [a-z0-9_].
std::string name_part(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out += (std::isalnum(static_cast<unsigned char>(l)) ? l : '_');
  }
  return out;
}

}  // namespace

std::vector<Experiment> expand_grid(const std::string& path, const std::vector<GridAxis>& axes) {
  const YAML::Node file = load_yaml_file(path);
  const std::string stem = fs::path(path).stem().string();
  if (axes.empty()) return {parse_experiment(file, path, stem, false)};
  std::set<std::string> keys;
  for (const auto& axis : axes)
    if (!keys.insert(axis.key).second) throw io::InputError(path, "--grid: the key '" + axis.key + "' twice");
  std::vector<Experiment> out;
  std::set<std::string> names;
  std::vector<std::size_t> index(axes.size(), 0);
  while (true) {
    YAML::Node root = YAML::Clone(file);
    if (!root.IsMap()) fail(path, "", root, "expected a mapping, got " + io::detail::describe_node(root));
    std::string name = stem, point;
    std::vector<std::pair<std::string, std::string>> grid;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const std::string& value = axes[a].values[index[a]];
      // Walk the dotted key, making the mappings it needs.
      std::vector<std::string> parts;
      std::stringstream ss(axes[a].key);
      for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
      std::vector<YAML::Node> chain{root};
      for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
        YAML::Node next = chain.back()[parts[i]];
        if (!next.IsDefined() || next.IsNull()) next = YAML::Node(YAML::NodeType::Map);
        if (!next.IsMap())
          fail(path, axes[a].key, next, "--grid: '" + parts[i] + "' is not a mapping in the file");
        chain.back()[parts[i]] = next;
        chain.push_back(next);
      }
      YAML::Node v;
      try {
        v = YAML::Load(value);
      } catch (const YAML::Exception& e) {
        throw io::InputError(path, "--grid " + axes[a].key + "=" + value + ": " + io::detail::yaml_error_text(e));
      }
      chain.back()[parts.back()] = v;
      grid.emplace_back(axes[a].key, value);
      name += "__" + name_part(axes[a].key) + "_" + name_part(value);
      point += (point.empty() ? "" : ", ") + axes[a].key + "=" + value;
    }
    if (root["name"]) root["name"] = name;
    Experiment e = parse_experiment(root, path + " (grid point " + point + ")", name, false);
    e.source = path;
    e.grid = grid;
    e.table = "extra";
    e.title += " [" + point + "]";
    e.label += " [" + point + "]";
    if (!names.insert(e.name).second)
      throw io::InputError(path, "--grid: two points are both named " + e.name + " (values that differ only in punctuation)");
    out.push_back(e);
    // The next point: the last axis fastest.
    std::size_t a = axes.size();
    while (a > 0) {
      --a;
      if (++index[a] < axes[a].values.size()) break;
      index[a] = 0;
      if (a == 0) return out;
    }
  }
}

std::vector<std::string> experiment_names() {
  std::vector<std::string> names;
  const fs::path dir = fs::path(sim::data_dir()) / "scenes" / "experiments";
  if (!fs::is_directory(dir)) return names;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string experiment_path(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || fs::path(name_or_path).extension() == ".yaml") return name_or_path;
  return (fs::path(sim::data_dir()) / "scenes" / "experiments" / (name_or_path + ".yaml")).string();
}

Experiment quick(Experiment e, int objects) {
  e.repeats = 1;
  e.scene.objects = std::min(e.scene.objects, objects);
  e.limits.max_attempts = e.limits.max_attempts > 0 ? std::min(e.limits.max_attempts, 12) : 0;
  e.band.draws = std::min(e.band.draws, 2);  // the band's machinery, not its figures
  e.band.repeats = std::min(e.band.repeats, 1);
  return e;
}

std::uint64_t scene_seed(const Experiment& e, int repeat) {
  return detail::derive_seed(e.seed, static_cast<std::uint64_t>(repeat));
}

RunConfig run_config(const Experiment& e, const trial::Method& method, std::uint64_t seed) {
  RunConfig rc;
  rc.plan = method.configure(e.plan);
  rc.method = method.name;
  rc.k = e.k;
  rc.attempt = method.configure(e.attempt);
  rc.limits = e.limits;
  if (method.protocol) rc.limits.protocol = *method.protocol;
  // The paper ranks every cluster; the failure cap offered the top 5.
  if (rc.limits.protocol == trial::Protocol::kPaper) rc.plan.top_n = 100;
  if (method.top_n) rc.plan.top_n = *method.top_n;
  rc.memory = method.memory;
  // The planner's own stream: the same for a planner whatever others run.
  rc.seed = detail::derive_seed(seed, method.stream());
  return rc;
}

std::vector<RunJob> make_jobs(const std::vector<Experiment>& experiments) {
  std::vector<RunJob> jobs;
  for (const Experiment& experiment : experiments) {
    const auto shared = std::make_shared<const Experiment>(experiment);
    const Experiment& e = *shared;
    // The band on the first scenes (never more than the experiment runs:
    // --repeats may lower them), right after each scene's own runs, so that
    // a scene is made once and freed when its last run ends.
    const int band_repeats = std::min(e.band.repeats > 0 ? e.band.repeats : e.repeats, e.repeats);
    for (int r = 0; r < e.repeats; ++r) {
      const std::uint64_t seed = scene_seed(e, r);
      const auto add = [&](const Method& m, int draw) {
        RunJob job;
        job.experiment = shared;
        job.planner = m;
        job.repeat = r;
        job.scene_seed = seed;
        job.run_seed = run_config(e, m, seed).seed;
        job.cell_draw = draw;
        jobs.push_back(job);
      };
      for (const Method& m : e.planners) add(m, 0);
      for (int draw = 1; r < band_repeats && draw <= e.band.draws; ++draw)
        for (const Method& m : e.band.planners) add(m, draw);
    }
  }
  return jobs;
}

int expected_attempts(const std::vector<RunJob>& jobs) {
  int n = 0;
  for (const RunJob& j : jobs) n += j.experiment->scene.objects + 1;
  return n;
}

std::vector<RunRecord> run_jobs(const std::vector<RunJob>& jobs, const objects::Catalog& catalog,
                                const RunnerOptions& options) {
  std::vector<RunRecord> records(jobs.size());
  const int threads = std::max(1, std::min<int>(options.threads > 0 ? options.threads
                                                                     : static_cast<int>(std::thread::hardware_concurrency()),
                                                static_cast<int>(jobs.size())));
  // One simulation per thread: OpenCV's own pool would only oversubscribe the
  // cores (the noise model's bytes do not depend on it).
  const int cv_threads = cv::getNumThreads();
  if (threads > 1) cv::setNumThreads(1);
  // A repeat's scene is made once for all its methods: the first of its
  // jobs to start makes it (with no sleep), the others wait for it; each
  // copies it into a cell of its own (sim::copy_scene); the last frees it.
  struct Scene {
    std::shared_future<std::shared_ptr<const sim::TrialCell>> made;
    int users = 0;
  };
  std::mutex scenes_mutex;
  std::map<std::pair<const Experiment*, std::uint64_t>, Scene> scenes;
  for (const RunJob& job : jobs) ++scenes[{job.experiment.get(), job.scene_seed}].users;
  const auto make_cell = [&](const RunJob& job, const sim::TrialCellConfig& config) {
    const Experiment& e = *job.experiment;
    const std::pair<const Experiment*, std::uint64_t> key{&e, job.scene_seed};
    std::shared_future<std::shared_ptr<const sim::TrialCell>> made;
    std::promise<std::shared_ptr<const sim::TrialCell>> mine;
    bool maker = false;
    {
      std::lock_guard<std::mutex> lock(scenes_mutex);
      Scene& scene = scenes[key];
      if (!scene.made.valid()) {
        scene.made = mine.get_future().share();
        maker = true;
      }
      made = scene.made;
    }
    if (maker) {
      try {
        sim::TrialCellConfig awake = config;
        awake.sleep.enabled = false;
        mine.set_value(sim::generate_scene(e.scene, catalog, job.scene_seed, awake));
      } catch (...) {
        mine.set_exception(std::current_exception());
      }
    }
    const auto release = [&] {
      std::lock_guard<std::mutex> lock(scenes_mutex);
      if (--scenes[key].users == 0) scenes.erase(key);
    };
    try {
      std::unique_ptr<sim::TrialCell> cell = sim::copy_scene(*made.get(), config);
      release();
      return cell;
    } catch (...) {
      release();
      throw;
    }
  };
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;  // the first on_record exception
  auto work = [&]() {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      const RunJob& job = jobs[i];
      const Experiment& e = *job.experiment;
      RunRecord& run = records[i];
      const auto t0 = std::chrono::steady_clock::now();
      try {
        sim::TrialCellConfig cell_config;
        cell_config.sleep = e.sleep;
        if (job.planner.noise_free) cell_config.noise.model = synth::NoiseModel::kNone;
        std::unique_ptr<sim::TrialCell> cell = make_cell(job, cell_config);
        if (job.cell_draw > 0) {
          sim::CellUncertainty u = e.band.cell;
          u.draw = job.cell_draw;
          cell->vary(u.variation());
        }
        const trial::SceneLayout layout = sim::measure_separation(*cell);
        if (options.on_cell) options.on_cell(job, *cell);
        const RunConfig rc = run_config(e, job.planner, job.scene_seed);
        trial::Cell c = cell->cell();
        // The methods that read the true scene plan with the simulation's own
        // planners; the others with the core's plan() on the depth frame.
        // The oracle checks the fingers where this attempt will put them.
        sim::OracleConfig oc;
        oc.open_fully = rc.attempt.open_fully;
        oc.opening_margin_m = rc.attempt.opening_margin_m;
        oc.floor_clearance_m = rc.attempt.floor_clearance_m;
        oc.min_finger_depth_m = rc.attempt.min_finger_depth_m;
        oc.wall_clearance_m = rc.attempt.wall_clearance_m;
        oc.tip_below_tcp_m = rc.attempt.tip_below_tcp_m;
        oc.grip_force_n = rc.attempt.grip_force_n;
        oc.pads_at_centre_of_mass = job.planner.pads_at_centre_of_mass();
        std::unique_ptr<trial::GraspPlanner> truth, pads;
        if (job.planner.oracle) {
          truth = std::make_unique<sim::OraclePlanner>(*cell, oc);
        } else if (job.planner.true_segmentation) {
          truth = std::make_unique<sim::TrueSegmentationPlanner>(*cell);
        }
        c.planner = truth.get();
        // Another planner's grasps with the oracle's pad height (a cross row).
        if (!job.planner.oracle && job.planner.pads_at_centre_of_mass()) {
          pads = std::make_unique<sim::CentreOfMassPads>(*cell, oc, truth.get());
          c.planner = pads.get();
        }
        const int expected = e.scene.objects + 1;
        auto on_attempt = [&](const AttemptRecord& a) {
          if (!options.progress) return;
          if (a.attempt > expected) options.progress->add_total(1);  // more attempts than expected
          options.progress->advance(1, e.name + " " + job.planner.name + " #" + std::to_string(job.repeat + 1) +
                                           ": " + to_string(a.outcome));
        };
        // The first plan: where its sampled poses went (the five stages' methods
        // in the nominal cell), and the stage pictures of repeat 0.
        const bool census = job.cell_draw == 0 && uses_stages(job.planner.planner) && !job.planner.oracle &&
                            !job.planner.true_segmentation;
        const bool pictures = options.on_first_plan && job.repeat == 0 && job.cell_draw == 0;
        std::vector<trial::ObjectSamples> samples;
        std::function<void(const DepthFrame&, const PlanResult&)> first;
        if (census || pictures)
          first = [&](const DepthFrame& f, const PlanResult& p) {
            if (census) samples = sim::sample_census(*cell, f, p);
            if (pictures) options.on_first_plan(job, f, p);
          };
        run = run_clear(c, rc, on_attempt, first);
        run.layout = layout;
        run.first_samples = std::move(samples);
      } catch (const std::exception& x) {
        run = RunRecord{};
        run.end = RunEnd::kError;
        run.error = x.what();
        run.limits = e.limits;
        run.objects = e.scene.objects;
      }
      run.experiment = e.name;
      run.planner = job.planner.name;
      run.repeat = job.repeat;
      run.scene_seed = job.scene_seed;
      run.cell_draw = job.cell_draw;
      run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (options.progress && static_cast<int>(run.attempts.size()) < e.scene.objects + 1)
        options.progress->add_total(static_cast<int>(run.attempts.size()) - (e.scene.objects + 1));
      if (options.on_record) {
        try {
          options.on_record(job, run);
        } catch (...) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          if (!failure) failure = std::current_exception();
          next = jobs.size();  // no new runs
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (threads > 1) cv::setNumThreads(cv_threads);
  if (failure) std::rethrow_exception(failure);
  return records;
}

}  // namespace binpick::bench
