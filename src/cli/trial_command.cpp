// binpick trial / reproduce / objects try: clear-the-bin runs in the
// simulated cell, their logs, tables and pictures.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <spdlog/spdlog.h>

#include "binpick/core/visualize.hpp"
#include "binpick/io/error.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/bench/experiment.hpp"
#include "binpick/version.hpp"
#include "cli/commands.hpp"

namespace binpick::cli {
namespace {

namespace fs = std::filesystem;

struct TrialOptions {
  std::string experiment;          // trial
  std::string planner;             // trial: only this planner
  long long seed = -1;             // trial: override the experiment's seed
  int repeats = 0;                 // override
  bool quick = false;              // reproduce
  int threads = 0;
  std::string out;
  std::string video;               // trial: MP4 of the first run
  std::string catalog;             // objects try: catalogue file or folder
  std::string object;              // objects try
  int attempts_objects = 0;        // objects try: clutter size
  bool no_sleep = false;           // every object simulated all the time
  int poses = 10;                  // reproduce, objects isolation: resting poses per object and environment
};

// Records the overview camera of one cell at 15 frames per simulated second.
class VideoRecorder {
 public:
  VideoRecorder(const std::string& path, sim::TrialCell& cell) : path_(path), cell_(cell) {
    tmp_ = path + ".part.mp4";
    if (!writer_.open(tmp_, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 15.0, cv::Size(640, 480)))
      throw io::InputError(path, "cannot open an MP4 writer (OpenCV videoio without an MPEG-4 encoder?)");
    cell.set_step_hook([this] {
      if (cell_.time_s() + 1e-9 < next_) return;
      next_ += 1.0 / 15.0;
      writer_.write(cell_.render_rgb("overview"));
      ++frames_;
    });
  }
  ~VideoRecorder() {
    if (!finished_) {
      writer_.release();
      std::error_code ec;
      fs::remove(tmp_, ec);
    }
  }
  void finish() {
    writer_.release();
    fs::rename(tmp_, path_);
    finished_ = true;
  }
  int frames() const { return frames_; }

 private:
  std::string path_, tmp_;
  sim::TrialCell& cell_;
  cv::VideoWriter writer_;
  double next_ = 0.0;
  int frames_ = 0;
  bool finished_ = false;
};

std::string picture_name(const bench::RunJob& job) {
  return "pictures/" + job.experiment->name + "__" + job.planner.name + ".png";
}

// The isolation table's experiments: each object alone on the table and in
// the bin, dropped in `poses` random resting poses (one scene each, a
// clutter drop of one object near the centre), one attempt each by the oracle and both GDI
// readings.
std::vector<bench::Experiment> isolation_experiments(const std::vector<std::string>& names, int poses,
                                                     std::uint64_t seed) {
  std::vector<bench::Experiment> out;
  for (const auto& name : names) {
    for (const std::string env : {"table", "bin"}) {
      bench::Experiment e;
      e.name = "alone_" + name + "_" + env;
      e.title = name + " alone, " + env;
      e.label = "Alone(" + env + ")";
      e.scene.environment = env;
      e.scene.arrangement = sim::Arrangement::kClutter;  // a random resting pose
      e.scene.drop_spread = 0.25;  // near the centre: the object's poses, not the walls
      e.scene.objects = 1;
      e.scene.pool = {name};
      e.k.per_object = true;
      e.planners = {*trial::method_from_string("oracle"), *trial::method_from_string("gdi_max"),
                    *trial::method_from_string("gdi_share")};
      e.repeats = poses;
      e.seed = seed;
      e.limits.max_attempts = 1;
      e.plan.gripper.max_finger_depth_m = 0.04;  // as in the paper's experiments
      out.push_back(e);
    }
  }
  return out;
}

int isolation_runs(const std::vector<bench::Experiment>& isolation) {
  int n = 0;
  for (const auto& e : isolation) n += e.repeats * static_cast<int>(e.planners.size());
  return n;
}

// What the isolation runs are, for objects.md.
std::vector<trial::IsolationInput> isolation_inputs(const std::vector<bench::Experiment>& isolation,
                                                    const std::vector<trial::RunRecord>& runs,
                                                    const std::set<std::string>& pool) {
  std::vector<trial::IsolationInput> out;
  for (const auto& e : isolation) {
    trial::IsolationInput in;
    in.object = e.scene.pool.front();
    in.environment = e.scene.environment;
    in.in_pool = pool.count(in.object) > 0;
    for (const auto& r : runs)
      if (r.experiment == e.name) in.runs.push_back(r);
    out.push_back(std::move(in));
  }
  return out;
}

// The objects the experiments draw.
std::set<std::string> pool_of(const std::vector<bench::Experiment>& experiments, const objects::Catalog& catalog) {
  std::set<std::string> names;
  for (const auto& e : experiments)
    for (const auto* entry : sim::resolve_pool(e.scene, catalog)) names.insert(entry->name);
  return names;
}

constexpr double kOracleTarget = 0.97;  // issue 10: the oracle alone on every pool object

// Runs the experiments, and the isolation table's after them (`pool`: which
// of its objects the experiments draw), and writes every results file
// together.
int run_and_write(std::vector<bench::Experiment> experiments, const TrialOptions& o, const std::string& command,
                  const std::string& who, const objects::Catalog& catalog,
                  std::vector<trial::RunRecord>* records = nullptr,
                  std::vector<bench::Experiment> isolation = {}, const std::set<std::string>& pool = {}) {
  if (o.no_sleep) {
    for (auto& e : experiments) e.sleep.enabled = false;
    for (auto& e : isolation) e.sleep.enabled = false;
  }
  // Bad input is found before anything runs or is written.
  for (const auto& e : experiments)
    for (const auto& name : e.scene.pool)
      if (!catalog.find(name))
        throw io::InputError(e.source.empty() ? e.name : e.source,
                             "pool: no object '" + name + "' in the catalogue " + catalog.folder);
  std::vector<bench::Experiment> all = experiments;
  all.insert(all.end(), isolation.begin(), isolation.end());
  const std::vector<bench::RunJob> jobs = bench::make_jobs(all);
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  spdlog::info("{}: {} experiment(s), {} run(s), {} thread(s), results to {}", who, experiments.size(), jobs.size(),
               threads, o.out);
  trial::Progress progress(bench::expected_attempts(jobs), who, stderr, -1, spdlog::get_level() > spdlog::level::info);

  std::mutex mutex;
  io::OutputSet out;
  std::unique_ptr<VideoRecorder> video;
  bench::RunnerOptions ro;
  ro.threads = threads;
  ro.progress = &progress;
  ro.on_cell = [&](const bench::RunJob& job, sim::TrialCell& cell) {
    if (job.repeat != 0 || job.planner != job.experiment->planners.front()) return;
    if (job.experiment->name.rfind("alone_", 0) == 0 && !isolation.empty()) return;  // no pictures of each object
    cv::Mat3b scene = cell.render_rgb("overview");
    cv::Mat3b top = cell.render_rgb("kinect");
    cv::Mat3b both;
    cv::hconcat(scene, top, both);
    cv::putText(both, job.experiment->name + ": the scene before the first attempt", {12, 28},
                cv::FONT_HERSHEY_SIMPLEX, 0.7, {255, 255, 255}, 2, cv::LINE_AA);
    auto png = io::encode_png(both);
    std::lock_guard<std::mutex> lock(mutex);
    out.add("pictures/" + job.experiment->name + "__scene.png", std::move(png));
    if (!o.video.empty() && !video) video = std::make_unique<VideoRecorder>(o.video, cell);
  };
  ro.on_first_plan = [&](const bench::RunJob& job, const trial::DepthFrame& frame, const PlanResult& result) {
    if (job.planner.oracle || job.planner.true_segmentation) return;  // no stages 1-4 to draw
    if (job.experiment->name.rfind("alone_", 0) == 0 && !isolation.empty()) return;
    const PlanConfig config = job.planner.configure(job.experiment->plan);
    const StagePictures pictures = draw_stages(config, PlanInput{frame.depth, frame.camera, frame.roi}, result);
    auto png = io::encode_png(pictures.overview);
    std::lock_guard<std::mutex> lock(mutex);
    out.add(picture_name(job), std::move(png));
  };
  if (!o.video.empty()) ro.threads = 1;  // the recorder follows the first run's cell
  std::vector<trial::RunRecord> runs = bench::run_jobs(jobs, catalog, ro);
  progress.finish();
  // The isolation runs come last.
  const std::vector<trial::RunRecord> alone(runs.begin() + static_cast<std::ptrdiff_t>(runs.size() - isolation_runs(isolation)),
                                            runs.end());
  runs.resize(runs.size() - alone.size());
  if (records) *records = runs;
  if (video) {
    video->finish();
    spdlog::info("wrote {} ({} frames)", o.video, video->frames());
  }

  trial::ReportProvenance prov;
  prov.version = kVersion;
  prov.git_commit = kGitCommit;
  prov.command = command;
  nlohmann::json config = nlohmann::json::array();
  for (const auto& e : experiments) config.push_back(e.to_json());
  prov.configuration = {{"experiments", config}};
  std::vector<trial::ExperimentSummaryInput> summaries;
  for (const auto& e : experiments) {
    trial::ExperimentSummaryInput s;
    s.name = e.name;
    s.table = e.table;
    s.label = e.label;
    s.arrangement = sim::to_string(e.scene.arrangement);
    s.paper = e.paper;
    for (const auto& r : runs)
      if (r.experiment == e.name) s.runs.push_back(r);
    summaries.push_back(std::move(s));
  }
  if (!experiments.empty()) {
    out.add("attempts.csv", trial::attempts_csv(prov, runs));
    out.add("attempts.jsonl", trial::attempts_jsonl(prov, runs));
    out.add("runs.csv", trial::runs_csv(prov, runs));
    out.add("tables.md", trial::tables_markdown(prov, summaries));
    out.add("gap.md", trial::gap_markdown(prov, summaries));
  }
  if (!isolation.empty()) {
    out.add("objects.md", trial::isolation_markdown(prov, isolation_inputs(isolation, alone, pool), kOracleTarget));
    out.add("objects_attempts.csv", trial::attempts_csv(prov, alone));
  }
  nlohmann::json info = {{"tool", "binpick"}, {"version", kVersion}, {"git_commit", kGitCommit}, {"command", command},
                         {"threads", threads}, {"configuration", prov.configuration}};
  out.add("experiments.json", info.dump(2) + "\n");
  out.commit(o.out);

  // A short summary on stdout.
  int errors = 0;
  for (const auto& s : summaries) {
    std::map<std::string, std::vector<const trial::RunRecord*>> by_planner;
    for (const auto& r : s.runs) by_planner[r.planner].push_back(&r);
    for (const auto& [planner, rs] : by_planner) {
      std::vector<double> alpha, beta, gsr;
      int cleared = 0;
      for (const auto* r : rs) {
        if (r->end == trial::RunEnd::kError) {
          ++errors;
          std::cerr << who << ": " << s.name << " " << planner << " repeat " << r->repeat + 1 << ": error: " << r->error << "\n";
          continue;
        }
        const trial::RunMetrics m = trial::metrics(*r);
        alpha.push_back(100 * m.alpha);
        beta.push_back(100 * m.beta);
        gsr.push_back(100 * m.gsr);
        cleared += m.cleared;
      }
      const trial::MeanCi a = trial::mean_ci95(alpha), b = trial::mean_ci95(beta), g = trial::mean_ci95(gsr);
      std::printf("%-34s %-15s alpha %5.1f%% +- %4.1f  beta %5.1f%% +- %4.1f  GSR %5.1f%%  cleared %d/%zu\n",
                  s.name.c_str(), planner.c_str(), a.mean, a.half_width, b.mean, b.half_width, g.mean, cleared,
                  rs.size());
    }
  }
  if (!isolation.empty()) {
    const auto inputs = isolation_inputs(isolation, alone, pool);
    std::map<std::string, std::pair<int, int>> oracle;  // object -> poses picked, poses (one try each)
    for (const auto& in : inputs)
      for (const auto& r : in.runs)
        if (r.planner == "oracle") {
          oracle[in.object].first += trial::any_success(r);
          ++oracle[in.object].second;
        }
    int met = 0;
    for (const auto& [name, sa] : oracle) met += sa.first >= kOracleTarget * sa.second;
    std::printf("objects alone: the oracle picks %d of %zu objects in at least %.0f%% of its attempts (%s/objects.md)\n",
                met, oracle.size(), 100 * kOracleTarget, o.out.c_str());
  }
  if (experiments.empty())
    std::printf("wrote %s/objects.md, objects_attempts.csv and experiments.json\n", o.out.c_str());
  else
    std::printf("wrote %s/tables.md, gap.md, attempts.csv, attempts.jsonl, runs.csv, experiments.json%s and pictures/\n",
                o.out.c_str(), isolation.empty() ? "" : ", objects.md, objects_attempts.csv");
  if (errors > 0) {
    std::cerr << who << ": error: " << errors << " run(s) failed in the simulation (see runs.csv)\n";
    return kExitBadInput;
  }
  return kExitOk;
}

objects::Catalog load_catalog(const std::string& path) {
  if (path.empty()) return objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  return objects::read_catalog(objects::catalog_file(path));
}

int guarded(const std::string& who, const std::function<int()>& body) {
  try {
    return body();
  } catch (const io::InputError& e) {
    std::cerr << who << ": error: " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << who << ": error: " << e.what() << "\n";
  } catch (const std::runtime_error& e) {
    std::cerr << who << ": error: " << e.what() << "\n";
  }
  return kExitBadInput;
}

int run_trial(const TrialOptions& o, const std::string& command) {
  return guarded("binpick trial", [&] {
    bench::Experiment e = bench::read_experiment(bench::experiment_path(o.experiment));
    if (!o.planner.empty()) e.planners = {*trial::method_from_string(o.planner)};
    if (o.seed >= 0) e.seed = static_cast<std::uint64_t>(o.seed);
    if (o.repeats > 0) e.repeats = o.repeats;
    TrialOptions opts = o;
    if (opts.out.empty()) opts.out = "results/trial_" + e.name;
    return run_and_write({e}, opts, command, "binpick trial", load_catalog(o.catalog));
  });
}

int run_reproduce(const TrialOptions& o, const std::string& command) {
  return guarded("binpick reproduce", [&] {
    std::vector<bench::Experiment> experiments;
    for (const std::string& name : bench::experiment_names()) {
      bench::Experiment e = bench::read_experiment(bench::experiment_path(name));
      if (o.quick) e = bench::quick(e);
      if (o.repeats > 0) e.repeats = o.repeats;
      experiments.push_back(e);
    }
    if (experiments.empty()) throw io::InputError(sim::data_dir() + "/scenes/experiments", "no experiment files");
    const objects::Catalog catalog = load_catalog("");
    // Every object of the experiments' pool alone (the isolation table).
    const std::set<std::string> pool = pool_of(experiments, catalog);
    std::vector<std::string> names(pool.begin(), pool.end());
    if (o.quick) names.resize(std::min<std::size_t>(names.size(), 2));
    const auto isolation = isolation_experiments(names, o.quick ? 1 : o.poses, 7);
    return run_and_write(experiments, o, command, "binpick reproduce", catalog, nullptr, isolation, pool);
  });
}

// objects try: the object alone (separated, on the table and in the bin)
// and in clutter with others from the built-in set.
int run_try(const TrialOptions& o, const std::string& command) {
  return guarded("binpick objects try", [&] {
    objects::Catalog catalog = load_catalog(o.catalog);
    const objects::CatalogEntry* entry = catalog.find(o.object);
    if (!entry) throw io::InputError(catalog.folder, "no object '" + o.object + "'");
    // The object and, for clutter, the built-in set in one catalogue.
    if (!o.catalog.empty()) {
      const objects::Catalog builtin = load_catalog("");
      const objects::CatalogEntry copy = *entry;
      objects::Catalog merged = builtin;
      merged.objects.erase(std::remove_if(merged.objects.begin(), merged.objects.end(),
                                          [&](const objects::CatalogEntry& x) { return x.name == copy.name; }),
                           merged.objects.end());
      // Built-in files are relative to the built-in folder; the object's to its own.
      objects::CatalogEntry moved = copy;
      const fs::path rel = fs::relative(fs::path(catalog.folder), fs::path(builtin.folder));
      moved.visual_file = (rel / copy.visual_file).lexically_normal().string();
      for (auto& f : moved.collision_files) f = (rel / f).lexically_normal().string();
      merged.objects.push_back(moved);
      catalog = merged;
    }
    std::vector<bench::Experiment> experiments;
    for (const std::string env : {"table", "bin"}) {
      bench::Experiment e;
      e.name = "try_" + o.object + "_alone_" + env;
      e.title = o.object + " alone, " + env;
      e.label = "Alone(" + env + ")";
      e.scene.environment = env;
      e.scene.arrangement = sim::Arrangement::kSeparated;
      e.scene.objects = 1;
      e.scene.pool = {o.object};
      e.k.per_object = true;
      e.repeats = o.repeats > 0 ? o.repeats : 5;
      e.seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : 7;
      e.plan.gripper.max_finger_depth_m = 0.04;
      e.planners = {trial::method_for(PlannerKind::kGdi), *trial::method_from_string("oracle")};
      experiments.push_back(e);
    }
    bench::Experiment c;
    c.name = "try_" + o.object + "_clutter_bin";
    c.title = o.object + " in clutter in the bin";
    c.label = "Clutter(Red)";
    c.scene.environment = "bin";
    c.scene.objects = std::max(2, o.attempts_objects);
    c.scene.pool = {o.object};
    // The others: the built-in objects that fit the gripper.
    for (const auto& e : catalog.objects) {
      Eigen::Vector3d d = e.dimensions_m;
      std::sort(d.data(), d.data() + 3);
      if (e.name != o.object && e.category != "user" && d[1] <= 0.08 && d[0] >= 0.025) c.scene.pool.push_back(e.name);
    }
    c.scene.keep_first = true;
    c.repeats = o.repeats > 0 ? o.repeats : 5;
    c.seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : 7;
    c.plan.gripper.max_finger_depth_m = 0.04;
    c.planners = {trial::method_for(PlannerKind::kGdi), *trial::method_from_string("oracle")};
    experiments.push_back(c);
    TrialOptions opts = o;
    if (opts.out.empty()) opts.out = "results/try_" + o.object;
    std::vector<trial::RunRecord> runs;
    const int code = run_and_write(experiments, opts, command, "binpick objects try", catalog, &runs);
    // The object's own record: the attempts aimed at it, how they ended.
    const std::string prefix = o.object + "_";
    for (const std::string planner : {"gdi", "oracle"})
    for (const std::string kind : {"alone", "clutter"}) {
      std::map<std::string, int> outcomes;
      int aimed = 0, picked = 0, runs_with = 0, runs_picked = 0;
      for (const auto& run : runs) {
        if (run.experiment.find("_" + kind + "_") == std::string::npos || run.planner != planner) continue;
        ++runs_with;
        bool got = false;
        for (const auto& a : run.attempts) {
          const bool mine = a.target.rfind(prefix, 0) == 0 || a.object.rfind(prefix, 0) == 0;
          if (!mine) continue;
          ++aimed;
          ++outcomes[trial::to_string(a.outcome)];
          if (a.success() && a.object.rfind(prefix, 0) == 0) {
            ++picked;
            got = true;
          }
        }
        runs_picked += got;
      }
      std::printf("%s %s, %s: picked in %d of %d runs; %d of %d attempts aimed at it succeeded", o.object.c_str(),
                  kind.c_str(), planner.c_str(), runs_picked, runs_with, picked, aimed);
      std::string reasons;
      for (const auto& [name, count] : outcomes)
        if (name != "success") reasons += (reasons.empty() ? "" : ", ") + name + " " + std::to_string(count);
      std::printf("%s%s\n", reasons.empty() ? "" : "; failures: ", reasons.c_str());
    }
    std::printf("pictures: %s/pictures/ (the scene and the first plan of each kind)\n", opts.out.c_str());
    return code;
  });
}

// objects isolation: objects alone, the oracle and both GDI readings.
int run_isolation(const TrialOptions& o, const std::vector<std::string>& requested, const std::string& command) {
  return guarded("binpick objects isolation", [&] {
    const objects::Catalog catalog = load_catalog(o.catalog);
    std::vector<std::string> names = requested;
    if (names.empty())
      for (const auto& e : catalog.objects) names.push_back(e.name);
    for (const auto& n : names)
      if (!catalog.find(n)) throw io::InputError(catalog.folder, "no object '" + n + "'");
    // Which of them the paper's experiments draw.
    std::vector<bench::Experiment> experiments;
    for (const std::string& name : bench::experiment_names())
      experiments.push_back(bench::read_experiment(bench::experiment_path(name)));
    const std::set<std::string> pool = o.catalog.empty() ? pool_of(experiments, catalog) : std::set<std::string>{};
    TrialOptions opts = o;
    if (opts.out.empty()) opts.out = "results/isolation";
    return run_and_write({}, opts, command, "binpick objects isolation", catalog, nullptr,
                         isolation_experiments(names, o.poses, o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : 7),
                         pool);
  });
}

void add_no_sleep(CLI::App* sub, TrialOptions& o) {
  sub->add_flag("--no-sleep", o.no_sleep,
                "Simulate every object at every step (default: objects at rest sleep until touched; "
                "README: Sleeping objects)");
}

void common_options(CLI::App* sub, TrialOptions& o) {
  sub->add_option("--threads", o.threads, "Simulations at once, one per thread (0: every core)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  sub->add_option("--repeats", o.repeats, "Repeats per experiment (0: the experiment's)")->check(CLI::Range(0, 1000));
  add_no_sleep(sub, o);
}

}  // namespace

void add_trial_commands(CLI::App& app, const std::string& command, std::function<int()>& run) {
  auto o = std::make_shared<TrialOptions>();
  CLI::App* t = app.add_subcommand(
      "trial", "Run one experiment: clear-the-bin runs in the simulated cell. Writes the per-attempt log "
               "(CSV, JSON lines), per-run metrics, tables like the paper's and pictures.");
  t->add_option("--experiment", o->experiment,
                "Experiment name (scenes/experiments/NAME.yaml) or an experiment YAML file")
      ->required();
  t->add_option("--planner", o->planner,
                "Only this planner (run even if the experiment does not list it): " + trial::method_names() +
                    " (README: The methods)")
      ->check([](const std::string& v) {
        return trial::method_from_string(v) ? std::string() : "unknown planner '" + v + "'";
      });
  t->add_option("--seed", o->seed, "Scene seed (default: the experiment's)")->check(CLI::NonNegativeNumber);
  t->add_option("--video", o->video, "Write an MP4 of the first run (side view, 15 frames per simulated second)");
  t->add_option("--out", o->out, "Output folder (default: results/trial_NAME)");
  common_options(t, *o);
  t->callback([&run, o, command] { run = [o, command] { return run_trial(*o, command); }; });

  auto r = std::make_shared<TrialOptions>();
  CLI::App* rp = app.add_subcommand(
      "reproduce", "Run every experiment of scenes/experiments (the paper's Tables I-III) and write results/ "
                   "with the paper's numbers beside binpick's. --quick: one repeat of 3 objects each (CI).");
  rp->add_flag("--quick", r->quick, "One repeat, at most 3 objects per experiment; 2 objects alone, 1 pose each");
  rp->add_option("--poses", r->poses, "Resting poses of each pool object alone, per environment (objects.md)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  r->out = "results";
  rp->add_option("--out", r->out, "Output folder")->capture_default_str();
  common_options(rp, *r);
  rp->callback([&run, r, command] { run = [r, command] { return run_reproduce(*r, command); }; });
}

void add_objects_try_command(CLI::App& objects_app, const std::string& command, std::function<int()>& run) {
  {
    auto o = std::make_shared<TrialOptions>();
    auto names = std::make_shared<std::vector<std::string>>();
    CLI::App* t = objects_app.add_subcommand(
        "isolation", "Each object alone on the table and in the bin in random resting poses, one attempt per pose "
                     "by the oracle (the cell's ceiling) and by both GDI readings: DIR/objects.md with the "
                     "successes and the oracle's failure reasons, and the attempt log.");
    t->add_option("names", *names, "Objects (default: every object of the catalogue)");
    t->add_option("--catalog", o->catalog, "Catalogue file or folder (default: the built-in one)");
    t->add_option("--poses", o->poses, "Resting poses per object and environment")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    t->add_option("--seed", o->seed, "Scene seed (default 7)")->check(CLI::NonNegativeNumber);
    t->add_option("--out", o->out, "Output folder (default: results/isolation)");
    t->add_option("--threads", o->threads, "Simulations at once (0: every core)")->check(CLI::Range(0, 256));
    add_no_sleep(t, *o);
    t->callback([&run, o, names, command] { run = [o, names, command] { return run_isolation(*o, *names, command); }; });
  }
  auto o = std::make_shared<TrialOptions>();
  CLI::App* t = objects_app.add_subcommand(
      "try", "Try an object in simulated trials before a real run: alone on the table and in the bin, and in "
             "clutter with built-in objects. Reports its pick success, failure reasons and pictures.");
  t->add_option("name", o->object, "Object name")->required();
  t->add_option("--catalog", o->catalog, "Catalogue file or folder holding the object (e.g. your user objects)");
  t->add_option("--attempts", o->repeats, "Runs of each kind (default 5)")->check(CLI::Range(1, 100));
  t->add_option("--clutter", o->attempts_objects, "Objects in the clutter runs (default 6)")->check(CLI::Range(2, 30));
  o->attempts_objects = 6;
  t->add_option("--seed", o->seed, "Scene seed")->check(CLI::NonNegativeNumber);
  t->add_option("--out", o->out, "Output folder (default: results/try_NAME)");
  t->add_option("--threads", o->threads, "Simulations at once (0: every core)")->check(CLI::Range(0, 256));
  add_no_sleep(t, *o);
  t->callback([&run, o, command] { run = [o, command] { return run_try(*o, command); }; });
}

}  // namespace binpick::cli
