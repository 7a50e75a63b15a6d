#include "binpick/bench/sweep.hpp"

#include "binpick/bench/grade.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "binpick/bench/charts.hpp"
#include "binpick/io/error.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/plot/chart.hpp"
#include "binpick/sim/trial_cell.hpp"
#include "binpick/trial/record_json.hpp"
#include "binpick/trial/report.hpp"

namespace binpick::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kFormat = 1;  // DIR/sweep.json's layout
constexpr const char* kTempSuffix = ".tmp-binpick";  // io::OutputSet's temporary names

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::InputError(path.string(), "cannot read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json parse_json(const fs::path& path) {
  try {
    return json::parse(slurp(path));
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999 (found by fuzz_sweep_files)
    throw io::InputError(path.string(), std::string("not JSON: ") + e.what());
  }
}

std::string get_string(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_string()) throw io::InputError(where, "'" + key + "': expected a string");
  return j[key].get<std::string>();
}

std::vector<Experiment> experiments_from(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_array()) throw io::InputError(where, "'" + key + "': expected a list");
  std::vector<Experiment> out;
  for (std::size_t i = 0; i < j[key].size(); ++i)
    out.push_back(experiment_from_json(j[key][i], where + " (" + key + "[" + std::to_string(i) + "])"));
  return out;
}

fs::path runs_dir(const std::string& dir) { return fs::path(dir) / "runs"; }

void make_directory(const fs::path& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec || !fs::is_directory(path)) throw io::InputError(path.string(), "cannot create directory: " + ec.message());
}

}  // namespace

std::vector<RunJob> Sweep::jobs() const {
  std::vector<Experiment> all = experiments;
  all.insert(all.end(), isolation.begin(), isolation.end());
  return make_jobs(all);
}

json Sweep::to_json() const {
  json e = json::array(), i = json::array();
  for (const auto& x : experiments) e.push_back(x.to_json());
  for (const auto& x : isolation) i.push_back(x.to_json());
  return {{"binpick_sweep", kFormat}, {"version", version},  {"git_commit", git_commit}, {"command", command},
          {"catalog", catalog},       {"try_object", try_object}, {"runs", jobs().size()}, {"experiments", e},
          {"isolation", i},           {"pool", pool}};
}

json Sweep::configuration() const {
  json c = to_json();
  for (const char* key : {"binpick_sweep", "version", "git_commit", "command", "runs"}) c.erase(key);
  // Where each experiment file was read is provenance too: the same plan
  // from another checkout is the same configuration.
  for (const char* list : {"experiments", "isolation"})
    for (auto& e : c[list]) e.erase("source");
  return c;
}

Sweep sweep_from_json(const json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("binpick_sweep"))
    throw io::InputError(where, "not a binpick sweep (no 'binpick_sweep' key)");
  if (j["binpick_sweep"] != kFormat)
    throw io::InputError(where, "sweep format " + j["binpick_sweep"].dump() + "; this binpick reads format " +
                                    std::to_string(kFormat));
  Sweep s;
  s.version = get_string(j, "version", where);
  s.git_commit = get_string(j, "git_commit", where);
  s.command = get_string(j, "command", where);
  s.catalog = get_string(j, "catalog", where);
  s.try_object = get_string(j, "try_object", where);
  s.experiments = experiments_from(j, "experiments", where);
  s.isolation = experiments_from(j, "isolation", where);
  if (!j.contains("pool") || !j["pool"].is_array()) throw io::InputError(where, "'pool': expected a list");
  for (const auto& p : j["pool"]) {
    if (!p.is_string()) throw io::InputError(where, "'pool': expected a list of names");
    s.pool.push_back(p.get<std::string>());
  }
  return s;
}

std::string run_id(const std::string& experiment, const std::string& planner, int repeat, int cell_draw) {
  char r[32];
  if (cell_draw > 0) std::snprintf(r, sizeof r, "r%04d__d%04d", repeat, cell_draw);
  else std::snprintf(r, sizeof r, "r%04d", repeat);
  return experiment + "__" + planner + "__" + r;
}

std::string run_id(const RunJob& job) {
  return run_id(job.experiment->name, job.planner.name, job.repeat, job.cell_draw);
}

std::string run_id(const trial::RunRecord& run) { return run_id(run.experiment, run.planner, run.repeat, run.cell_draw); }

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0, rest = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || (in >> rest) || s.count < 1 || s.count > 10000 ||
      s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard '" + text + "': expected I/N with 0 <= I < N <= 10000");
  return s;
}

std::vector<std::size_t> shard_jobs(const std::vector<RunJob>& jobs, const Shard& shard) {
  // FNV-1a, 64 bits: the same order on every machine and compiler.
  const auto hash = [](const std::string& text) {
    std::uint64_t h = 14695981039346656037ull;
    for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return h;
  };
  // Whole scenes (an experiment's repeat, every method of it: the runner
  // makes a scene once for them all), dealt round-robin in hashed order.
  std::map<std::string, std::vector<std::size_t>> scenes;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    scenes[run_id(jobs[i].experiment->name, "", jobs[i].repeat)].push_back(i);
  std::vector<std::pair<std::uint64_t, const std::vector<std::size_t>*>> order;
  for (const auto& [id, members] : scenes) order.emplace_back(hash(id), &members);
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < order.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(shard.count)) == shard.index)
      mine.insert(mine.end(), order[k].second->begin(), order[k].second->end());
  std::sort(mine.begin(), mine.end());
  return mine;
}

void start_sweep(const std::string& dir, const Sweep& sweep) {
  if (dir.empty()) throw io::InputError("(output directory)", "path is empty");
  if (fs::exists(dir) && !fs::is_directory(dir)) throw io::InputError(dir, "exists and is not a directory");
  // The plan must read back as itself, or a resumed sweep would run another.
  const json plan = sweep.to_json();
  if (sweep_from_json(plan, dir).to_json() != plan)
    throw std::logic_error("a sweep's plan does not read back as itself: a field is missing from to_json()");
  std::error_code ec;
  if (fs::is_directory(runs_dir(dir))) {
    for (const auto& entry : fs::directory_iterator(runs_dir(dir))) fs::remove(entry.path(), ec);
  }
  io::OutputSet out;
  out.add("sweep.json", plan.dump(1) + "\n");
  out.commit(dir);
  make_directory(runs_dir(dir));
  make_directory(fs::path(dir) / "pictures");
}

Sweep open_sweep(const std::string& dir) {
  const fs::path file = fs::path(dir) / "sweep.json";
  if (!fs::is_regular_file(file))
    throw io::InputError(file.string(), "no such file: not a sweep's folder (binpick sweep, reproduce and trial "
                                        "write one)");
  return sweep_from_json(parse_json(file), file.string());
}

Sweep resume_sweep(const std::string& dir) {
  Sweep s = open_sweep(dir);
  make_directory(runs_dir(dir));
  make_directory(fs::path(dir) / "pictures");
  return s;
}

std::map<std::string, trial::RunRecord> finished_runs(const std::string& dir) {
  std::map<std::string, trial::RunRecord> out;
  if (!fs::is_directory(runs_dir(dir))) return out;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(runs_dir(dir))) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const std::string name = file.filename().string();
    if (name.size() > std::string(kTempSuffix).size() &&
        name.compare(name.size() - std::string(kTempSuffix).size(), std::string::npos, kTempSuffix) == 0) {
      std::error_code ec;
      fs::remove(file, ec);  // a write that a kill interrupted: that run runs again
      continue;
    }
    if (file.extension() != ".json") continue;
    trial::RunRecord run;
    try {
      run = trial::run_record_from_json(parse_json(file));
    } catch (const std::invalid_argument& e) {
      throw io::InputError(file.string(), std::string("not a run record: ") + e.what());
    }
    const std::string id = run_id(run);
    if (id != file.stem().string()) throw io::InputError(file.string(), "holds the run " + id);
    out.emplace(id, std::move(run));
  }
  return out;
}

void write_run(const std::string& dir, const trial::RunRecord& run) {
  io::OutputSet out;
  out.add("runs/" + run_id(run) + ".json",
          trial::run_record_json(run).dump() + "\n");
  out.commit(dir);
}

Collected collect_runs(const Sweep& sweep, const std::vector<std::string>& dirs, bool mixed) {
  Collected c;
  c.plan = sweep;
  // Each distinct plan (configuration and binary) once, with the folders
  // that hold it: more than one only with `mixed`.
  std::vector<std::pair<json, std::vector<std::string>>> plans;
  std::map<std::string, std::pair<trial::RunRecord, std::string>> found;  // id -> record, its folder
  for (const std::string& dir : dirs) {
    const Sweep other = open_sweep(dir);
    // The same configuration from the same binary merges (the command and
    // the experiment files' folder may differ: shards started on other
    // machines); anything else only with `mixed`.
    const std::string a = trial::configuration_id(sweep.configuration()),
                      b = trial::configuration_id(other.configuration());
    if ((a != b || other.version != sweep.version || other.git_commit != sweep.git_commit) && !mixed) {
      throw io::InputError((fs::path(dir) / "sweep.json").string(),
                           "another sweep than " + (fs::path(dirs.front()) / "sweep.json").string() + " (" +
                               (a != b ? "configuration " + b + ", not " + a
                                       : "the same configuration from binpick " + other.version + " commit " +
                                             other.git_commit + ", not " + sweep.version + " commit " +
                                             sweep.git_commit) +
                               "): shards merge only with the shards of the same plan; binpick report --mixed "
                               "merges them anyway, naming every configuration");
    }
    const json key = {{"configuration", other.configuration()}, {"version", other.version},
                      {"git_commit", other.git_commit}};
    auto same = std::find_if(plans.begin(), plans.end(), [&](const auto& p) { return p.first == key; });
    if (same == plans.end()) {
      plans.push_back({key, {dir}});
      const auto has = [](const std::vector<Experiment>& list, const std::string& name) {
        return std::any_of(list.begin(), list.end(), [&](const Experiment& e) { return e.name == name; });
      };
      for (const auto& e : other.experiments)
        if (!has(c.plan.experiments, e.name)) c.plan.experiments.push_back(e);
      for (const auto& e : other.isolation)
        if (!has(c.plan.isolation, e.name)) c.plan.isolation.push_back(e);
      for (const auto& p : other.pool)
        if (std::find(c.plan.pool.begin(), c.plan.pool.end(), p) == c.plan.pool.end()) c.plan.pool.push_back(p);
    } else {
      same->second.push_back(dir);
    }
    for (auto& [id, run] : finished_runs(dir)) {
      const auto it = found.find(id);
      if (it == found.end()) {
        found.emplace(id, std::make_pair(std::move(run), dir));
      } else if (trial::attempts_fingerprint({it->second.first}) != trial::attempts_fingerprint({run}) ||
                 it->second.first.end != run.end) {
        throw io::InputError((runs_dir(dir) / (id + ".json")).string(),
                             "differs from " + (runs_dir(it->second.second) / (id + ".json")).string() +
                                 ": the same run with other results (another binary?)");
      }
    }
  }
  if (plans.size() <= 1) {
    c.configuration = c.plan.configuration();
  } else {
    json merged = json::array();
    for (const auto& [key, folders] : plans)
      merged.push_back({{"folders", folders},
                        {"version", key["version"]},
                        {"git_commit", key["git_commit"]},
                        {"configuration_id", trial::configuration_id(key["configuration"])},
                        {"configuration", key["configuration"]}});
    c.configuration = {{"merged", merged}};
  }
  for (const RunJob& job : c.plan.jobs()) {
    const std::string id = run_id(job);
    const auto it = found.find(id);
    if (it == found.end()) {
      c.missing.push_back(id);
    } else {
      c.runs.push_back(it->second.first);
    }
  }
  return c;
}

io::OutputSet report_files(const Sweep& sweep, const std::vector<trial::RunRecord>& runs, const json& configuration) {
  std::set<std::string> isolation_names;
  for (const auto& e : sweep.isolation) isolation_names.insert(e.name);
  std::vector<trial::RunRecord> table_runs, alone;
  for (const auto& r : runs) (isolation_names.count(r.experiment) ? alone : table_runs).push_back(r);

  trial::ReportProvenance prov;
  prov.version = sweep.version;
  prov.git_commit = sweep.git_commit;
  prov.command = sweep.command;
  prov.configuration = configuration.is_null() ? sweep.configuration() : configuration;

  io::OutputSet out;
  std::vector<trial::ExperimentSummaryInput> summaries;
  std::vector<trial::IsolationInput> inputs;
  if (!sweep.experiments.empty()) {
    for (const auto& e : sweep.experiments) {
      trial::ExperimentSummaryInput s;
      s.name = e.name;
      s.table = e.table;
      s.label = e.label;
      s.arrangement = sim::to_string(e.scene.arrangement);
      s.paper = e.paper;
      if (e.band.on()) s.band = e.band.text();
      for (const auto& r : table_runs)
        if (r.experiment == e.name) (r.cell_draw > 0 ? s.band_runs : s.runs).push_back(r);
      summaries.push_back(std::move(s));
    }
    out.add("attempts.csv", trial::attempts_csv(prov, table_runs));
    out.add("attempts.jsonl", trial::attempts_jsonl(prov, table_runs));
    out.add("runs.csv", trial::runs_csv(prov, table_runs));
    out.add("samples.csv", trial::samples_csv(prov, table_runs));
    out.add("tables.md", trial::tables_markdown(prov, summaries));
    out.add("gap.md", trial::gap_markdown(prov, summaries));
    out.add("sweep.md", trial::experiments_markdown(prov, summaries));
    if (is_grade(sweep.experiments)) add_grade_files(out, prov, grade_table(sweep.experiments, table_runs));
  }
  if (!sweep.isolation.empty()) {
    const std::set<std::string> pool(sweep.pool.begin(), sweep.pool.end());
    for (const auto& e : sweep.isolation) {
      trial::IsolationInput in;
      in.object = e.scene.pool.front();
      in.environment = e.scene.environment;
      in.in_pool = pool.count(in.object) > 0;
      for (const auto& r : alone)
        if (r.experiment == e.name) in.runs.push_back(r);
      inputs.push_back(std::move(in));
    }
    out.add("objects.md", trial::isolation_markdown(prov, inputs, kOracleTarget));
    out.add("objects_attempts.csv", trial::attempts_csv(prov, alone));
  }
  // The plots of the same numbers: PNG to look at, SVG to print or scale.
  for (const NamedChart& c : result_charts(summaries, inputs)) {
    out.add("plots/" + c.stem + ".png", io::encode_png(plot::render_image(c.chart, c.width_px, 620)));
    out.add("plots/" + c.stem + ".svg", plot::render_svg(c.chart));
  }
  out.add("experiments.json", trial::experiments_json(prov, "binpick"));
  return out;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += (c == '\'' ? std::string("'\\''") : std::string(1, c));
  return q + "'";
}

namespace {

std::string sbatch_head(const SlurmJob& job, const std::string& name, const std::string& log) {
  std::string s = "#!/bin/bash\n";
  s += "# Written by binpick sweep --slurm. " + std::string(name == "array" ? "One array task a shard of the sweep in "
                                                                               : "The report of the sweep in ") +
       job.dir + ".\n";
  s += "#SBATCH --job-name=binpick-" + std::string(name == "array" ? "sweep" : "report") + "\n";
  s += "#SBATCH --output=" + job.dir + "/slurm/" + log + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(name == "array" ? job.cpus_per_task : 1) + "\n";
  if (!job.partition.empty()) s += "#SBATCH --partition=" + job.partition + "\n";
  if (!job.time_limit.empty()) s += "#SBATCH --time=" + job.time_limit + "\n";
  return s;
}

}  // namespace

std::string slurm_array_script(const SlurmJob& job) {
  std::string s = sbatch_head(job, "array", "shard_%a.out");
  s += "#SBATCH --array=0-" + std::to_string(job.tasks - 1) + "\n";
  s += "set -euo pipefail\n";
  s += "exec " + shell_quote(job.binpick) + " sweep --resume " + shell_quote(job.dir) + " --shard \"${SLURM_ARRAY_TASK_ID}/" +
       std::to_string(job.tasks) + "\" --threads \"${SLURM_CPUS_PER_TASK:-1}\"\n";
  return s;
}

std::string slurm_report_script(const SlurmJob& job) {
  std::string s = sbatch_head(job, "report", "report.out");
  s += "set -euo pipefail\n";
  s += "exec " + shell_quote(job.binpick) + " report " + shell_quote(job.dir) + "\n";
  return s;
}

}  // namespace binpick::bench
