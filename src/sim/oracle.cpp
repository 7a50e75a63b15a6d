#include "binpick/sim/oracle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <string>

#include "binpick/core/planner.hpp"
#include "core/validate.hpp"

namespace binpick::sim {
namespace {

using Vec2 = Eigen::Vector2d;

// Points on a circle of radius r at height z (local frame), n of them.
void ring(std::vector<Eigen::Vector3d>& out, double r, double z, int n = 24) {
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    out.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
}

// Points whose convex hull is the geom (exactly for meshes, which MuJoCo
// 2.2.2 collides as their convex hulls, and boxes; inscribed polygons of 24
// sides for round shapes). Empty for planes and height fields.
std::vector<Eigen::Vector3d> geom_points(const mjModel* m, int g) {
  std::vector<Eigen::Vector3d> p;
  const mjtNum* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[g];
      const int adr = m->mesh_vertadr[mesh];
      for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
        const float* x = m->mesh_vert + 3 * (adr + v);
        p.emplace_back(x[0], x[1], x[2]);
      }
      break;
    }
    case mjGEOM_BOX:
      for (int i = 0; i < 8; ++i)
        p.emplace_back((i & 1 ? 1 : -1) * s[0], (i & 2 ? 1 : -1) * s[1], (i & 4 ? 1 : -1) * s[2]);
      break;
    case mjGEOM_CYLINDER:
      ring(p, s[0], -s[1]);
      ring(p, s[0], s[1]);
      break;
    case mjGEOM_CAPSULE:
    case mjGEOM_SPHERE:
    case mjGEOM_ELLIPSOID: {
      // Rings of a sphere (split at the capsule's half length), scaled for
      // an ellipsoid.
      const bool capsule = m->geom_type[g] == mjGEOM_CAPSULE;
      const double half = capsule ? s[1] : 0.0;
      const Eigen::Vector3d scale = m->geom_type[g] == mjGEOM_ELLIPSOID ? Eigen::Vector3d(s[0], s[1], s[2])
                                                                        : Eigen::Vector3d::Constant(s[0]);
      for (int k = -3; k <= 3; ++k) {
        const double phi = k * M_PI / 6.0;
        const double offset = k < 0 ? -half : k > 0 ? half : 0.0;
        std::vector<Eigen::Vector3d> r;
        if (k == -3 || k == 3) r.emplace_back(0, 0, std::sin(phi));
        else ring(r, std::cos(phi), std::sin(phi));
        for (auto& x : r) p.push_back(x.cwiseProduct(scale) + Eigen::Vector3d(0, 0, offset));
        if (capsule && k == 0) {
          ring(p, s[0], -half);
          ring(p, s[0], half);
        }
      }
      break;
    }
    default:
      break;
  }
  return p;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain: the convex hull, counter-clockwise.
std::vector<Vec2> hull_2d(std::vector<Vec2> p) {
  if (p.size() < 3) return p;
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// The part of a convex solid (the hull of `points`) at or above z0, seen
// from above: the hull of its points above z0 and of where the segments
// between its points cross z0 (every such segment lies inside the solid, and
// the solid's edges are among them).
std::vector<Vec2> footprint_above(const std::vector<Eigen::Vector3d>& points, double z0) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& a = points[i];
    if (a.z() >= z0) out.push_back(a.head<2>());
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const Eigen::Vector3d& b = points[j];
      if ((a.z() < z0) == (b.z() < z0)) continue;
      const double t = (z0 - a.z()) / (b.z() - a.z());
      out.push_back((a + t * (b - a)).head<2>());
    }
  }
  return hull_2d(std::move(out));
}

// The cross-section of a convex solid (the hull of `points`) at height z0,
// seen from above: the hull of where the segments between its points cross
// z0 (the solid's edges are among them).
std::vector<Vec2> section_at(const std::vector<Eigen::Vector3d>& points, double z0) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const Eigen::Vector3d& a = points[i];
      const Eigen::Vector3d& b = points[j];
      if ((a.z() < z0) == (b.z() < z0)) continue;
      const double t = (z0 - a.z()) / (b.z() - a.z());
      out.push_back((a + t * (b - a)).head<2>());
    }
  return hull_2d(std::move(out));
}

// An oriented rectangle in the plane: centre, unit axis u (and its normal),
// half extents.
struct Rect {
  Vec2 centre;
  Vec2 u;
  double half_u = 0.0;
  double half_v = 0.0;
};

// Whether a convex polygon (counter-clockwise, or fewer than 3 points) and a
// rectangle overlap: no separating axis among the rectangle's two and the
// polygon's edge normals.
bool overlaps(const std::vector<Vec2>& poly, const Rect& r) {
  if (poly.empty()) return false;
  const Vec2 v(-r.u.y(), r.u.x());
  auto separated_on = [&](const Vec2& axis, double rect_half) {
    const double c = axis.dot(r.centre);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec2& p : poly) {
      const double d = axis.dot(p);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    return hi < c - rect_half || lo > c + rect_half;
  };
  if (separated_on(r.u, r.half_u) || separated_on(v, r.half_v)) return false;
  for (std::size_t i = 0; poly.size() >= 2 && i < poly.size(); ++i) {
    const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
    if (e.norm() < 1e-12) continue;
    const Vec2 n = Vec2(-e.y(), e.x()).normalized();
    const double rect_half = r.half_u * std::abs(n.dot(r.u)) + r.half_v * std::abs(n.dot(v));
    if (separated_on(n, rect_half)) return false;
  }
  return true;
}

// Where the line {p : v.p = c} (v normal to u) crosses a convex polygon
// (counter-clockwise): the interval of u.p over the crossing; none where it
// misses.
std::optional<Vec2> slice(const std::vector<Vec2>& poly, const Vec2& u, double c) {
  const Vec2 v(-u.y(), u.x());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; poly.size() >= 3 && i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const double da = v.dot(a) - c, db = v.dot(b) - c;
    if ((da < 0) == (db < 0) && da != 0) continue;
    const double t = da == db ? 0.0 : da / (da - db);
    const double s = u.dot(a + t * (b - a));
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  if (!(lo <= hi)) return std::nullopt;
  return Vec2(lo, hi);
}

// An offset grasp keeps the object at least this share of its width at the
// centre of mass between the pads.
constexpr double kOffsetWidthShare = 0.9;

}  // namespace

void OracleConfig::validate() const {
  using detail::check_range;
  check_range("oracle.stroke_m", stroke_m, 0.0, 0.3, true);
  check_range("oracle.side_margin_m", side_margin_m, 0.0, 0.05);
  check_range("oracle.finger_outer_m", finger_outer_m, 0.5 * stroke_m, 0.5, true);
  check_range("oracle.finger_half_width_m", finger_half_width_m, 0.0, 0.1, true);
  check_range("oracle.tip_below_tcp_m", tip_below_tcp_m, 0.0, 0.1);
  check_range("oracle.palm_above_tip_m", palm_above_tip_m, 0.0, 0.5, true);
  check_range("oracle.palm_half_x_m", palm_half_x_m, 0.0, 0.3, true);
  check_range("oracle.palm_half_y_m", palm_half_y_m, 0.0, 0.3, true);
  check_range("oracle.coupling_above_tip_m", coupling_above_tip_m, 0.0, 0.5, true);
  check_range("oracle.coupling_radius_m", coupling_radius_m, 0.0, 0.3, true);
  check_range("oracle.opening_margin_m", opening_margin_m, 0.0, 0.1);
  check_range("oracle.clearance_m", clearance_m, 0.0, 0.05);
  check_range("oracle.pad_friction", pad_friction, 0.0, 3.0);
  check_range("oracle.grip_force_n", grip_force_n, 0.0, 300.0, true);
  check_range("oracle.floor_clearance_m", floor_clearance_m, 0.0, 0.1);
  check_range("oracle.min_finger_depth_m", min_finger_depth_m, 0.0, 0.1);
  check_range("oracle.wall_clearance_m", wall_clearance_m, 0.0, 0.1);
  check_range("oracle.max_offset_m", max_offset_m, 0.0, 0.1);
  check_range("oracle.offset_step_m", offset_step_m, 0.0, 0.05, true);
  detail::check_int_range("oracle.angles", angles, 4, 360);
}

double tcp_z_for_pads_at(double centre_z, double top, double deepest, double floor_z, const OracleConfig& config) {
  return std::max(std::clamp(centre_z + config.tip_below_tcp_m, top - deepest, top - config.min_finger_depth_m),
                  floor_z + config.floor_clearance_m);
}

CentreOfMassPads::CentreOfMassPads(const TrialCell& cell, const OracleConfig& config, trial::GraspPlanner* inner)
    : cell_(cell), config_(config), inner_(inner) {
  config_.validate();
}

PlanResult CentreOfMassPads::plan(const PlanConfig& config, const trial::DepthFrame& frame, std::uint64_t seed) {
  PlanResult result = inner_ ? inner_->plan(config, frame, seed)
                             : binpick::plan(config, PlanInput{frame.depth, frame.camera, frame.roi}, seed);
  const mjModel* m = cell_.model();
  const mjData* d = cell_.data();
  const std::vector<trial::ObjectView> objects = cell_.objects();
  const double deepest = std::max(config_.min_finger_depth_m, config.gripper.max_finger_depth_m);
  for (Grasp& g : result.grasps) {
    const std::string name = cell_.object_near(g.centre_world_m);
    const auto it = std::find_if(objects.begin(), objects.end(), [&](const trial::ObjectView& v) { return v.name == name; });
    if (it == objects.end() || !std::isfinite(it->position_m.z())) continue;
    const int object = static_cast<int>(it - objects.begin());
    // The pads at the centre of mass's height, but no deeper than the
    // fingers are free as the planner measured them (GDI's own depth, at
    // least the attempt's minimum): the oracle too goes shallower where
    // its fingers would meet something.
    const double top = g.centre_world_m.z();
    const double at_centre = top - tcp_z_for_pads_at(it->position_m.z(), top, deepest, cell_.workspace().floor_z_m, config_);
    g.finger_depth_m = std::min(at_centre, std::max(g.finger_depth_m, config_.min_finger_depth_m));
    // The opening: the object's extent along the closing line through the
    // palm point, above the fingertips, both ways from the palm point (the
    // fingers open about it); the attempt adds its margin.
    const Vec2 u = g.closing_world.head<2>().normalized();
    const Vec2 v(-u.y(), u.x());
    const Vec2 c = g.centre_world_m.head<2>();
    const double tip_z = top - g.finger_depth_m - config_.tip_below_tcp_m;
    double reach = 0.0;  // the farthest the object reaches from the palm point along u
    bool seen = false;
    for (int geom = 0; geom < m->ngeom; ++geom) {
      if (cell_.geom_object(geom) != object) continue;
      const std::vector<Eigen::Vector3d> local = geom_points(m, geom);
      const Eigen::Map<const Eigen::Vector3d> pos(d->geom_xpos + 3 * geom);
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * geom);
      std::vector<Eigen::Vector3d> world;
      for (const auto& p : local) world.push_back(pos + R * p);
      for (double z = std::max(tip_z, cell_.workspace().floor_z_m); z <= top + 1e-9; z += 0.005) {
        if (const auto w = slice(section_at(world, z), u, v.dot(c))) {
          reach = std::max({reach, (*w)(1) - u.dot(c), u.dot(c) - (*w)(0)});
          seen = true;
        }
      }
    }
    if (seen) g.opening_m = 2.0 * reach;
  }
  return result;
}

OraclePlanner::OraclePlanner(const TrialCell& cell, const OracleConfig& config) : cell_(cell), config_(config) {
  config_.validate();
  const mjModel* m = cell.model();
  for (int g = 0; g < m->ngeom; ++g) {
    if (cell.robot_geom(g) || (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0)) continue;
    Shape s;
    s.geom = g;
    s.object = cell.geom_object(g);
    s.local = geom_points(m, g);
    if (!s.local.empty()) shapes_.push_back(std::move(s));
  }
}

PlanResult OraclePlanner::plan(const PlanConfig& config, const trial::DepthFrame& frame, std::uint64_t) {
  config.validate();
  const mjModel* m = cell_.model();
  const mjData* d = cell_.data();
  const trial::Workspace& ws = cell_.workspace();
  const std::vector<trial::ObjectView> views = cell_.objects();
  const std::vector<int>& bodies = cell_.object_bodies();

  // Every shape in the world, and each object's points.
  std::vector<std::vector<Eigen::Vector3d>> world(shapes_.size());
  std::vector<std::vector<Eigen::Vector3d>> object_points(bodies.size());
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const Shape& s = shapes_[i];
    const Eigen::Map<const Eigen::Vector3d> pos(d->geom_xpos + 3 * s.geom);
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * s.geom);
    for (const auto& p : s.local) world[i].push_back(pos + R * p);
    if (s.object >= 0)
      object_points[static_cast<std::size_t>(s.object)].insert(object_points[static_cast<std::size_t>(s.object)].end(),
                                                               world[i].begin(), world[i].end());
  }

  // Objects in the task-space, highest top first.
  struct Target {
    int index;
    double top;
  };
  std::vector<Target> targets;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (!views[i].in_task_space || object_points[i].empty()) continue;
    double top = -std::numeric_limits<double>::infinity();
    for (const auto& p : object_points[i]) top = std::max(top, p.z());
    targets.push_back({static_cast<int>(i), top});
  }
  std::stable_sort(targets.begin(), targets.end(), [](const Target& a, const Target& b) { return a.top > b.top; });

  PlanResult result;
  result.counts.sampled = static_cast<int>(targets.size());
  if (targets.empty()) {
    result.status = PlanStatus::kNothingAboveBackground;
    result.reason = "oracle: no object in the task-space";
    return result;
  }
  const double max_span = config_.stroke_m - 2.0 * config_.side_margin_m;
  const double g = config_.clearance_m;
  int too_wide = 0, blocked = 0;
  std::string blocked_text;  // the first few blocked objects and what blocks their narrowest grasp
  // Each shape's reach in the plane, to skip the far ones.
  std::vector<Vec2> shape_centre(world.size());
  std::vector<double> shape_radius(world.size(), 0.0), shape_top(world.size(), -1e9);
  for (std::size_t i = 0; i < world.size(); ++i) {
    Vec2 c = Vec2::Zero();
    for (const auto& p : world[i]) c += p.head<2>();
    c /= static_cast<double>(world[i].size());
    shape_centre[i] = c;
    for (const auto& p : world[i]) {
      shape_radius[i] = std::max(shape_radius[i], (p.head<2>() - c).norm());
      shape_top[i] = std::max(shape_top[i], p.z());
    }
  }
  const double reach = std::hypot(config_.finger_outer_m, config_.finger_half_width_m) +
                       std::max(config_.coupling_radius_m, std::hypot(config_.palm_half_x_m, config_.palm_half_y_m)) + g;

  // The fingertips go at most this far below an object's top.
  const double deepest = std::max(config_.min_finger_depth_m, config.gripper.max_finger_depth_m);

  // Each shape's footprint above a height, the height rounded down to the
  // millimetre (a footprint only grows downwards: rounding errs on the safe
  // side), computed once per plan: the grasps tried share a few heights.
  std::map<std::pair<std::size_t, long>, std::vector<Vec2>> footprints;
  auto footprint = [&](std::size_t i, double z) -> const std::vector<Vec2>& {
    const long mm = static_cast<long>(std::floor(z * 1000.0));
    auto it = footprints.find({i, mm});
    if (it == footprints.end())
      it = footprints.emplace(std::make_pair(i, mm), footprint_above(world[i], static_cast<double>(mm) / 1000.0)).first;
    return it->second;
  };

  // A grasp of the target across a closing direction, with what blocks it.
  struct Try {
    Grasp grasp;
    std::string blocker;  // empty: free
    bool by_cell = false;  // blocked by the bin or the table, which no finger pushes aside
  };
  // `shallow` in [0, 1]: from the centre-of-mass depth (0) to the shallowest
  // the attempt allows (1), for when the neighbours leave no room lower down.
  // `along`: the grasp's offset from the centre of mass along the object
  // (across the closing direction), `mid` its centre along the closing one.
  bool leaning = false;  // a grasp of the current target refused for its sides' slope at the pads
  auto try_grasp = [&](const Target& t, double angle, double span, double mid, double along, double shallow,
                       Try& out) -> bool {
    const int b = bodies[static_cast<std::size_t>(t.index)];
    const Vec2 com(d->xipos[3 * b], d->xipos[3 * b + 1]);
    const Vec2 u(std::cos(angle), std::sin(angle));
    const Vec2 v(-u.y(), u.x());
    const Vec2 centre = mid * u + (v.dot(com) + along) * v;
    // The object's top between the fingers (a long object leaning on
    // something is lower at its middle than at its end): rays straight down
    // on a grid over the region the fingers close on.
    double top = -std::numeric_limits<double>::infinity();
    for (int i = -2; i <= 2; ++i) {
      for (int j = -1; j <= 1; ++j) {
        const Vec2 q = centre + (0.5 * span * i / 2.0) * u + (config_.finger_half_width_m * j) * v;
        const Eigen::Vector3d from(q.x(), q.y(), t.top + 0.1);
        for (std::size_t k = 0; k < shapes_.size(); ++k) {
          if (shapes_[k].object == t.index) top = std::max(top, cell_.surface_below(shapes_[k].geom, from));
        }
      }
    }
    if (!std::isfinite(top)) return false;  // nothing of it between the fingers
    // How deep the TCP goes: the pads (centred about tip_below_tcp_m above
    // the TCP) at the height of the centre of mass, so that they close on
    // the object's middle rather than under a round object's equator; within
    // the fingers' reach below the top and never nearer the floor than the
    // attempt allows.
    const double com_z = config_.pads_at_centre_of_mass
                             ? tcp_z_for_pads_at(d->xipos[3 * b + 2], top, deepest, ws.floor_z_m, config_)
                             : std::max(top - deepest, ws.floor_z_m + config_.floor_clearance_m);
    const double tcp_z = com_z + shallow * std::max(0.0, top - config_.min_finger_depth_m - com_z);
    const double tip_z = tcp_z - config_.tip_below_tcp_m;

    // What the fingers (as they will be opened: their inner faces at half
    // the opening, each as thick as when fully open), the palm and the
    // coupling sweep on the way down, against every shape above them.
    const double inner =
        0.5 * (config_.open_fully ? config_.stroke_m : std::min(config_.stroke_m, span + config_.opening_margin_m));
    const double thickness = config_.finger_outer_m - 0.5 * config_.stroke_m;
    const double finger_mid = inner + 0.5 * thickness;
    const Rect fingers[2] = {{centre + finger_mid * u, u, 0.5 * thickness + g, config_.finger_half_width_m + g},
                             {centre - finger_mid * u, u, 0.5 * thickness + g, config_.finger_half_width_m + g}};
    const Rect palm{centre, u, config_.palm_half_x_m + g, config_.palm_half_y_m + g};
    const Rect coupling{centre, u, config_.coupling_radius_m + g, config_.coupling_radius_m + g};
    out.blocker.clear();
    out.by_cell = false;
    for (std::size_t i = 0; out.blocker.empty() && i < world.size(); ++i) {
      // A shape the fingertips pass over by less than the clearance is in the way;
      // the floor (the bin's or the table's top) only under them, as the
      // attempt's floor rule already keeps them floor_clearance_m above it.
      const double gi = shapes_[i].object < 0 && shape_top[i] <= ws.floor_z_m + 1e-3 ? 0.0 : g;
      if (shape_top[i] < tip_z - gi || (shape_centre[i] - centre).norm() > shape_radius[i] + reach) continue;
      const auto& tips = footprint(i, tip_z - gi);
      const bool finger = overlaps(tips, fingers[0]) || overlaps(tips, fingers[1]);
      if (finger || overlaps(footprint(i, tip_z + config_.palm_above_tip_m), palm) ||
          overlaps(footprint(i, tip_z + config_.coupling_above_tip_m), coupling)) {
        const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[shapes_[i].geom]);
        out.blocker = std::string(finger ? "a finger" : "the palm or the coupling") + " on " + (body ? body : "the cell");
        out.by_cell = shapes_[i].object < 0;
      }
    }
    // The attempt refuses a grasp below the rim whose fingers come nearer
    // the walls than its clearance (trial::footprint_clear, with the
    // fingers' outer faces): so does the oracle, for the fingers' corners.
    if (out.blocker.empty() && ws.walls && tip_z < ws.floor_z_m + ws.wall_height_m + config_.wall_clearance_m) {
      const Vec2 lo = ws.task_centre_m.head<2>() - ws.task_half_extent_m + Vec2::Constant(config_.wall_clearance_m);
      const Vec2 hi = ws.task_centre_m.head<2>() + ws.task_half_extent_m - Vec2::Constant(config_.wall_clearance_m);
      for (const Rect& f : fingers) {
        const Vec2 fv(-f.u.y(), f.u.x());
        for (const double su : {-1.0, 1.0})
          for (const double sv : {-1.0, 1.0}) {
            const Vec2 corner = f.centre + su * f.half_u * f.u + sv * f.half_v * fv;
            if ((corner.array() < lo.array()).any() || (corner.array() > hi.array()).any()) {
              out.blocker = "a finger within the attempt's wall clearance";
              out.by_cell = true;
            }
          }
      }
    }

    // The pads squeeze an object whose sides lean inwards where they touch
    // (above a ball's equator, on the upper faces of a box lying on its edge)
    // down and out of the fingers, unless the pads' friction holds: the
    // sides' slope at the fingertips, tan = half the width's growth per
    // height along the closing line, at most the pads' friction less what
    // the weight takes (m g / 2 squeeze).
    if (out.blocker.empty()) {  // a free grasp (the check is costly; a blocked one is a push at best)
      auto width_at = [&](double z) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (std::size_t k = 0; k < shapes_.size(); ++k) {
          if (shapes_[k].object != t.index) continue;
          if (const auto w = slice(section_at(world[k], z), u, v.dot(centre))) {
            lo = std::min(lo, (*w)(0));
            hi = std::max(hi, (*w)(1));
          }
        }
        return hi > lo ? hi - lo : 0.0;
      };
      const double dz = 0.003;
      const double slope = (width_at(tip_z - dz) - width_at(tip_z + dz)) / (4.0 * dz);
      const double weight_share = m->body_mass[b] * 9.81 / (2.0 * config_.grip_force_n);
      if (slope > config_.pad_friction - weight_share) {
        leaning = true;
        return false;
      }
    }
    Grasp& grasp = out.grasp;
    grasp = Grasp{};
    grasp.score = t.top;
    grasp.centre_world_m = Eigen::Vector3d(centre.x(), centre.y(), top);
    grasp.approach_world = -Eigen::Vector3d::UnitZ();
    grasp.closing_world = Eigen::Vector3d(u.x(), u.y(), 0.0);
    grasp.X_world_grasp.linear().col(0) = grasp.closing_world;
    grasp.X_world_grasp.linear().col(2) = grasp.approach_world;
    grasp.X_world_grasp.linear().col(1) = grasp.approach_world.cross(grasp.closing_world);
    grasp.X_world_grasp.translation() = grasp.centre_world_m;
    grasp.opening_m = span;
    grasp.finger_depth_m = top - tcp_z;
    // Where it is in the image, for logs and pictures.
    const Eigen::Isometry3d X_CW = frame.camera.X_world_camera.inverse();
    grasp.centre_camera_m = X_CW * grasp.centre_world_m;
    grasp.approach_camera = X_CW.linear() * grasp.approach_world;
    grasp.closing_camera = X_CW.linear() * grasp.closing_world;
    if (grasp.centre_camera_m.z() > 0) {
      const Intrinsics& K = frame.camera.intrinsics;
      grasp.centre_px = project(K, grasp.centre_camera_m);
      const cv::Point2d tip = project(K, grasp.centre_camera_m + 0.01 * grasp.closing_camera);
      grasp.theta_rad = std::fmod(std::atan2(tip.y - grasp.centre_px.y, tip.x - grasp.centre_px.x) + 2.0 * M_PI, M_PI);
      grasp.opening_px = metres_to_pixels(K, grasp.opening_m, grasp.centre_camera_m.z());
    }
    return true;
  };

  std::vector<Grasp> fallback;  // the narrowest grasp of each blocked object
  for (const Target& t : targets) {
    // What must pass between the open fingers is the object above the
    // fingertips, not all of it (a tilted box is wider at its foot): its
    // parts' footprints above the lowest the tips go. Where the object's top
    // between the fingers is lower than its top, the tips go lower, and the
    // footprint check in try_grasp sees what meets the fingers there.
    const double clip_z = std::max(t.top - deepest, ws.floor_z_m + config_.floor_clearance_m) - config_.tip_below_tcp_m;
    std::vector<Vec2> pts;
    for (std::size_t k = 0; k < shapes_.size(); ++k) {
      if (shapes_[k].object != t.index) continue;
      const std::vector<Vec2> f = footprint_above(world[k], clip_z);
      pts.insert(pts.end(), f.begin(), f.end());
    }
    // The closing directions the stroke can hold, narrowest extent first.
    struct Candidate {
      double span, angle, mid;
    };
    // Directions: config_.angles over half a turn, and across each edge of
    // the footprint's hull, where the narrowest extent of a convex outline
    // lies (a 220 x 70 mm pack is 79.5 mm across 2.5 degrees off its edge).
    std::vector<double> angles;
    for (int k = 0; k < config_.angles; ++k) angles.push_back(M_PI * k / config_.angles);
    const std::vector<Vec2> hull = hull_2d(pts);
    for (std::size_t k = 0; hull.size() >= 3 && k < hull.size(); ++k) {
      const Vec2 e = hull[(k + 1) % hull.size()] - hull[k];
      if (e.norm() > 1e-4) angles.push_back(std::fmod(std::atan2(e.x(), -e.y()) + 2.0 * M_PI, M_PI));
    }
    std::vector<Candidate> candidates;
    for (const double a : angles) {
      const Vec2 u(std::cos(a), std::sin(a));
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const auto& p : pts) {
        const double s = u.dot(p);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
      if (hi - lo <= max_span) candidates.push_back({hi - lo, a, 0.5 * (lo + hi)});
    }
    if (candidates.empty()) {
      ++too_wide;
      continue;
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& x, const Candidate& y) { return x.span < y.span; });
    bool found = false;
    leaning = false;
    Try first, attempt;
    bool have_first = false;
    // Every direction with the pads at the centre of mass first, then
    // shallower: a grasp of the object's top is less secure than one of its
    // middle, but it is a grasp where the neighbours leave no room lower down.
    // In each direction the centre of mass first, then along the object
    // away from it where a neighbour or a wall is in the way (see
    // OracleConfig::max_offset_m).
    const int b = bodies[static_cast<std::size_t>(t.index)];
    const Vec2 com(d->xipos[3 * b], d->xipos[3 * b + 1]);
    const int steps = static_cast<int>(std::floor(config_.max_offset_m / config_.offset_step_m + 1e-9));
    for (const double shallow : {0.0, 0.5, 1.0}) {
      if (shallow > 0.0 && !config_.shallower) break;
      for (const Candidate& c : candidates) {
        const Vec2 u(std::cos(c.angle), std::sin(c.angle));
        const Vec2 v(-u.y(), u.x());
        const std::optional<Vec2> at_com = slice(hull, u, v.dot(com));
        const double w0 = at_com ? (*at_com)(1) - (*at_com)(0) : c.span;  // its width at the centre of mass
        for (int k = 0; k <= 2 * steps && !found; ++k) {
          const double along = (k % 2 ? 1.0 : -1.0) * ((k + 1) / 2) * config_.offset_step_m;
          double mid = c.mid;
          if (k > 0) {
            // The pads' whole width on the object, and the object as wide
            // there as at the centre of mass (parallel sides, not a round
            // object's flank).
            const double vc = v.dot(com) + along;
            const std::optional<Vec2> here = slice(hull, u, vc);
            const std::optional<Vec2> lo = slice(hull, u, vc - config_.finger_half_width_m);
            const std::optional<Vec2> hi = slice(hull, u, vc + config_.finger_half_width_m);
            const auto wide = [&](const std::optional<Vec2>& s) {
              return s && (*s)(1) - (*s)(0) >= kOffsetWidthShare * w0;
            };
            if (!wide(here) || !wide(lo) || !wide(hi)) continue;
            mid = 0.5 * ((*here)(0) + (*here)(1));
          }
          if (!try_grasp(t, c.angle, c.span, mid, along, shallow, attempt)) continue;
          if (!have_first) {
            first = attempt;
            have_first = true;
          }
          found = attempt.blocker.empty();
        }
        if (found) break;
      }
      if (found) break;
    }
    if (found) {
      result.grasps.push_back(attempt.grasp);
      if (static_cast<int>(result.grasps.size()) >= config.top_n) break;
      continue;
    }
    ++blocked;
    if (blocked <= 3) {
      const char* name = mj_id2name(m, mjOBJ_BODY, bodies[static_cast<std::size_t>(t.index)]);
      blocked_text += std::string(blocked > 1 ? "; " : "") + (name ? name : "?") + ": " +
                      (have_first ? first.blocker
                       : leaning  ? std::string("its sides lean in at the pads more than their friction holds")
                                  : std::string("not between the fingers"));
    }
    if (have_first && config_.offer_blocked && !first.by_cell) {
      fallback.push_back(first.grasp);
      fallback.back().push = true;
    }
  }
  const bool any_free = !result.grasps.empty();
  // After the free grasps, the narrowest grasps of the objects blocked by a
  // neighbour, highest first: a finger may push it aside, as on a real cell.
  for (const Grasp& f : fallback) {
    if (static_cast<int>(result.grasps.size()) >= config.top_n) break;
    result.grasps.push_back(f);
  }
  for (std::size_t i = 0; i < result.grasps.size(); ++i) result.grasps[i].rank = static_cast<int>(i) + 1;
  result.counts.candidates = static_cast<int>(targets.size());
  result.counts.rejected_candidates = too_wide + blocked;
  if (result.grasps.empty()) {
    char why[160];
    std::snprintf(why, sizeof why,
                  "oracle: no free grasp on any of the %zu objects (%d wider than the stroke allows, %d blocked)",
                  targets.size(), too_wide, blocked);
    result.status = PlanStatus::kEverythingFiltered;
    result.reason = why + (blocked_text.empty() ? "" : ": " + blocked_text);
    return result;
  }
  result.status = PlanStatus::kOk;
  result.reason = any_free ? "oracle: " + std::to_string(result.grasps.size()) + " grasp(s), highest object first"
                           : "oracle: every object is blocked; trying the narrowest grasps (" + blocked_text + ")";
  return result;
}

}  // namespace binpick::sim
