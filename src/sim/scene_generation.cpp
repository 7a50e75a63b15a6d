// Scenes from a seed: which objects, where, and settled.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "binpick/objects/mesh.hpp"
#include "binpick/sim/trial_cell.hpp"
#include "core/rng.hpp"
#include "core/validate.hpp"

namespace binpick::sim {
namespace {

struct Footprint {
  double radius = 0.0;     ///< bounding sphere about the COM [m]
  double radius_xy = 0.0;  ///< in the natural pose, about the vertical through the COM [m]
  double lowest_z = 0.0;   ///< lowest point below the COM in the natural pose [m] (negative)
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();  ///< x, y bounds about the COM [m]
};

Footprint footprint(const objects::Catalog& catalog, const objects::CatalogEntry& e) {
  Footprint f;
  for (const auto& file : e.collision_files) {
    const objects::Mesh mesh = objects::read_obj((std::filesystem::path(catalog.folder) / file).string());
    for (const auto& v : mesh.vertices) {
      f.radius = std::max(f.radius, v.norm());
      f.radius_xy = std::max(f.radius_xy, v.head<2>().norm());
      f.lowest_z = std::min(f.lowest_z, v.z());
      f.lo = f.lo.cwiseMin(v.head<2>());
      f.hi = f.hi.cwiseMax(v.head<2>());
    }
  }
  return f;
}

// A uniformly random rotation (Shoemake's method).
Eigen::Quaterniond random_rotation(detail::Rng& rng) {
  const double u1 = rng.uniform(), u2 = 2 * M_PI * rng.uniform(), u3 = 2 * M_PI * rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
}

Eigen::Quaterniond yaw(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }

// The task-space of both environments, as their files have it: centred at
// (0.45, 0), 0.4 x 0.6 m (the bin's inner floor, the table's area).
Eigen::Vector2d half_extent(const std::string&) { return Eigen::Vector2d(0.2, 0.3); }
const Eigen::Vector2d kCentre(0.45, 0.0);
// How much nearer than their gap strict separated objects may settle (they
// are placed by their footprint rectangles, 2 mm larger than the meshes).
constexpr double kSettleSlack_m = 0.003;

struct Placed {
  Eigen::Vector3d p;
  double r;
};

// Where objects wait for their turn to be dropped: far from the cell and
// from each other, held still.
Eigen::Vector3d parking(std::size_t i) { return Eigen::Vector3d(4.0 + 0.8 * static_cast<double>(i), 4.0, 1.0); }

// A footprint rectangle in the plane: centre, unit axes, half extents.
struct Rect {
  Eigen::Vector2d c, u, v;
  double hu = 0, hv = 0;
};
Rect footprint_rect(const Footprint& f, const Eigen::Vector2d& com, double yaw_rad, double scale, double grow = 0.0) {
  Rect r;
  r.u = Eigen::Vector2d(std::cos(yaw_rad), std::sin(yaw_rad));
  r.v = Eigen::Vector2d(-r.u.y(), r.u.x());
  const Eigen::Vector2d mid = 0.5 * (f.lo + f.hi), half = 0.5 * (f.hi - f.lo);
  r.c = com + mid.x() * r.u + mid.y() * r.v;
  r.hu = scale * half.x() + 0.002 + grow;
  r.hv = scale * half.y() + 0.002 + grow;
  return r;
}
// Separating-axis test for two rectangles.
bool overlap(const Rect& a, const Rect& b) {
  const Eigen::Vector2d d = b.c - a.c;
  for (const Eigen::Vector2d& axis : {a.u, a.v, b.u, b.v}) {
    const double ra = a.hu * std::abs(a.u.dot(axis)) + a.hv * std::abs(a.v.dot(axis));
    const double rb = b.hu * std::abs(b.u.dot(axis)) + b.hv * std::abs(b.v.dot(axis));
    if (std::abs(d.dot(axis)) > ra + rb) return false;
  }
  return true;
}
bool inside(const Rect& r, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  for (int su = -1; su <= 1; su += 2)
    for (int sv = -1; sv <= 1; sv += 2) {
      const Eigen::Vector2d p = r.c + su * r.hu * r.u + sv * r.hv * r.v;
      if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) return false;
    }
  return true;
}

// Separated: natural pose, random yaw, footprints `min_gap` apart and
// `wall_gap` inside the task-space's edges. Strict: that or a SceneError.
// Crowded (the old rule): when they do not all fit, the gap is halved twice
// and then dropped, and then the footprints are shrunk in 4% steps (to
// 80%), so that in a full task-space objects touch now and then.
void place_separated(std::vector<ObjectPlacement>& objs, const std::vector<Footprint>& fp, const Eigen::Vector2d& half,
                     double min_gap, double wall_gap, bool strict, detail::Rng& rng) {
  const Eigen::Vector2d lo = kCentre - half + Eigen::Vector2d::Constant(wall_gap);
  const Eigen::Vector2d hi = kCentre + half - Eigen::Vector2d::Constant(wall_gap);
  // One try at placing them all, each footprint scaled and grown by half
  // the gap (inside the walls as it is).
  // The largest footprints first: the small ones fit the room left between
  // them, where placed last the large ones often find none.
  std::vector<std::size_t> order(objs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto area = [&](std::size_t i) { return (fp[i].hi - fp[i].lo).prod(); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area(a) > area(b); });
  auto place_all = [&](double scale, double gap) {
    std::vector<Rect> placed;
    for (const std::size_t i : order) {
      bool found = false;
      for (int tries = 0; tries < (strict ? 3000 : 400) && !found; ++tries) {
        const Eigen::Vector2d c(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
        const double yaw_rad = rng.uniform(0, 2 * M_PI);
        const Rect r = footprint_rect(fp[i], c, yaw_rad, scale, 0.5 * gap);
        if (!inside(footprint_rect(fp[i], c, yaw_rad, 1.0), lo, hi)) continue;
        found = true;
        for (const Rect& q : placed) found = found && !overlap(q, r);
        if (found) {
          placed.push_back(r);
          objs[i].position_m = Eigen::Vector3d(c.x(), c.y(), -fp[i].lowest_z + 0.003);
          objs[i].orientation = yaw(yaw_rad);
        }
      }
      if (!found) return false;
    }
    return true;
  };
  if (strict) {
    for (int round = 0; round < 50; ++round)
      if (place_all(1.0, min_gap)) return;
    std::ostringstream why;
    why << "cannot stand " << objs.size() << " objects " << std::lround(1000 * min_gap) << " mm apart and "
        << std::lround(1000 * wall_gap) << " mm inside the edges in the " << std::lround(200 * half.x()) << " x "
        << std::lround(200 * half.y()) << " cm task-space (50 tries; fewer objects, or separation: crowded)";
    throw SceneError(why.str());
  }
  if (min_gap > 0)
    for (const double gap : {min_gap, 0.5 * min_gap, 0.25 * min_gap})
      for (int round = 0; round < 4; ++round)
        if (place_all(1.0, gap)) return;
  for (double scale = 1.0; scale > 0.79; scale -= 0.04)
    for (int round = 0; round < 4; ++round)
      if (place_all(scale, 0.0)) return;
  throw SceneError("cannot stand " + std::to_string(objs.size()) + " objects apart in the task-space");
}

void set_free_pose(mjModel* m, mjData* d, int body, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  const int adr = m->jnt_qposadr[m->body_jntadr[body]];
  const int dof = m->jnt_dofadr[m->body_jntadr[body]];
  for (int k = 0; k < 3; ++k) d->qpos[adr + k] = p[k];
  d->qpos[adr + 3] = q.w();
  d->qpos[adr + 4] = q.x();
  d->qpos[adr + 5] = q.y();
  d->qpos[adr + 6] = q.z();
  for (int k = 0; k < 6; ++k) d->qvel[dof + k] = 0.0;
}

// Clutter: objects dropped in layers onto the pile, each layer a few
// objects at random xy that do not overlap (bounding spheres) and random
// orientations, from just above the pile so that nothing falls fast enough to
// pass through a thin object; the ones waiting are held at their parking
// places.
void drop_clutter(TrialCell& cell, const std::vector<Footprint>& fp, const Eigen::Vector2d& half,
                  const SceneGenConfig& config, detail::Rng& rng) {
  mjModel* m = cell.model();
  mjData* d = cell.data();
  const std::vector<int>& bodies = cell.object_bodies();
  std::vector<std::size_t> waiting(bodies.size());
  for (std::size_t i = 0; i < waiting.size(); ++i) waiting[i] = i;
  std::vector<char> dropped(bodies.size(), 0);
  while (!waiting.empty()) {
    double top = 0.0;  // the pile's top, from the dropped objects' bounding spheres
    for (std::size_t i = 0; i < bodies.size(); ++i)
      if (dropped[i]) top = std::max(top, d->xipos[3 * bodies[i] + 2] + 0.5 * fp[i].radius);
    std::vector<std::pair<Eigen::Vector2d, double>> layer;
    std::vector<std::size_t> next;
    for (std::size_t i : waiting) {
      const double r = fp[i].radius;
      const Eigen::Vector2d inset = config.drop_spread * (half - Eigen::Vector2d::Constant(r)).cwiseMax(0.3 * half);
      bool placed = false;
      for (int tries = 0; tries < 20 && !placed; ++tries) {
        const Eigen::Vector2d c(kCentre.x() + rng.uniform(-inset.x(), inset.x()),
                                kCentre.y() + rng.uniform(-inset.y(), inset.y()));
        placed = true;
        for (const auto& [q, rq] : layer) placed = placed && (q - c).norm() > r + rq + 0.005;
        if (placed) {
          layer.push_back({c, r});
          set_free_pose(m, d, bodies[i], Eigen::Vector3d(c.x(), c.y(), top + r + 0.01), random_rotation(rng));
          dropped[i] = 1;
        }
      }
      if (!placed) next.push_back(i);
    }
    waiting = next;
    // Let the layer fall and settle, holding the others where they wait.
    const double dt = m->opt.timestep;
    int calm = 0;
    // A layer only has to land before the next falls on it (0.6 s at most);
    // the whole pile settles at the end.
    for (double t = 0; t < std::min(0.6, config.settle_timeout_s) && calm < 50; t += dt) {
      cell.sim_arm().step();
      for (std::size_t i : waiting) set_free_pose(m, d, bodies[i], parking(i), Eigen::Quaterniond::Identity());
      calm = (t > 0.2 && cell.max_object_speed() < 4 * config.rest_speed_m_s) ? calm + 1 : 0;
    }
  }
}

}  // namespace

const char* to_string(Arrangement a) { return a == Arrangement::kClutter ? "clutter" : "separated"; }
const char* to_string(Separation s) { return s == Separation::kStrict ? "strict" : "crowded"; }

void SceneGenConfig::validate() const {
  if (environment != "bin" && environment != "table")
    throw std::invalid_argument("scene.environment must be 'bin' or 'table', got '" + environment + "'");
  detail::check_int_range("scene.objects", objects, 1, 60);
  detail::check_range("scene.rest_speed_m_s", rest_speed_m_s, 0.0, 1.0, true);
  detail::check_range("scene.settle_timeout_s", settle_timeout_s, 0.0, 60.0, true);
  detail::check_int_range("scene.max_redrops", max_redrops, 0, 20);
  detail::check_int_range("scene.max_tries", max_tries, 1, 100);
  detail::check_range("scene.drop_spread", drop_spread, 0.0, 1.0, true);
  detail::check_range("scene.min_gap_m", min_gap_m, 0.0, 0.1);
  detail::check_range("scene.wall_gap_m", wall_gap_m, 0.0, 0.1);
  detail::check_range("scene.max_middle_dimension_m", max_middle_dimension_m, 0.0, 10.0);
  detail::check_range("scene.min_smallest_dimension_m", min_smallest_dimension_m, 0.0, 10.0);
}

std::vector<const objects::CatalogEntry*> resolve_pool(const SceneGenConfig& config, const objects::Catalog& catalog) {
  std::vector<const objects::CatalogEntry*> pool;
  if (config.pool.empty()) {
    for (const auto& e : catalog.objects) pool.push_back(&e);
  } else {
    for (const auto& name : config.pool) {
      const objects::CatalogEntry* e = catalog.find(name);
      if (!e) throw std::invalid_argument("scene.pool: the catalogue " + catalog.folder + " has no object '" + name + "'");
      pool.push_back(e);
    }
  }
  if (config.max_middle_dimension_m > 0 || config.min_smallest_dimension_m > 0) {
    std::vector<const objects::CatalogEntry*> fit;
    for (const auto* e : pool) {
      Eigen::Vector3d d = e->dimensions_m;
      std::sort(d.data(), d.data() + 3);
      if ((config.max_middle_dimension_m <= 0 || d[1] <= config.max_middle_dimension_m) &&
          d[0] >= config.min_smallest_dimension_m)
        fit.push_back(e);
    }
    pool = fit;
  }
  return pool;
}

namespace {
std::unique_ptr<TrialCell> generate_once(const SceneGenConfig& config, const objects::Catalog& catalog,
                                         std::uint64_t seed, const TrialCellConfig& cell_config) {
  std::vector<const objects::CatalogEntry*> pool = resolve_pool(config, catalog);
  if (pool.empty()) throw std::invalid_argument("scene.pool: no objects to draw from");
  detail::Rng rng(detail::derive_seed(seed, 0x5ce));
  // Without repeats while the pool lasts (a seeded Fisher-Yates shuffle).
  std::vector<const objects::CatalogEntry*> order = pool;
  const std::size_t fixed_front = config.keep_first ? 1 : 0;
  for (std::size_t i = order.size(); i > fixed_front + 1; --i)
    std::swap(order[i - 1], order[fixed_front + rng.below(i - fixed_front)]);

  SceneSpec spec;
  spec.environment = config.environment;
  std::vector<Footprint> fp;
  for (int i = 0; i < config.objects; ++i) {
    const objects::CatalogEntry* e = order[static_cast<std::size_t>(i) % order.size()];
    char body[96];
    std::snprintf(body, sizeof body, "%s_%02d", e->name.c_str(), i);
    spec.objects.push_back({e->name, body, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()});
    fp.push_back(footprint(catalog, *e));
  }
  const Eigen::Vector2d half = half_extent(config.environment);
  if (config.arrangement == Arrangement::kClutter) {
    for (std::size_t i = 0; i < spec.objects.size(); ++i) spec.objects[i].position_m = parking(i);
  } else {
    place_separated(spec.objects, fp, half, config.min_gap_m, config.wall_gap_m,
                    config.separation == Separation::kStrict, rng);
  }

  TrialCellConfig cc = cell_config;
  cc.noise_seed = detail::derive_seed(seed, 0xca3);
  cc.sleep.enabled = false;  // objects are moved by hand while the scene is made
  auto cell = std::make_unique<TrialCell>(spec, catalog, cc);
  mjModel* m = cell->model();
  mjData* d = cell->data();

  if (config.arrangement == Arrangement::kClutter) drop_clutter(*cell, fp, half, config, rng);

  // Settle; drop again what left the task-space.
  for (int round = 0;; ++round) {
    cell->settle(config.rest_speed_m_s, config.settle_timeout_s);
    std::vector<std::size_t> out;
    const auto views = cell->objects();
    for (std::size_t i = 0; i < views.size(); ++i)
      if (!views[i].in_task_space) out.push_back(i);
    if (out.empty()) break;
    if (round >= config.max_redrops) {
      throw SceneError(std::to_string(out.size()) + " object(s) still outside the task-space after " +
                       std::to_string(config.max_redrops) + " drops, e.g. " + views[out.front()].name);
    }
    double top = 0.0;
    for (int b : cell->object_bodies()) top = std::max(top, d->xipos[3 * b + 2]);
    for (std::size_t i : out) {
      const double r = fp[i].radius;
      const Eigen::Vector3d p(kCentre.x() + rng.uniform(-0.3, 0.3) * half.x(),
                              kCentre.y() + rng.uniform(-0.3, 0.3) * half.y(), top + r + 0.05);
      top = p.z() + r;
      set_free_pose(m, d, cell->object_bodies()[i], p,
                    config.arrangement == Arrangement::kClutter ? random_rotation(rng) : yaw(rng.uniform(0, 2 * M_PI)));
    }
    mj_forward(m, d);
  }

  // Checks before a run.
  mj_forward(m, d);
  if (config.arrangement == Arrangement::kSeparated && config.separation == Separation::kStrict) {
    // Placed by their footprint rectangles (which hold the meshes); what
    // settling moved them is allowed up to kSettleSlack_m.
    const trial::SceneLayout sep = measure_separation(*cell);
    std::ostringstream why;
    why.setf(std::ios::fixed);
    why.precision(1);
    if (sep.min_gap_m < config.min_gap_m - kSettleSlack_m)
      why << "settled " << 1000 * sep.min_gap_m << " mm apart, under the " << 1000 * config.min_gap_m << " mm gap";
    else if (sep.min_wall_m < config.wall_gap_m - kSettleSlack_m)
      why << "settled " << 1000 * sep.min_wall_m << " mm from an edge, under the " << 1000 * config.wall_gap_m
          << " mm wall gap";
    if (!why.str().empty()) throw SceneError(why.str());
  }
  if (const std::string inside = cell->penetrations(0.005); !inside.empty())
    throw SceneError("objects start inside each other: " + inside);
  if (d->ncon > m->nconmax * 3 / 4)
    throw SceneError("the contact buffer is too small for the pile: " + std::to_string(d->ncon) + " contacts of " +
                     std::to_string(m->nconmax));
  if (const std::string f = cell->failure(); !f.empty()) throw SceneError("while settling: " + f);
  cell->set_sleep(cell_config.sleep);
  return cell;
}

}  // namespace
}  // namespace binpick::sim

namespace binpick::sim {

std::unique_ptr<TrialCell> generate_scene(const SceneGenConfig& config, const objects::Catalog& catalog,
                                          std::uint64_t seed, const TrialCellConfig& cell_config,
                                          std::string* retries) {
  config.validate();
  std::string failures;
  for (int k = 0; k < config.max_tries; ++k) {
    try {
      auto cell = generate_once(config, catalog, k == 0 ? seed : detail::derive_seed(seed, 0x7e7 + k), cell_config);
      if (retries) *retries = failures;
      return cell;
    } catch (const SceneError& e) {
      failures += (failures.empty() ? "" : "; ") + std::string("try ") + std::to_string(k + 1) + ": " + e.what();
    }
  }
  throw SceneError("no scene after " + std::to_string(config.max_tries) + " tries: " + failures);
}

std::unique_ptr<TrialCell> copy_scene(const TrialCell& scene, const TrialCellConfig& cell_config) {
  // As generate_once made it: its noise seed, no sleep while it was made.
  TrialCellConfig cc = cell_config;
  cc.noise_seed = scene.config().noise_seed;
  cc.sleep.enabled = false;
  auto cell = std::make_unique<TrialCell>(scene, cc);
  cell->set_sleep(cell_config.sleep);
  return cell;
}

}  // namespace binpick::sim

namespace binpick::sim {
namespace {

double segment_distance(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
  const cv::Point2d ab = b - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  const cv::Point2d d = p - (a + t * ab);
  return std::sqrt(d.dot(d));
}

// Whether an edge normal of `p` separates the convex polygons p and q (the
// separating axis theorem, in double: OpenCV 4.6's intersectConvexConvex
// writes past its buffer when rounding makes a hull look non-convex).
bool separated_by_an_edge_of(const std::vector<cv::Point2f>& p, const std::vector<cv::Point2f>& q) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    const cv::Point2d a = p[k], b = p[(k + 1) % p.size()];
    const cv::Point2d n(b.y - a.y, a.x - b.x);
    double p_lo = std::numeric_limits<double>::infinity(), p_hi = -p_lo, q_lo = p_lo, q_hi = -p_lo;
    for (const cv::Point2d v : p) p_lo = std::min(p_lo, n.dot(v)), p_hi = std::max(p_hi, n.dot(v));
    for (const cv::Point2d v : q) q_lo = std::min(q_lo, n.dot(v)), q_hi = std::max(q_hi, n.dot(v));
    if (p_hi < q_lo || q_hi < p_lo) return true;
  }
  return false;
}

// The distance between two convex polygons; 0 where they overlap.
double polygon_gap(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  if (!separated_by_an_edge_of(a, b) && !separated_by_an_edge_of(b, a)) return 0.0;
  double gap = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    const auto& p = pass ? b : a;
    const auto& q = pass ? a : b;
    for (const cv::Point2f& v : p)
      for (std::size_t k = 0; k < q.size(); ++k) gap = std::min(gap, segment_distance(v, q[k], q[(k + 1) % q.size()]));
  }
  return gap;
}

}  // namespace

trial::SceneLayout measure_separation(const TrialCell& cell) {
  const mjModel* m = cell.model();
  const mjData* d = cell.data();
  const std::vector<trial::ObjectView> views = cell.objects();
  std::vector<std::vector<cv::Point2f>> points(views.size());  // metres: float's 7 digits are 0.1 um here
  for (int g = 0; g < m->ngeom; ++g) {
    const int o = cell.geom_object(g);
    if (o < 0 || m->geom_type[g] != mjGEOM_MESH || !views[static_cast<std::size_t>(o)].in_task_space) continue;
    const int mesh = m->geom_dataid[g];
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
    const Eigen::Map<const Eigen::Vector3d> t(d->geom_xpos + 3 * g);
    for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
      const float* x = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
      const Eigen::Vector3d w = t + R * Eigen::Vector3d(x[0], x[1], x[2]);
      points[static_cast<std::size_t>(o)].emplace_back(static_cast<float>(w.x()), static_cast<float>(w.y()));
    }
  }
  std::vector<std::vector<cv::Point2f>> hulls;
  for (const auto& p : points) {
    if (p.empty()) continue;
    hulls.emplace_back();
    cv::convexHull(p, hulls.back());
  }
  trial::SceneLayout s;
  if (hulls.empty()) return s;
  const trial::Workspace& ws = cell.workspace();
  s.min_wall_m = std::numeric_limits<double>::infinity();
  for (const auto& h : hulls)
    for (const cv::Point2f& v : h) {
      const Eigen::Vector2d off = (Eigen::Vector2d(v.x, v.y) - ws.task_centre_m.head<2>()).cwiseAbs();
      s.min_wall_m = std::min(s.min_wall_m, (ws.task_half_extent_m - off).minCoeff());
    }
  if (hulls.size() < 2) return s;
  std::vector<double> nearest(hulls.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < hulls.size(); ++i)
    for (std::size_t j = i + 1; j < hulls.size(); ++j) {
      const double g = polygon_gap(hulls[i], hulls[j]);
      nearest[i] = std::min(nearest[i], g);
      nearest[j] = std::min(nearest[j], g);
    }
  std::sort(nearest.begin(), nearest.end());
  s.min_gap_m = nearest.front();
  const std::size_t n = nearest.size();
  s.median_gap_m = n % 2 ? nearest[n / 2] : 0.5 * (nearest[n / 2 - 1] + nearest[n / 2]);
  return s;
}

}  // namespace binpick::sim
