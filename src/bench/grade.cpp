#include "binpick/bench/grade.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "binpick/io/results_io.hpp"
#include "binpick/plot/chart.hpp"
#include "binpick/trial/markdown_table.hpp"

namespace binpick::bench {
namespace {

const char* const kAlone = "grade_alone_";
const char* const kClutter = "grade_clutter_";
const std::vector<std::string> kSettings = {"alone", "clutter"};
const std::vector<std::string> kColumns = {"c0 bar (1 part)", "c1 L shape (2)", "c2 dumbbell (3)", "c3 comb (6)",
                                           "c4 arc (12)"};
const std::vector<std::string> kRows = {"d0 easy", "d1 narrow", "d2 thin", "d3 round", "d4 heavy"};

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::string pct_text(double v) {
  if (std::isnan(v)) return "—";
  char b[16];
  std::snprintf(b, sizeof b, "%.0f", v);
  return b;
}

/// The mean of the values that are not NaN; NaN if none is.
double mean_of(const std::vector<double>& values) {
  double sum = 0.0;
  int n = 0;
  for (double v : values) {
    if (std::isnan(v)) continue;
    sum += v;
    ++n;
  }
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

/// The grid of one planner in one setting: the mean success of the objects
/// in each cell (one object a cell in models/graded; NaN: none).
std::vector<std::vector<double>> grid_values(const GradeTable& t, const std::string& planner,
                                             const std::string& setting) {
  std::vector<std::vector<double>> sum(5, std::vector<double>(5, 0.0));
  std::vector<std::vector<int>> n(5, std::vector<int>(5, 0));
  for (const auto& [object, cell] : t.objects) {
    const GradeTally* g = t.find(planner, object, setting);
    if (!g || g->runs == 0) continue;
    sum[cell.difficulty][cell.complexity] += g->percent();
    ++n[cell.difficulty][cell.complexity];
  }
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c)
      sum[r][c] = n[r][c] ? sum[r][c] / n[r][c] : std::numeric_limits<double>::quiet_NaN();
  return sum;
}

}  // namespace

std::optional<GradeCell> grade_cell(const std::string& object) {
  if (object.size() < 7 || object[0] != 'c' || object[2] != '_' || object[3] != 'd' || object[5] != '_')
    return std::nullopt;
  const int c = object[1] - '0', d = object[4] - '0';
  if (c < 0 || c > 4 || d < 0 || d > 4) return std::nullopt;
  return GradeCell{c, d};
}

void GradeConfig::validate() const {
  if (repeats < 1 || repeats > 100) throw std::invalid_argument("grade repeats must be in [1, 100]");
  if (clutter_objects < 2 || clutter_objects > 20)
    throw std::invalid_argument("grade clutter objects must be in [2, 20]");
}

std::vector<std::string> clutter_companions(const objects::Catalog& builtin) {
  std::vector<std::string> out;
  for (const auto& e : builtin.objects) {
    Eigen::Vector3d d = e.dimensions_m;
    std::sort(d.data(), d.data() + 3);
    if (e.category != "user" && e.category != "graded" && d[1] <= 0.08 && d[0] >= 0.025) out.push_back(e.name);
  }
  return out;
}

std::vector<Experiment> grade_experiments(const std::string& object, const std::vector<std::string>& companions,
                                          const std::vector<trial::Method>& planners, const GradeConfig& config) {
  config.validate();
  Experiment alone;
  alone.name = kAlone + object;
  alone.title = object + " alone in the bin";
  alone.label = "Alone(bin)";
  alone.scene.environment = "bin";
  alone.scene.arrangement = sim::Arrangement::kClutter;  // a random resting pose
  alone.scene.drop_spread = 0.25;  // near the centre: the object's poses, not the walls
  alone.scene.objects = 1;
  alone.scene.pool = {object};
  alone.k.per_object = true;
  alone.limits.max_attempts = 1;  // one trial a pose, as the isolation table
  Experiment clutter;
  clutter.name = kClutter + object;
  clutter.title = object + " in clutter in the bin";
  clutter.label = "Clutter(Red)";
  clutter.scene.environment = "bin";
  clutter.scene.objects = config.clutter_objects;
  clutter.scene.pool = {object};
  for (const auto& c : companions)
    if (c != object) clutter.scene.pool.push_back(c);
  clutter.scene.keep_first = true;
  for (Experiment* e : {&alone, &clutter}) {
    e->planners = planners;
    e->repeats = config.repeats;
    e->seed = config.seed;
    e->plan.gripper.max_finger_depth_m = 0.04;  // as in the paper's experiments
  }
  return {alone, clutter};
}

bool is_grade(const std::vector<Experiment>& experiments) {
  return std::any_of(experiments.begin(), experiments.end(),
                     [](const Experiment& e) { return starts_with(e.name, kAlone) || starts_with(e.name, kClutter); });
}

double GradeTally::percent() const {
  return runs == 0 ? std::numeric_limits<double>::quiet_NaN() : 100.0 * picked / runs;
}

const GradeTally* GradeTable::find(const std::string& planner, const std::string& object,
                                   const std::string& setting) const {
  const auto it = tally.find({planner, object, setting});
  return it == tally.end() ? nullptr : &it->second;
}

GradeTable grade_table(const std::vector<Experiment>& experiments, const std::vector<trial::RunRecord>& runs) {
  GradeTable t;
  std::map<std::string, std::pair<std::string, std::string>> by_experiment;  // name -> (object, setting)
  for (const Experiment& e : experiments) {
    const bool alone = starts_with(e.name, kAlone);
    if (!alone && !starts_with(e.name, kClutter)) continue;
    const std::string object = e.scene.pool.front();
    const auto cell = grade_cell(object);
    if (!cell) continue;
    by_experiment[e.name] = {object, alone ? "alone" : "clutter"};
    if (std::none_of(t.objects.begin(), t.objects.end(), [&](const auto& o) { return o.first == object; }))
      t.objects.emplace_back(object, *cell);
    for (const auto& m : e.planners)
      if (std::find(t.planners.begin(), t.planners.end(), m.name) == t.planners.end()) t.planners.push_back(m.name);
  }
  for (const trial::RunRecord& run : runs) {
    const auto it = by_experiment.find(run.experiment);
    if (it == by_experiment.end()) continue;
    const std::string& object = it->second.first;
    GradeTally& g = t.tally[{run.planner, object, it->second.second}];
    ++g.runs;
    const std::string body = object + "_";
    bool got = false, aimed = false;
    for (const trial::AttemptRecord& a : run.attempts) {
      const bool picked_it = a.success() && starts_with(a.object, body);
      const bool failed_at_it = !a.success() && (starts_with(a.target, body) || starts_with(a.object, body));
      got = got || picked_it;
      aimed = aimed || picked_it || failed_at_it;
      if (failed_at_it) ++g.failures[trial::to_string(a.outcome)];
    }
    if (run.end == trial::RunEnd::kError) ++g.failures["error"];
    g.picked += got ? 1 : 0;
    g.never_aimed += aimed ? 0 : 1;
  }
  return t;
}

std::string grade_markdown(const trial::ReportProvenance& provenance, const GradeTable& table) {
  std::string s = "# binpick: the graded object set, planner by planner\n\n_binpick " + provenance.version +
                  ", commit " + provenance.git_commit + "_  \n_command: `" + provenance.command + "`_\n\n";
  s += "Each object of the graded set (models/graded/README.md: shape complexity across, grasp difficulty down) "
       "alone in the bin in random resting poses, one trial a pose, and in clutter in the bin among built-in "
       "objects. A cell: the share of runs (%) in which the planner picked that object; `—`: no runs. The same "
       "scenes for every planner. Heat maps: plots/grade_alone.png, plots/grade_clutter.png.\n";
  for (const std::string& planner : table.planners) {
    s += "\n## " + planner + "\n\n";
    std::vector<std::string> header = {"difficulty \\ complexity"};
    header.insert(header.end(), kColumns.begin(), kColumns.end());
    header.push_back("row");
    trial::MdTable t(header, {false, true, true, true, true, true, true});
    const auto alone = grid_values(table, planner, "alone");
    const auto clutter = grid_values(table, planner, "clutter");
    for (int r = 0; r < 5; ++r) {
      std::vector<std::string> row = {kRows[static_cast<std::size_t>(r)]};
      for (int c = 0; c < 5; ++c) row.push_back(pct_text(alone[r][c]) + " / " + pct_text(clutter[r][c]));
      row.push_back(pct_text(mean_of(alone[r])) + " / " + pct_text(mean_of(clutter[r])));
      t.add(row);
    }
    s += "alone / in clutter, % of runs that picked the object\n\n" + t.str();
  }
  s += "\n## Why the trials aimed at each object failed\n\n";
  std::vector<std::string> header = {"object"};
  for (const auto& p : table.planners) header.push_back(p);
  trial::MdTable f(header, {});
  for (const auto& [object, cell] : table.objects) {
    std::vector<std::string> row = {object};
    for (const auto& planner : table.planners) {
      std::string text;
      for (const std::string& setting : kSettings) {
        const GradeTally* g = table.find(planner, object, setting);
        if (!g) continue;
        for (const auto& [outcome, n] : g->failures)
          text += (text.empty() ? "" : ", ") + setting + " " + outcome + " " + std::to_string(n);
      }
      // Runs that did not pick it and never aimed at it: no grasp of it was
      // planned (or another object's was always first).
      for (const std::string& setting : kSettings) {
        const GradeTally* g = table.find(planner, object, setting);
        if (g && g->never_aimed > 0)
          text += (text.empty() ? "" : ", ") + setting + " never aimed at in " + std::to_string(g->never_aimed) +
                  " run" + (g->never_aimed > 1 ? "s" : "");
      }
      row.push_back(text.empty() ? "—" : text);
    }
    f.add(row);
  }
  s += f.str();
  return s;
}

void add_grade_files(io::OutputSet& out, const trial::ReportProvenance& provenance, const GradeTable& table) {
  out.add("grade.md", grade_markdown(provenance, table));
  if (table.planners.empty()) return;
  const int per_row = std::min<int>(4, static_cast<int>(table.planners.size()));
  const int rows = (static_cast<int>(table.planners.size()) + per_row - 1) / per_row;
  for (const std::string& setting : kSettings) {
    std::vector<plot::Grid> panels;
    for (const std::string& planner : table.planners) {
      plot::Grid g;
      g.title = planner;
      g.columns = {"bar", "L", "dumbbell", "comb", "arc"};
      g.rows = {"easy", "narrow", "thin", "round", "heavy"};
      g.values = grid_values(table, planner, setting);
      panels.push_back(std::move(g));
    }
    const std::string title = setting == "alone"
                                  ? "Graded objects alone in the bin: % of resting poses picked (one trial each)"
                                  : "Graded objects in clutter in the bin: % of runs that picked the object";
    const std::string note = "across: shape complexity (parts 1, 2, 3, 6, 12); down: grasp difficulty "
                             "(models/graded/README.md); grey: no runs";
    const int width = 380 * per_row, height = 330 * rows + 40;
    out.add("plots/grade_" + setting + ".png",
            io::encode_png(plot::render_grids_image(panels, per_row, title, note, width, height)));
    out.add("plots/grade_" + setting + ".svg", plot::render_grids_svg(panels, per_row, title, note, width, height));
  }
}

}  // namespace binpick::bench
