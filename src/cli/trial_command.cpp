// binpick trial / reproduce / objects try: clear-the-bin runs in the
// simulated cell, their logs, tables and pictures.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

#include "binpick/core/visualize.hpp"
#include "binpick/io/error.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/bench/experiment.hpp"
#include "binpick/bench/grade.hpp"
#include "binpick/bench/results_page.hpp"
#include "binpick/bench/sweep.hpp"
#include "binpick/version.hpp"
#include "cli/commands.hpp"
#include "cli/video_plugin.hpp"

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
  bool first_run_video = false;    // reproduce: DIR/first_run.mp4 of the first run
  std::string catalog;             // objects try: catalogue file or folder
  std::string object;              // objects try
  int attempts_objects = 0;        // objects try: clutter size
  bool no_sleep = false;           // every object simulated all the time
  int poses = 10;                  // reproduce, objects isolation: resting poses per object and environment
  // Batches (sweep, reproduce):
  std::vector<std::string> experiments;  // sweep: names, files or "all"
  std::vector<std::string> planners;     // sweep: only these planners
  std::vector<std::string> grid;         // sweep: KEY=V1,V2
  std::string resume;              // the sweep's folder to go on with
  std::string shard = "0/1";       // I/N: every N-th run from the I-th
  bool slurm = false;              // write the sbatch scripts instead of running
  bool submit = false;             // and submit them
  int tasks = 4;                   // array tasks
  int cpus_per_task = 1;
  std::string partition, time_limit;
};

// Records the overview camera of one run's cell at 15 frames per simulated
// second. The file is opened first (so a missing encoder is found before
// anything runs), the cell attached when its run starts; written only from
// that run's thread, finished after every run.
class VideoRecorder {
 public:
  explicit VideoRecorder(const std::string& path) : path_(path), tmp_(path + ".part.mp4") {
    try {
      writer_ = std::make_unique<VideoFile>(tmp_, 15.0, 640, 480);
    } catch (const io::InputError& e) {
      throw io::InputError(path, e.problem());  // the file asked for, not its temporary name
    }
  }
  ~VideoRecorder() {
    if (!finished_) {
      writer_.reset();
      std::error_code ec;
      fs::remove(tmp_, ec);
    }
  }
  void attach(sim::TrialCell& cell) {
    cell.set_step_hook([this, &cell] {
      if (cell.time_s() + 1e-9 < next_) return;
      next_ += 1.0 / 15.0;
      writer_->write(cell.render_rgb("overview"));
      ++frames_;
    });
  }
  /// Closes the file and gives it its name; false (and no file) when no
  /// frame was written: the run did not run here.
  bool finish() {
    if (frames_ == 0) return false;
    writer_->close();
    fs::rename(tmp_, path_);
    finished_ = true;
    return true;
  }
  const std::string& path() const { return path_; }
  int frames() const { return frames_; }
  const std::string& codec() const { return writer_->codec(); }

 private:
  std::string path_, tmp_;
  std::unique_ptr<VideoFile> writer_;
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

// The objects the experiments draw.
std::set<std::string> pool_of(const std::vector<bench::Experiment>& experiments, const objects::Catalog& catalog) {
  std::set<std::string> names;
  for (const auto& e : experiments)
    for (const auto* entry : sim::resolve_pool(e.scene, catalog)) names.insert(entry->name);
  return names;
}

objects::Catalog load_catalog(const std::string& path) {
  if (path.empty()) return objects::read_catalog(objects::builtin_catalog_path(sim::data_dir()));
  return objects::read_catalog(objects::catalog_file(path));
}

// A sweep's catalogue: the built-in one, a user's, or (objects try) the
// built-in one with the user's object added, or (objects grade) with every
// object of the graded catalogue.
objects::Catalog sweep_catalog(const bench::Sweep& sweep) {
  objects::Catalog catalog = load_catalog(sweep.catalog);
  if (sweep.try_object.empty() || sweep.catalog.empty()) return catalog;
  // "*" (objects grade): every object of the sweep's catalogue.
  std::vector<const objects::CatalogEntry*> entries;
  if (sweep.try_object == "*") {
    for (const auto& e : catalog.objects) entries.push_back(&e);
  } else if (const objects::CatalogEntry* entry = catalog.find(sweep.try_object)) {
    entries.push_back(entry);
  } else {
    throw io::InputError(catalog.folder, "no object '" + sweep.try_object + "'");
  }
  objects::Catalog merged = load_catalog("");
  const fs::path rel = fs::relative(fs::path(catalog.folder), fs::path(merged.folder));
  for (const objects::CatalogEntry* entry : entries) {
    merged.objects.erase(std::remove_if(merged.objects.begin(), merged.objects.end(),
                                        [&](const objects::CatalogEntry& x) { return x.name == entry->name; }),
                         merged.objects.end());
    // Built-in files are relative to the built-in folder; the object's to its own.
    objects::CatalogEntry moved = *entry;
    moved.visual_file = (rel / entry->visual_file).lexically_normal().string();
    for (auto& f : moved.collision_files) f = (rel / f).lexically_normal().string();
    merged.objects.push_back(moved);
  }
  return merged;
}

// The command as the plan's provenance: the program's name and the options
// that choose the runs, without those that only say where and how they run
// (--out, --threads, --shard, --slurm and its options, -q), so that a batch,
// its shards and its resumptions carry one command and make the same bytes.
std::string plan_command(const std::string& command) {
  static const std::set<std::string> with_value = {"--out", "--threads", "--shard", "--tasks",
                                                   "--cpus-per-task", "--partition", "--time", "--video"};
  static const std::set<std::string> flags = {"-q", "--quiet", "--slurm", "--submit"};
  std::istringstream in(command);
  std::string word, out;
  bool first = true, skip_next = false;
  while (in >> word) {
    if (first) {
      out = fs::path(word).filename().string();
      first = false;
      continue;
    }
    if (skip_next) {
      skip_next = false;
      continue;
    }
    const std::string name = word.substr(0, word.find('='));
    if (flags.count(word)) continue;
    if (with_value.count(name)) {
      skip_next = name == word;  // "--out DIR", not "--out=DIR"
      continue;
    }
    out += " " + word;
  }
  return out;
}

// The plan of a batch: nothing is run or written yet.
bench::Sweep make_sweep(std::vector<bench::Experiment> experiments, const std::string& command, bool no_sleep,
                        std::vector<bench::Experiment> isolation = {}, const std::set<std::string>& pool = {}) {
  if (no_sleep) {
    for (auto& e : experiments) e.sleep.enabled = false;
    for (auto& e : isolation) e.sleep.enabled = false;
  }
  bench::Sweep sweep;
  sweep.version = kVersion;
  sweep.git_commit = kGitCommit;
  sweep.command = plan_command(command);
  sweep.experiments = std::move(experiments);
  sweep.isolation = std::move(isolation);
  sweep.pool.assign(pool.begin(), pool.end());
  std::set<std::string> names;
  for (const auto& e : sweep.experiments)
    if (!names.insert(e.name).second)
      throw io::InputError(e.source.empty() ? e.name : e.source, "the experiment " + e.name + " is in the sweep twice");
  return sweep;
}

// A short summary on stdout; the number of runs that ended in an error.
int print_summary(const bench::Sweep& sweep, const std::vector<trial::RunRecord>& runs, const std::string& who,
                  const std::string& dir) {
  int errors = 0;
  for (const auto& e : sweep.experiments) {
    std::vector<std::string> planners;
    std::map<std::string, std::vector<const trial::RunRecord*>> by_planner;
    for (const auto& r : runs) {
      if (r.experiment != e.name || r.cell_draw > 0) continue;  // the band's runs: tables.md
      if (!by_planner.count(r.planner)) planners.push_back(r.planner);
      by_planner[r.planner].push_back(&r);
    }
    std::sort(planners.begin(), planners.end());
    for (const auto& planner : planners) {
      const auto& rs = by_planner[planner];
      std::vector<double> alpha, beta, gsr;
      int cleared = 0;
      for (const auto* r : rs) {
        if (r->end == trial::RunEnd::kError) {
          ++errors;
          std::cerr << who << ": " << e.name << " " << planner << " repeat " << r->repeat + 1 << ": error: " << r->error << "\n";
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
                  e.name.c_str(), planner.c_str(), a.mean, a.half_width, b.mean, b.half_width, g.mean, cleared,
                  rs.size());
    }
  }
  if (!sweep.isolation.empty()) {
    std::map<std::string, std::string> object_of;  // isolation experiment -> its object
    for (const auto& e : sweep.isolation) object_of[e.name] = e.scene.pool.front();
    std::map<std::string, std::pair<int, int>> oracle;  // object -> poses picked, poses (one try each)
    for (const auto& r : runs) {
      const auto it = object_of.find(r.experiment);
      if (it == object_of.end() || r.planner != "oracle") continue;
      oracle[it->second].first += trial::any_success(r);
      ++oracle[it->second].second;
    }
    int met = 0;
    for (const auto& [name, sa] : oracle) met += sa.first >= bench::kOracleTarget * sa.second;
    std::printf("objects alone: the oracle picks %d of %zu objects in at least %.0f%% of its attempts (%s/objects.md)\n",
                met, oracle.size(), 100 * bench::kOracleTarget, dir.c_str());
  }
  if (sweep.experiments.empty())
    std::printf("wrote %s/index.html (open it in a browser), objects.md, objects_attempts.csv, experiments.json and "
                "plots/\n", dir.c_str());
  else
    std::printf("wrote %s/index.html (open it in a browser), tables.md, gap.md, sweep.md, attempts.csv, "
                "attempts.jsonl, runs.csv, experiments.json%s, plots/ and pictures/\n",
                dir.c_str(), sweep.isolation.empty() ? "" : ", objects.md, objects_attempts.csv");
  return errors;
}

// Writes the report of DIR's runs into `out` (pictures copied from each
// folder when `out` is another one); the exit code.
int report(const std::vector<std::string>& dirs, const std::string& out, const std::string& who,
           std::vector<trial::RunRecord>* runs_out = nullptr, bool mixed = false) {
  const bench::Collected c = bench::collect_runs(bench::open_sweep(dirs.front()), dirs, mixed);
  const bench::Sweep& sweep = c.plan;
  io::OutputSet files = bench::report_files(sweep, c.runs, c.configuration);
  // Each folder's pictures and videos, copied when the report goes elsewhere.
  std::set<std::string> present;
  const auto bytes_of = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const auto gather = [&](const fs::path& folder, const std::string& prefix, const std::string& extension,
                          bool copy) {
    if (!fs::is_directory(folder)) return;
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.is_regular_file() && entry.path().extension() == extension) found.push_back(entry.path());
    std::sort(found.begin(), found.end());
    for (const auto& p : found) {
      const std::string name = prefix + p.filename().string();
      if (!present.insert(name).second) continue;
      if (copy) files.add(name, bytes_of(p));
    }
  };
  if (fs::is_directory(out)) {  // what the report's folder holds already
    gather(fs::path(out) / "pictures", "pictures/", ".png", false);
    gather(out, "", ".mp4", false);
  }
  for (const auto& dir : dirs) {
    if (fs::exists(out) && fs::equivalent(dir, out)) continue;
    gather(fs::path(dir) / "pictures", "pictures/", ".png", true);
    gather(dir, "", ".mp4", true);
  }
  files.add("index.html", bench::results_page(sweep, files, {present.begin(), present.end()}));
  files.commit(out);
  if (runs_out) *runs_out = c.runs;
  const int errors = print_summary(sweep, c.runs, who, out);
  if (!c.missing.empty()) {
    std::cerr << who << ": error: " << c.missing.size() << " of " << c.missing.size() + c.runs.size()
              << " runs are not finished (first: " << c.missing.front()
              << "); the tables cover the finished runs. Resume with binpick sweep --resume DIR\n";
    return kExitBadInput;
  }
  if (errors > 0) {
    std::cerr << who << ": error: " << errors << " run(s) failed in the simulation (see runs.csv)\n";
    return kExitBadInput;
  }
  return kExitOk;
}

// Runs `command` and returns its stdout; throws naming the program when it fails.
std::string capture(const std::string& program, const std::string& command) {
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) throw io::InputError(program, "cannot run");
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = ::pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (status != 0) throw io::InputError(program, "failed: " + (out.empty() ? command : out));
  return out;
}

// --slurm: the job array and its dependent report job, written (and with
// --submit submitted).
int write_slurm(const std::string& dir, const TrialOptions& o, const std::string& who) {
  bench::SlurmJob job;
  job.binpick = fs::canonical("/proc/self/exe").string();
  job.dir = fs::absolute(dir).lexically_normal().string();
  job.tasks = o.tasks;
  job.cpus_per_task = o.cpus_per_task;
  job.partition = o.partition;
  job.time_limit = o.time_limit;
  io::OutputSet out;
  out.add("slurm/array.sbatch", bench::slurm_array_script(job));
  out.add("slurm/report.sbatch", bench::slurm_report_script(job));
  out.commit(dir);
  fs::permissions(fs::path(dir) / "slurm" / "array.sbatch", fs::perms::owner_exec, fs::perm_options::add);
  fs::permissions(fs::path(dir) / "slurm" / "report.sbatch", fs::perms::owner_exec, fs::perm_options::add);
  const std::string array = (fs::path(job.dir) / "slurm" / "array.sbatch").string();
  const std::string report_job = (fs::path(job.dir) / "slurm" / "report.sbatch").string();
  if (!o.submit) {
    std::printf("wrote %s and %s; submit with:\n  id=$(sbatch --parsable %s) && sbatch --dependency=afterok:${id%%%%;*} %s\n",
                array.c_str(), report_job.c_str(), bench::shell_quote(array).c_str(), bench::shell_quote(report_job).c_str());
    return kExitOk;
  }
  std::string id = capture("sbatch", "sbatch --parsable " + bench::shell_quote(array));
  id = id.substr(0, id.find(';'));
  std::string rid = capture("sbatch", "sbatch --parsable --dependency=afterok:" + id + " " + bench::shell_quote(report_job));
  rid = rid.substr(0, rid.find(';'));
  spdlog::info("{}: submitted the job array {} ({} tasks) and the report job {}", who, id, o.tasks, rid);
  std::printf("job array %s (%d tasks), report job %s (after the array): %s/tables.md when both are done\n", id.c_str(),
              o.tasks, rid.c_str(), job.dir.c_str());
  return kExitOk;
}

// Runs a sweep's runs in `dir` (its shard, those not finished) and, when
// the sweep is whole, writes its report there. `fresh`: start the folder
// (else it holds the sweep already: --resume).
int execute(const bench::Sweep& sweep, const std::string& dir, bool fresh, const TrialOptions& o,
            const std::string& who, std::vector<trial::RunRecord>* records = nullptr) {
  const objects::Catalog catalog = sweep_catalog(sweep);
  // Bad input is found before anything runs or is written.
  for (const auto& e : sweep.experiments)
    for (const auto& name : e.scene.pool)
      if (!catalog.find(name))
        throw io::InputError(e.source.empty() ? e.name : e.source,
                             "pool: no object '" + name + "' in the catalogue " + catalog.folder);
  const bench::Shard shard = bench::parse_shard(o.shard);
  if (fresh) bench::start_sweep(dir, sweep);
  if (o.slurm) return write_slurm(dir, o, who);

  const std::vector<bench::RunJob> all = sweep.jobs();
  const std::map<std::string, trial::RunRecord> done = bench::finished_runs(dir);
  std::vector<bench::RunJob> jobs;
  const std::vector<std::size_t> mine = bench::shard_jobs(all, shard);
  const std::size_t owned = mine.size();
  for (const std::size_t i : mine)
    if (!done.count(bench::run_id(all[i]))) jobs.push_back(all[i]);
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  spdlog::info("{}: {} experiment(s), {} run(s){}, {} finished, {} to run on {} thread(s), results to {}", who,
               sweep.experiments.size(), all.size(),
               shard.whole() ? std::string() : fmt::format(", {} in shard {}/{}", owned, shard.index, shard.count),
               owned - jobs.size(), jobs.size(), threads, dir);

  // The video of the sweep's first run (trial --video FILE; reproduce's
  // DIR/first_run.mp4 unless --no-video, when the folder has none yet): that
  // run once more, in a run of its own beside the others, recorded and then
  // dropped, so that drawing the frames stays out of the records' timings
  // (the same seeds give the same attempts).
  std::unique_ptr<VideoRecorder> video;
  if (fresh) {  // not an earlier batch's video on this one's page
    std::error_code ec;
    fs::remove(fs::path(dir) / "first_run.mp4", ec);
  }
  const std::string video_path = !o.video.empty()                                                 ? o.video
                                 : o.first_run_video && !fs::exists(fs::path(dir) / "first_run.mp4") ? dir + "/first_run.mp4"
                                                                                                   : "";
  if (!video_path.empty() && shard.whole() && !sweep.experiments.empty()) {
    try {
      video = std::make_unique<VideoRecorder>(video_path);
    } catch (const io::InputError& e) {
      if (!o.video.empty()) throw;  // asked for by name
      spdlog::warn("{}: no video of the first run: {}", who, e.what());
    }
  }
  std::vector<bench::RunJob> batch;
  if (video) batch.push_back(all.front());  // first, so that its thread starts on it at once
  batch.insert(batch.end(), jobs.begin(), jobs.end());
  const auto is_video_run = [&](const bench::RunJob& job) { return video && &job == &batch.front(); };
  std::set<std::string> isolation;
  for (const auto& e : sweep.isolation) isolation.insert(e.name);
  const auto picture = [&](const std::string& name, const cv::Mat& image) {
    io::OutputSet one;
    one.add(name, io::encode_png(image));
    one.commit(dir);
  };
  trial::Progress progress(bench::expected_attempts(batch), who, stderr, -1, spdlog::get_level() > spdlog::level::info);
  bench::RunnerOptions ro;
  ro.threads = threads;
  ro.progress = &progress;
  ro.on_cell = [&](const bench::RunJob& job, sim::TrialCell& cell) {
    if (is_video_run(job)) {
      video->attach(cell);
      return;
    }
    if (job.repeat != 0 || job.cell_draw != 0 || job.planner != job.experiment->planners.front()) return;
    if (isolation.count(job.experiment->name)) return;  // no pictures of each object
    cv::Mat3b scene = cell.render_rgb("overview");
    cv::Mat3b top = cell.render_rgb("kinect");
    cv::Mat3b both;
    cv::hconcat(scene, top, both);
    cv::putText(both, job.experiment->name + ": the scene before the first attempt", {12, 28},
                cv::FONT_HERSHEY_SIMPLEX, 0.7, {255, 255, 255}, 2, cv::LINE_AA);
    picture("pictures/" + job.experiment->name + "__scene.png", both);
  };
  ro.on_first_plan = [&](const bench::RunJob& job, const trial::DepthFrame& frame, const PlanResult& result) {
    if (job.planner.oracle || job.planner.true_segmentation || is_video_run(job)) return;  // no stages 1-4 to draw
    if (isolation.count(job.experiment->name)) return;
    const PlanConfig config = job.planner.configure(job.experiment->plan);
    picture(picture_name(job), draw_stages(config, PlanInput{frame.depth, frame.camera, frame.roi}, result).overview);
  };
  ro.on_record = [&](const bench::RunJob& job, const trial::RunRecord& run) {
    if (!is_video_run(job)) bench::write_run(dir, run);
  };
  bench::run_jobs(batch, catalog, ro);
  progress.finish();
  if (video && video->finish())
    spdlog::info("wrote {} ({} frames, {}{})", video->path(), video->frames(), video->codec(),
                 video->codec() == "H.264" ? "" : ": OpenCV's FFmpeg here has no H.264 encoder");
  if (!shard.whole()) {
    std::printf("shard %d/%d: %zu run(s) run, %zu finished before; when every shard is done: binpick report %s\n",
                shard.index, shard.count, jobs.size(), owned - jobs.size(), dir.c_str());
    return kExitOk;
  }
  return report({dir}, dir, who, records);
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

// The experiments of `--experiment` (names, files or "all"), each expanded
// over the grid, with the overrides of the command line.
std::vector<bench::Experiment> sweep_experiments(const TrialOptions& o) {
  std::vector<bench::GridAxis> axes;
  for (const auto& g : o.grid) axes.push_back(bench::parse_grid_axis(g));
  std::vector<std::string> paths;
  for (const auto& name : o.experiments) {
    if (name == "all") {
      for (const auto& n : bench::experiment_names()) paths.push_back(bench::experiment_path(n));
    } else {
      paths.push_back(bench::experiment_path(name));
    }
  }
  std::vector<bench::Experiment> out;
  for (const auto& path : paths) {
    for (bench::Experiment e : bench::expand_grid(path, axes)) {
      if (!o.planners.empty()) {
        std::vector<trial::Method> chosen;
        for (const auto& p : o.planners) chosen.push_back(*trial::method_from_string(p));
        e = bench::with_planners(e, chosen);
      }
      if (o.seed >= 0) e.seed = static_cast<std::uint64_t>(o.seed);
      if (o.quick) e = bench::quick(e);
      if (o.repeats > 0) e.repeats = o.repeats;
      out.push_back(e);
    }
  }
  return out;
}

// A new batch in `out` (or its shard, or its Slurm job array).
int run_new(const bench::Sweep& sweep, const TrialOptions& o, const std::string& who,
            std::vector<trial::RunRecord>* records = nullptr) {
  return execute(sweep, o.out, true, o, who, records);
}

// --resume DIR: the plan in DIR/sweep.json, the runs not yet finished.
int run_resume(const TrialOptions& o, const std::string& who) {
  const bench::Sweep sweep = bench::resume_sweep(o.resume);
  if (sweep.git_commit != kGitCommit || sweep.version != kVersion)
    throw io::InputError((fs::path(o.resume) / "sweep.json").string(),
                         "started by binpick " + sweep.version + " (commit " + sweep.git_commit + "); this is " +
                             kVersion + " (commit " + kGitCommit +
                             "): its runs would mix two binaries. Resume it with that binary, or start afresh");
  return execute(sweep, o.resume, false, o, who);
}

int run_trial(const TrialOptions& o, const std::string& command) {
  return guarded("binpick trial", [&] {
    bench::Experiment e = bench::read_experiment(bench::experiment_path(o.experiment));
    if (!o.planner.empty()) e = bench::with_planners(e, {*trial::method_from_string(o.planner)});
    if (o.seed >= 0) e.seed = static_cast<std::uint64_t>(o.seed);
    if (o.repeats > 0) e.repeats = o.repeats;
    TrialOptions opts = o;
    if (opts.out.empty()) opts.out = "results/trial_" + e.name;
    return run_new(make_sweep({e}, command, o.no_sleep), opts, "binpick trial");
  });
}

int run_sweep(const TrialOptions& o, const std::string& command) {
  return guarded("binpick sweep", [&] {
    if (!o.resume.empty()) return run_resume(o, "binpick sweep");
    if (o.experiments.empty()) throw std::invalid_argument("--experiment (or --resume DIR) is required");
    return run_new(make_sweep(sweep_experiments(o), command, o.no_sleep), o, "binpick sweep");
  });
}

int run_reproduce(const TrialOptions& o, const std::string& command) {
  return guarded("binpick reproduce", [&] {
    if (!o.resume.empty()) return run_resume(o, "binpick reproduce");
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
    return run_new(make_sweep(experiments, command, o.no_sleep, isolation, pool), o, "binpick reproduce");
  });
}

int run_report(const std::vector<std::string>& dirs, const std::string& out, bool mixed) {
  return guarded("binpick report",
                 [&] { return report(dirs, out.empty() ? dirs.front() : out, "binpick report", nullptr, mixed); });
}

// objects try: the object alone (separated, on the table and in the bin)
// and in clutter with others from the built-in set.
int run_try(const TrialOptions& o, const std::string& command) {
  return guarded("binpick objects try", [&] {
    const objects::Catalog catalog = load_catalog(o.catalog);
    if (!catalog.find(o.object)) throw io::InputError(catalog.folder, "no object '" + o.object + "'");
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
    for (const auto& e : load_catalog("").objects) {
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
    bench::Sweep sweep = make_sweep(experiments, command, o.no_sleep);
    sweep.catalog = o.catalog;
    sweep.try_object = o.object;
    std::vector<trial::RunRecord> runs;
    const int code = run_new(sweep, opts, "binpick objects try", &runs);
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

// objects grade: each graded object alone and in clutter, by each planner;
// DIR/grade.md and the heat maps come with the report (bench/grade).
int run_grade(const TrialOptions& o, const std::vector<std::string>& requested, const std::string& command) {
  return guarded("binpick objects grade", [&] {
    const std::string catalog_path = o.catalog.empty() ? sim::data_dir() + "/models/graded" : o.catalog;
    const objects::Catalog catalog = load_catalog(catalog_path);
    std::vector<std::string> names = requested;
    if (names.empty())
      for (const auto& e : catalog.objects) names.push_back(e.name);
    for (const auto& n : names) {
      if (!catalog.find(n)) throw io::InputError(catalog.folder, "no object '" + n + "'");
      if (!bench::grade_cell(n))
        throw io::InputError(catalog.folder, "object '" + n +
                                                 "' has no grid cell: a graded object is named cC_dD_... with C "
                                                 "and D in 0..4 (tools/make_objects --graded)");
    }
    std::vector<trial::Method> planners;
    const std::vector<std::string> planner_names =
        o.planners.empty() ? std::vector<std::string>{"random", "centroid", "min_eigen_axis", "highest_point",
                                                      "gdi_max", "gdi_share", "gdi_plus", "oracle"}
                           : o.planners;
    for (const auto& p : planner_names) {
      const auto m = trial::method_from_string(p);
      if (!m) throw std::invalid_argument("--planner: no planner '" + p + "'");
      planners.push_back(*m);
    }
    bench::GradeConfig g;
    if (o.repeats > 0) g.repeats = o.repeats;
    if (o.attempts_objects > 0) g.clutter_objects = o.attempts_objects;
    if (o.seed >= 0) g.seed = static_cast<std::uint64_t>(o.seed);
    const std::vector<std::string> companions = bench::clutter_companions(load_catalog(""));
    std::vector<bench::Experiment> experiments;
    for (const auto& n : names)
      for (auto& e : bench::grade_experiments(n, companions, planners, g)) experiments.push_back(std::move(e));
    TrialOptions opts = o;
    if (opts.out.empty()) opts.out = "results/graded";
    bench::Sweep sweep = make_sweep(experiments, command, o.no_sleep);
    sweep.catalog = catalog_path;
    sweep.try_object = "*";
    const int code = run_new(sweep, opts, "binpick objects grade");
    std::printf("grade: %s/grade.md, %s/plots/grade_alone.png, %s/plots/grade_clutter.png\n", opts.out.c_str(),
                opts.out.c_str(), opts.out.c_str());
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
    bench::Sweep sweep = make_sweep(
        {}, command, o.no_sleep,
        isolation_experiments(names, o.poses, o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : 7), pool);
    sweep.catalog = o.catalog;
    return run_new(sweep, opts, "binpick objects isolation");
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

// --resume, --shard and --slurm (sweep, reproduce). `plan`: the options
// that define the plan, which --resume takes from the folder instead.
void batch_options(CLI::App* sub, TrialOptions& o, CLI::Option* out, const std::vector<CLI::Option*>& plan) {
  CLI::Option* resume = sub->add_option(
      "--resume", o.resume,
      "Go on with the sweep in DIR (made by binpick sweep, reproduce or trial, killed or not): its plan from "
      "DIR/sweep.json, only the runs not yet finished (an interrupted run again from its start), then the report");
  resume->excludes(out);
  resume->excludes(sub->get_option("--no-sleep"));
  for (CLI::Option* p : plan) resume->excludes(p);
  CLI::Option* shard = sub->add_option("--shard", o.shard,
                  "Run only shard I of N: one N-th of the runs, a mix of experiments, planners and repeats (no "
                  "report; binpick report DIR... merges the shards)")
      ->check([](const std::string& v) {
        try {
          bench::parse_shard(v);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
      })
      ->capture_default_str();
  CLI::Option* slurm = sub->add_flag(
      "--slurm", o.slurm,
      "Run on a Slurm cluster: write DIR/slurm/array.sbatch (a job array, one task a shard, each "
      "`binpick sweep --resume DIR --shard I/N`) and DIR/slurm/report.sbatch (binpick report DIR), and run nothing here");
  slurm->excludes(shard);
  sub->add_option("--tasks", o.tasks, "--slurm: array tasks (shards)")->check(CLI::Range(1, 10000))->capture_default_str();
  sub->add_option("--cpus-per-task", o.cpus_per_task, "--slurm: simulations at once in each task")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  sub->add_option("--partition", o.partition, "--slurm: the partition (default: the cluster's)");
  sub->add_option("--time", o.time_limit, "--slurm: each task's time limit, e.g. 02:00:00");
  sub->add_flag("--submit", o.submit, "--slurm: also submit both with sbatch (the report after the array)")
      ->needs(slurm);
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
                "Only this planner (run even if the experiment does not list it; the band only if it is one of its "
                "planners): " + trial::method_names() +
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
  r->first_run_video = true;
  rp->add_flag("--no-video", [r](std::int64_t) { r->first_run_video = false; },
               "Do not write DIR/first_run.mp4, the video of the first run (the results page shows it)");
  r->out = "results";
  CLI::Option* rout = rp->add_option("--out", r->out, "Output folder")->capture_default_str();
  common_options(rp, *r);
  batch_options(rp, *r, rout, {rp->get_option("--quick"), rp->get_option("--poses"), rp->get_option("--repeats")});
  rp->callback([&run, r, command] { run = [r, command] { return run_reproduce(*r, command); }; });

  auto w = std::make_shared<TrialOptions>();
  CLI::App* sw = app.add_subcommand(
      "sweep", "Run a sweep: the cross product of experiments, grid values, planners and repeats, one run the "
               "unit of work. Each run is written to DIR/runs/ as it ends; --resume goes on after a kill; "
               "--shard splits the runs; --slurm runs them as a Slurm job array. The report (tables.md, "
               "sweep.md with one row per grid point and planner, ...) comes when every run is done.");
  CLI::Option* exp = sw->add_option("--experiment", w->experiments,
                                    "Experiments: names (scenes/experiments/NAME.yaml), YAML files, or all");
  CLI::Option* grid =
      sw->add_option("--grid", w->grid,
                     "KEY=V1,V2,...: run each experiment once per value (several --grid: their cross product). KEY "
                     "is a key of the experiment file, dotted for nested ones: plan.gdi.score=max_deviation,"
                     "free_fraction  k.max=8,12  attempt.grip_force_n=40,60. Every point runs the same scenes");
  CLI::Option* planners =
      sw->add_option("--planner", w->planners, "Only these planners (default: each experiment's; an experiment's band keeps those of its planners "
                     "that remain): " + trial::method_names())
          ->check([](const std::string& v) {
            return trial::method_from_string(v) ? std::string() : "unknown planner '" + v + "'";
          });
  CLI::Option* seed = sw->add_option("--seed", w->seed, "Scene seed of every experiment (default: each one's)")
                          ->check(CLI::NonNegativeNumber);
  CLI::Option* quick = sw->add_flag("--quick", w->quick, "One repeat of at most 3 objects per experiment");
  w->out = "results/sweep";
  CLI::Option* wout = sw->add_option("--out", w->out, "Output folder")->capture_default_str();
  common_options(sw, *w);
  batch_options(sw, *w, wout, {exp, grid, planners, seed, quick, sw->get_option("--repeats")});
  sw->callback([&run, w, command] { run = [w, command] { return run_sweep(*w, command); }; });

  auto dirs = std::make_shared<std::vector<std::string>>();
  auto report_out = std::make_shared<std::string>();
  CLI::App* rep = app.add_subcommand(
      "report", "Write the report (tables.md, gap.md, sweep.md, attempt logs, runs.csv, objects.md) of the finished "
                "runs in one sweep's folders (its shards, merged): the same bytes as the batch run in one piece. "
                "Exit 2 when runs are missing (the tables then cover the finished ones).");
  rep->add_option("dirs", *dirs, "The sweep's folders (DIR/sweep.json; all of one plan)")->required()->check(CLI::ExistingDirectory);
  rep->add_option("--out", *report_out, "Where to write it (default: the first folder)");
  auto mixed = std::make_shared<bool>(false);
  rep->add_flag("--mixed", *mixed,
                "Merge folders of different sweeps (another configuration, binary or command) anyway: the "
                "experiments of them all, experiments.json holding each configuration (refused without it)");
  rep->callback([&run, dirs, report_out, mixed] {
    run = [dirs, report_out, mixed] { return run_report(*dirs, *report_out, *mixed); };
  });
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
  {
    auto o = std::make_shared<TrialOptions>();
    auto names = std::make_shared<std::vector<std::string>>();
    CLI::App* t = objects_app.add_subcommand(
        "grade", "Grade planners on the graded object set (models/graded: 5 x 5, shape complexity x grasp "
                 "difficulty): each object alone in the bin in random resting poses (one trial each) and in "
                 "clutter in the bin among built-in objects, by each planner on the same scenes. Writes "
                 "DIR/grade.md (a grid per planner) and DIR/plots/grade_alone.png, grade_clutter.png (a heat map "
                 "per planner), with the attempt log; resumable with binpick sweep --resume DIR.");
    t->add_option("names", *names, "Objects to grade (default: every object of the catalogue)");
    t->add_option("--catalog", o->catalog, "Graded catalogue file or folder (default: the built-in models/graded)");
    t->add_option("--planner", o->planners,
                  "Planners (default: random centroid min_eigen_axis highest_point gdi_max gdi_share gdi_plus "
                  "oracle)");
    t->add_option("--repeats", o->repeats, "Resting poses alone, and clutter scenes, per object and planner (default 3)")
        ->check(CLI::Range(1, 100));
    t->add_option("--clutter", o->attempts_objects, "Objects in a clutter scene, the graded one among them (default 5)")
        ->check(CLI::Range(2, 20));
    t->add_option("--seed", o->seed, "Scene seed (default 7)")->check(CLI::NonNegativeNumber);
    t->add_option("--out", o->out, "Output folder (default: results/graded)");
    t->add_option("--threads", o->threads, "Simulations at once (0: every core)")->check(CLI::Range(0, 256));
    add_no_sleep(t, *o);
    t->callback([&run, o, names, command] { run = [o, names, command] { return run_grade(*o, *names, command); }; });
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
