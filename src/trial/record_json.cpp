#include "binpick/trial/record_json.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace binpick::trial {
namespace {

using nlohmann::json;

json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

[[noreturn]] void bad(const std::string& key, const std::string& what) {
  throw std::invalid_argument(key + ": " + what);
}

const json& field(const json& j, const std::string& key) {
  if (!j.is_object()) bad(key, "the record is not a JSON object");
  const auto it = j.find(key);
  if (it == j.end()) bad(key, "missing");
  return *it;
}

double get_double(const json& j, const std::string& key) {
  const json& v = field(j, key);
  if (v.is_number()) return v.get<double>();
  if (v == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (v == "inf") return std::numeric_limits<double>::infinity();
  if (v == "-inf") return -std::numeric_limits<double>::infinity();
  bad(key, "expected a number, got " + v.dump());
}

long long get_int(const json& j, const std::string& key) {
  const json& v = field(j, key);
  if (!v.is_number_integer()) bad(key, "expected an integer, got " + v.dump());
  return v.get<long long>();
}

std::uint64_t get_u64(const json& j, const std::string& key) {
  const json& v = field(j, key);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
    bad(key, "expected a non-negative integer, got " + v.dump());
  return v.get<std::uint64_t>();
}

bool get_bool(const json& j, const std::string& key) {
  const json& v = field(j, key);
  if (!v.is_boolean()) bad(key, "expected true or false, got " + v.dump());
  return v.get<bool>();
}

std::string get_string(const json& j, const std::string& key) {
  const json& v = field(j, key);
  if (!v.is_string()) bad(key, "expected a string, got " + v.dump());
  return v.get<std::string>();
}

RunEnd run_end_from_string(const std::string& name) {
  for (RunEnd e : {RunEnd::kCleared, RunEnd::kAttemptCap, RunEnd::kFailureCap, RunEnd::kNoExecutableGrasp,
                   RunEnd::kError})
    if (name == to_string(e)) return e;
  bad("end", "unknown run end '" + name + "'");
}

json attempt_json(const AttemptRecord& a) {
  return {{"attempt", a.attempt},
          {"seed", a.seed},
          {"planner", a.planner},
          {"outcome", to_string(a.outcome)},
          {"reason", a.reason},
          {"object", a.object},
          {"target", a.target},
          {"rank", a.rank},
          {"push", a.push},
          {"score", number(a.score)},
          {"grasp_position_m",
           json::array({number(a.grasp_position_m.x()), number(a.grasp_position_m.y()),
                        number(a.grasp_position_m.z())})},
          {"grasp_yaw_rad", number(a.grasp_yaw_rad)},
          {"opening_m", number(a.opening_m)},
          {"knocked_out", a.knocked_out},
          {"remaining", a.remaining},
          {"moved_m", number(a.moved_m)},
          {"plan_ms", number(a.plan_ms)},
          {"render_ms", number(a.render_ms)},
          {"attempt_ms", number(a.attempt_ms)},
          {"sim_time_s", number(a.sim_time_s)},
          {"executed", a.executed}};
}

AttemptRecord attempt_from_json(const json& j) {
  AttemptRecord a;
  a.attempt = static_cast<int>(get_int(j, "attempt"));
  a.seed = get_u64(j, "seed");
  a.planner = get_string(j, "planner");
  const std::string outcome = get_string(j, "outcome");
  const auto o = outcome_from_string(outcome);
  if (!o) bad("outcome", "unknown outcome '" + outcome + "'");
  a.outcome = *o;
  a.reason = get_string(j, "reason");
  a.object = get_string(j, "object");
  a.target = get_string(j, "target");
  a.rank = static_cast<int>(get_int(j, "rank"));
  a.push = get_bool(j, "push");
  a.score = get_double(j, "score");
  const json& p = field(j, "grasp_position_m");
  if (!p.is_array() || p.size() != 3) bad("grasp_position_m", "expected [x, y, z]");
  const json xyz = {{"grasp_position_m[0]", p[0]}, {"grasp_position_m[1]", p[1]}, {"grasp_position_m[2]", p[2]}};
  a.grasp_position_m = {get_double(xyz, "grasp_position_m[0]"), get_double(xyz, "grasp_position_m[1]"),
                        get_double(xyz, "grasp_position_m[2]")};
  a.grasp_yaw_rad = get_double(j, "grasp_yaw_rad");
  a.opening_m = get_double(j, "opening_m");
  a.knocked_out = static_cast<int>(get_int(j, "knocked_out"));
  a.remaining = static_cast<int>(get_int(j, "remaining"));
  a.moved_m = get_double(j, "moved_m");
  a.plan_ms = get_double(j, "plan_ms");
  a.render_ms = get_double(j, "render_ms");
  a.attempt_ms = get_double(j, "attempt_ms");
  a.sim_time_s = get_double(j, "sim_time_s");
  a.executed = get_bool(j, "executed");
  return a;
}

}  // namespace

json run_record_json(const RunRecord& run) {
  json attempts = json::array();
  for (const AttemptRecord& a : run.attempts) attempts.push_back(attempt_json(a));
  json samples = json::array();
  for (const ObjectSamples& o : run.first_samples)
    samples.push_back({{"object", o.object},
                       {"top_m", number(o.top_m)},
                       {"pixels", o.pixels},
                       {"sampled", o.sampled},
                       {"kept", o.kept},
                       {"centre_invalid", o.centre_invalid},
                       {"below_margin", o.below_margin},
                       {"end_invalid", o.end_invalid},
                       {"ends_differ", o.ends_differ},
                       {"grasps", o.grasps}});
  return {{"experiment", run.experiment},
          {"planner", run.planner},
          {"repeat", run.repeat},
          {"scene_seed", run.scene_seed},
          {"cell_draw", run.cell_draw},
          {"objects", run.objects},
          {"limits",
           {{"protocol", to_string(run.limits.protocol)},
            {"max_attempts", run.limits.max_attempts},
            {"max_consecutive_failures", run.limits.max_consecutive_failures},
            {"count_unexecuted", run.limits.count_unexecuted}}},
          {"end", to_string(run.end)},
          {"error", run.error},
          {"object_names", run.object_names},
          {"layout",
           {{"min_gap_m", number(run.layout.min_gap_m)},
            {"median_gap_m", number(run.layout.median_gap_m)},
            {"min_wall_m", number(run.layout.min_wall_m)}}},
          {"wall_s", number(run.wall_s)},
          {"first_samples", samples},
          {"attempts", attempts}};
}

RunRecord run_record_from_json(const json& j) {
  RunRecord run;
  run.experiment = get_string(j, "experiment");
  run.planner = get_string(j, "planner");
  run.repeat = static_cast<int>(get_int(j, "repeat"));
  run.scene_seed = get_u64(j, "scene_seed");
  if (j.contains("cell_draw")) {  // records from before the band: 0
    const long long draw = get_int(j, "cell_draw");
    if (draw < 0 || draw > 1000000) bad("cell_draw", "expected a draw in [0, 1000000], got " + std::to_string(draw));
    run.cell_draw = static_cast<int>(draw);
  }
  run.objects = static_cast<int>(get_int(j, "objects"));
  const json& l = field(j, "limits");
  // Records from before the protocols were named ran the failure cap.
  run.limits.protocol = Protocol::kFailureCap;
  if (l.contains("protocol")) {
    const std::string name = get_string(l, "protocol");
    const std::optional<Protocol> p = protocol_from_string(name);
    if (!p) bad("limits.protocol", "expected paper or failure_cap, got '" + name + "'");
    run.limits.protocol = *p;
  }
  run.limits.max_attempts = static_cast<int>(get_int(l, "max_attempts"));
  run.limits.max_consecutive_failures = static_cast<int>(get_int(l, "max_consecutive_failures"));
  run.limits.count_unexecuted = get_bool(l, "count_unexecuted");
  run.end = run_end_from_string(get_string(j, "end"));
  run.error = get_string(j, "error");
  const json& names = field(j, "object_names");
  if (!names.is_array()) bad("object_names", "expected a list of names");
  for (const json& n : names) {
    if (!n.is_string()) bad("object_names", "expected a list of names");
    run.object_names.push_back(n.get<std::string>());
  }
  if (j.contains("layout")) {  // records from before it have none: NaN
    const json& layout = field(j, "layout");
    if (!layout.is_object()) bad("layout", "expected an object of gaps, got " + layout.dump());
    try {
      run.layout.min_gap_m = get_double(layout, "min_gap_m");
      run.layout.median_gap_m = get_double(layout, "median_gap_m");
      run.layout.min_wall_m = get_double(layout, "min_wall_m");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("layout.") + e.what());
    }
  }
  run.wall_s = get_double(j, "wall_s");
  if (j.contains("first_samples")) {  // records from before it have none
    const json& samples = field(j, "first_samples");
    if (!samples.is_array()) bad("first_samples", "expected a list of objects, got " + samples.dump());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const json& o = samples[i];
      try {
        ObjectSamples s;
        s.object = get_string(o, "object");
        s.top_m = get_double(o, "top_m");
        s.pixels = static_cast<int>(get_int(o, "pixels"));
        s.sampled = static_cast<int>(get_int(o, "sampled"));
        s.kept = static_cast<int>(get_int(o, "kept"));
        s.centre_invalid = static_cast<int>(get_int(o, "centre_invalid"));
        s.below_margin = static_cast<int>(get_int(o, "below_margin"));
        s.end_invalid = static_cast<int>(get_int(o, "end_invalid"));
        s.ends_differ = static_cast<int>(get_int(o, "ends_differ"));
        s.grasps = static_cast<int>(get_int(o, "grasps"));
        run.first_samples.push_back(s);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("first_samples[" + std::to_string(i) + "]." + e.what());
      }
    }
  }
  const json& attempts = field(j, "attempts");
  if (!attempts.is_array()) bad("attempts", "expected a list of attempts");
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    try {
      run.attempts.push_back(attempt_from_json(attempts[i]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("attempts[" + std::to_string(i) + "]." + e.what());
    }
  }
  return run;
}

}  // namespace binpick::trial
