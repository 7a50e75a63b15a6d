// make_objects: writes the built-in object library under <root>/models/objects/:
// 50 objects (visual.obj, collision_NN.obj, convex parts) and catalog.yaml.
// Deterministic: no randomness; the same build writes the same bytes.
//
//   cmake --build build --target make_objects && build/tools/make_objects .
//
// Shapes come from parametric builders (bevelled box, lathe, hollow lathe,
// ring, swept tube, compounds). Each collision part is the convex hull of its
// part's points; parts overlap ~1 mm where they meet. Mass is the real item's;
// volume and inertia come from the visual mesh at density = mass / volume.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "binpick/objects/catalog.hpp"
#include "binpick/objects/mesh.hpp"

namespace bo = binpick::objects;
using Eigen::Vector3d;
using Points = std::vector<Vector3d>;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kOverlap = 0.001;  // parts overlap this much where they meet

struct Shape {
  bo::Mesh visual;            // may be several closed pieces
  std::vector<Points> parts;  // each becomes one convex hull
};

void append(bo::Mesh& to, const bo::Mesh& from) {
  const int base = static_cast<int>(to.vertices.size());
  for (const auto& v : from.vertices) to.vertices.push_back(v);
  for (const auto& t : from.triangles) to.triangles.emplace_back(t[0] + base, t[1] + base, t[2] + base);
}

void add(Shape& to, const Shape& from) {
  append(to.visual, from.visual);
  for (const auto& p : from.parts) to.parts.push_back(p);
}

Shape transformed(Shape s, const std::function<Vector3d(const Vector3d&)>& f) {
  for (auto& v : s.visual.vertices) v = f(v);
  for (auto& p : s.parts)
    for (auto& v : p) v = f(v);
  return s;
}
Shape moved(Shape s, const Vector3d& d) {
  return transformed(std::move(s), [&](const Vector3d& v) { return Vector3d(v + d); });
}
Shape rotated(Shape s, const Vector3d& axis, double angle) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return transformed(std::move(s), [&](const Vector3d& v) { return Vector3d(r * v); });
}
Shape scaled(Shape s, const Vector3d& k) {
  return transformed(std::move(s), [&](const Vector3d& v) { return Vector3d(v.cwiseProduct(k)); });
}
// Lying along x: the lathe's z axis becomes +x, kept resting at z >= 0.
Shape lying(Shape s) { return rotated(std::move(s), Vector3d::UnitY(), kPi / 2); }

Shape hull_shape(const Points& pts) {
  Shape s;
  s.visual = bo::convex_hull(pts);
  s.parts.push_back(pts);
  return s;
}

// Box [0,sx] x [-sy/2,sy/2] x ... centred in x and y, z from 0 to sz, with
// bevelled edges.
Shape box(double sx, double sy, double sz, double bevel) {
  Points p;
  const double hx = sx / 2, hy = sy / 2, hz = sz / 2;
  bevel = std::min({bevel, hx * 0.9, hy * 0.9, hz * 0.9});
  for (int i = 0; i < 8; ++i) {
    const double x = (i & 1) ? hx : -hx, y = (i & 2) ? hy : -hy, z = (i & 4) ? hz : -hz;
    const double bx = x > 0 ? -bevel : bevel, by = y > 0 ? -bevel : bevel, bz = z > 0 ? -bevel : bevel;
    if (bevel > 0) {
      p.emplace_back(x, y + by, z + bz);
      p.emplace_back(x + bx, y, z + bz);
      p.emplace_back(x + bx, y + by, z);
    } else {
      p.emplace_back(x, y, z);
    }
  }
  return moved(hull_shape(p), Vector3d(0, 0, hz));
}

struct RZ {
  double r, z;
};

// Revolved closed profile from the axis (r = 0) at the bottom to the axis
// at the top; `n` segments around. Parts: z bands between the given break
// heights (the band's rings and the profile points inside it).
Shape lathe(const std::vector<RZ>& prof, int n, const std::vector<double>& breaks = {}) {
  Shape s;
  const double phase = kPi / n;
  auto ring_pt = [&](double r, double z, int k) {
    const double a = phase + 2 * kPi * k / n;
    return Vector3d(r * std::cos(a), r * std::sin(a), z);
  };
  std::vector<int> start;
  for (const auto& q : prof) {
    start.push_back(static_cast<int>(s.visual.vertices.size()));
    if (q.r <= 0) {
      s.visual.vertices.emplace_back(0, 0, q.z);
    } else {
      for (int k = 0; k < n; ++k) s.visual.vertices.push_back(ring_pt(q.r, q.z, k));
    }
  }
  for (std::size_t i = 0; i + 1 < prof.size(); ++i) {
    const bool a0 = prof[i].r <= 0, b0 = prof[i + 1].r <= 0;
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      const int a = start[i] + (a0 ? 0 : k), a1 = start[i] + (a0 ? 0 : k1);
      const int b = start[i + 1] + (b0 ? 0 : k), b1 = start[i + 1] + (b0 ? 0 : k1);
      // Going along the profile (outward then up), outward normal.
      if (!a0) s.visual.triangles.emplace_back(a, a1, b);
      if (!b0) s.visual.triangles.emplace_back(a1, b1, b);
      if (a0 && b0) continue;
    }
  }
  // Interpolated radius along z for the outer surface (profile monotone in z
  // for solid lathes).
  auto radius_at = [&](double z) {
    double best = 0;
    for (std::size_t i = 0; i + 1 < prof.size(); ++i) {
      const double z0 = prof[i].z, z1 = prof[i + 1].z;
      if ((z - z0) * (z - z1) <= 0 && z0 != z1) {
        const double t = (z - z0) / (z1 - z0);
        best = std::max(best, prof[i].r + t * (prof[i + 1].r - prof[i].r));
      }
    }
    return best;
  };
  std::vector<double> cuts = {prof.front().z};
  for (double b : breaks) cuts.push_back(b);
  cuts.push_back(prof.back().z);
  for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
    const double lo = j == 0 ? cuts[j] : cuts[j] - kOverlap;
    const double hi = j + 2 == cuts.size() ? cuts[j + 1] : cuts[j + 1] + kOverlap;
    Points p;
    std::vector<double> zs = {lo, hi};
    for (const auto& q : prof)
      if (q.z > lo && q.z < hi) zs.push_back(q.z);
    // At most 64 hull vertices: fewer segments around (same polygon area)
    // when the band has many rings.
    int rings = 0;
    for (double z : zs) rings += radius_at(z) > 1e-9 ? 1 : 0;
    const int poles = static_cast<int>(zs.size()) - rings;
    const int np = rings * n + poles > 64 ? std::max(6, (64 - poles) / std::max(rings, 1)) : n;
    const double area_n = n * std::sin(2 * kPi / n), area_np = np * std::sin(2 * kPi / np);
    const double rscale = std::sqrt(area_n / area_np);
    for (double z : zs) {
      const double r = radius_at(z);
      if (r <= 1e-9) {
        p.emplace_back(0, 0, z);
        continue;
      }
      for (int k = 0; k < np; ++k) {
        const double a = kPi / np + 2 * kPi * k / np;
        p.emplace_back(r * rscale * std::cos(a), r * rscale * std::sin(a), z);
      }
    }
    s.parts.push_back(p);
  }
  return s;
}

Shape cylinder(double r, double h, int n, double bevel = 0.0) {
  if (bevel <= 0) return lathe({{0, 0}, {r, 0}, {r, h}, {0, h}}, n);
  return lathe({{0, 0}, {r - bevel, 0}, {r, bevel}, {r, h - bevel}, {r - bevel, h}, {0, h}}, n);
}

// Sphere-ish profile of radius r centred at z = zc, from angle a0 to a1
// (0 = bottom pole, pi = top pole).
void arc_profile(std::vector<RZ>& prof, double r, double zc, double a0, double a1, int steps) {
  for (int i = 0; i <= steps; ++i) {
    const double a = a0 + (a1 - a0) * i / steps;
    prof.push_back({r * std::sin(a), zc - r * std::cos(a)});
  }
}

// Hollow lathe: outer radius ro(z) for z in [0, h], inner radius ri(z) for z
// in [bottom, h]. Visual: the solid with its cavity. Parts: `sectors` wall
// sectors x `bands` z bands, plus the bottom disc.
Shape hollow_lathe(const std::vector<RZ>& outer, const std::vector<RZ>& inner, int n, int sectors, int bands) {
  // outer: from (r0, 0) up to (r_rim, h); inner: from (r_in_bottom, bottom) up to (r_in_rim, h).
  std::vector<RZ> prof = {{0, outer.front().z}};
  for (const auto& q : outer) prof.push_back(q);
  for (auto it = inner.rbegin(); it != inner.rend(); ++it) prof.push_back(*it);
  prof.push_back({0, inner.front().z});
  Shape s = lathe(prof, n);
  s.parts.clear();
  auto interp = [](const std::vector<RZ>& pr, double z) {
    if (z <= pr.front().z) return pr.front().r;
    for (std::size_t i = 0; i + 1 < pr.size(); ++i)
      if (z >= pr[i].z && z <= pr[i + 1].z) {
        const double t = (z - pr[i].z) / (pr[i + 1].z - pr[i].z);
        return pr[i].r + t * (pr[i + 1].r - pr[i].r);
      }
    return pr.back().r;
  };
  const double zb = inner.front().z, h = outer.back().z, z0 = outer.front().z;
  // Bottom disc: outer profile from z0 to zb + overlap.
  {
    Points p;
    std::vector<double> zs = {z0, zb + kOverlap};
    for (const auto& q : outer)
      if (q.z > z0 && q.z < zb + kOverlap) zs.push_back(q.z);
    const int rings = static_cast<int>(zs.size());
    const int np = rings * n > 64 ? std::max(6, 64 / rings) : n;
    const double rscale = std::sqrt((n * std::sin(2 * kPi / n)) / (np * std::sin(2 * kPi / np)));
    for (double z : zs)
      for (int k = 0; k < np; ++k) {
        const double a = kPi / np + 2 * kPi * k / np, r = interp(outer, z) * rscale;
        p.emplace_back(r * std::cos(a), r * std::sin(a), z);
      }
    s.parts.push_back(p);
  }
  for (int b = 0; b < bands; ++b) {
    const double za = zb + (h - zb) * b / bands - (b == 0 ? 0.0 : kOverlap);
    const double zc = zb + (h - zb) * (b + 1) / bands;
    std::vector<double> zs = {za, zc};
    for (const auto& q : outer)
      if (q.z > za && q.z < zc) zs.push_back(q.z);
    for (const auto& q : inner)
      if (q.z > za && q.z < zc) zs.push_back(q.z);
    for (int sct = 0; sct < sectors; ++sct) {
      Points p;
      const double rmid = interp(inner, (za + zc) / 2);
      const double dover = kOverlap / std::max(rmid, 0.01);
      const double a0 = 2 * kPi * sct / sectors - dover, a1 = 2 * kPi * (sct + 1) / sectors + dover;
      const int steps = std::max(2, n / sectors + 1);
      for (double z : zs)
        for (int k = 0; k <= steps; ++k) {
          const double a = a0 + (a1 - a0) * k / steps;
          for (double r : {interp(outer, z), interp(inner, z)}) p.emplace_back(r * std::cos(a), r * std::sin(a), z);
        }
      s.parts.push_back(p);
    }
  }
  return s;
}

// Annulus solid (tape roll): inner radius ri, outer ro, height h.
Shape ring(double ri, double ro, double h, int n, int sectors) {
  Shape s;
  const double phase = kPi / n;
  const std::vector<RZ> prof = {{ri, 0}, {ro, 0}, {ro, h}, {ri, h}};
  for (const auto& q : prof)
    for (int k = 0; k < n; ++k) {
      const double a = phase + 2 * kPi * k / n;
      s.visual.vertices.emplace_back(q.r * std::cos(a), q.r * std::sin(a), q.z);
    }
  for (int i = 0; i < 4; ++i) {
    const int i1 = (i + 1) % 4;
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      const int a = i * n + k, a1 = i * n + k1, b = i1 * n + k, b1 = i1 * n + k1;
      s.visual.triangles.emplace_back(a, a1, b);
      s.visual.triangles.emplace_back(a1, b1, b);
    }
  }
  for (int sct = 0; sct < sectors; ++sct) {
    Points p;
    const double dover = kOverlap / ri;
    const double a0 = 2 * kPi * sct / sectors - dover, a1 = 2 * kPi * (sct + 1) / sectors + dover;
    const int steps = std::max(2, n / sectors + 1);
    for (int k = 0; k <= steps; ++k) {
      const double a = a0 + (a1 - a0) * k / steps;
      for (const auto& q : prof) p.emplace_back(q.r * std::cos(a), q.r * std::sin(a), q.z);
    }
    s.parts.push_back(p);
  }
  return s;
}

// Tube swept along a polyline path, radius per path point, `n` sides
// (a flat side facing -z when the path lies in a horizontal plane). Parts:
// `per_part` path segments each. Open path: capped ends; closed: a loop.
Shape tube(const Points& path, const std::vector<double>& radius, int n, int per_part, bool closed = false) {
  Shape s;
  const int m = static_cast<int>(path.size());
  std::vector<std::vector<Vector3d>> rings(m);
  for (int i = 0; i < m; ++i) {
    Vector3d t;
    if (closed) {
      t = path[(i + 1) % m] - path[(i + m - 1) % m];
    } else {
      t = path[std::min(i + 1, m - 1)] - path[std::max(i - 1, 0)];
    }
    t.normalize();
    Vector3d up = std::abs(t.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX();
    const Vector3d u = (up - up.dot(t) * t).normalized();
    const Vector3d w = t.cross(u);
    for (int k = 0; k < n; ++k) {
      const double a = kPi / n + 2 * kPi * k / n - kPi / 2;
      rings[i].push_back(path[i] + radius[i] * (std::cos(a) * w + std::sin(a) * u));
    }
  }
  for (int i = 0; i < m; ++i)
    for (const auto& v : rings[i]) s.visual.vertices.push_back(v);
  const int segs = closed ? m : m - 1;
  for (int i = 0; i < segs; ++i) {
    const int i1 = (i + 1) % m;
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      const int a = i * n + k, a1 = i * n + k1, b = i1 * n + k, b1 = i1 * n + k1;
      s.visual.triangles.emplace_back(a, b, a1);
      s.visual.triangles.emplace_back(a1, b, b1);
    }
  }
  if (!closed) {
    const int c0 = static_cast<int>(s.visual.vertices.size());
    s.visual.vertices.push_back(path.front());
    s.visual.vertices.push_back(path.back());
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      s.visual.triangles.emplace_back(c0, k1, k);
      s.visual.triangles.emplace_back(c0 + 1, (m - 1) * n + k, (m - 1) * n + k1);
    }
  }
  for (int i = 0; i < segs; i += per_part) {
    Points p;
    const int last = std::min(i + per_part, segs);
    for (int j = i; j <= last; ++j) {
      const int jj = j % m;
      // Extend the ends of inner joints by the overlap along the path.
      Vector3d shift = Vector3d::Zero();
      if (j == i && (closed || i > 0)) shift = (path[jj] - path[(jj + 1) % m]).normalized() * kOverlap;
      if (j == last && (closed || last < segs)) shift = (path[jj] - path[(jj + m - 1) % m]).normalized() * kOverlap;
      for (const auto& v : rings[jj]) p.push_back(v + shift);
    }
    s.parts.push_back(p);
  }
  return s;
}

Points arc_path(double rx, double ry, double a0, double a1, int steps, double z = 0) {
  Points p;
  for (int i = 0; i <= steps; ++i) {
    const double a = a0 + (a1 - a0) * i / steps;
    p.emplace_back(rx * std::cos(a), ry * std::sin(a), z);
  }
  return p;
}
Points loop_path(double rx, double ry, int steps, double z = 0) {
  Points p;
  for (int i = 0; i < steps; ++i) {
    const double a = 2 * kPi * i / steps;
    p.emplace_back(rx * std::cos(a), ry * std::sin(a), z);
  }
  return p;
}

// ------------------------------------------------------------------ objects

struct Spec {
  std::string name, category, stands_for;
  double mass_kg;
  double friction;
  std::function<Shape()> build;
  std::string note;
};

Shape simple_box(double x, double y, double z, double bevel) { return box(x, y, z, bevel); }

Shape cup_like(double r_bottom, double r_top, double h, double wall, double floor, int sectors, int bands = 1,
               int n = 32) {
  const std::vector<RZ> outer = {{r_bottom - 0.002, 0}, {r_bottom, 0.002}, {r_top, h}};
  const double slope = (r_top - r_bottom) / h;
  const std::vector<RZ> inner = {{r_bottom - wall + slope * floor, floor}, {r_top - wall, h}};
  return hollow_lathe(outer, inner, n, sectors, bands);
}

std::vector<Spec> specs() {
  std::vector<Spec> v;
  auto S = [&](std::string name, std::string cat, std::string what, double mass, double mu,
               std::function<Shape()> f, std::string note = "") {
    v.push_back({std::move(name), std::move(cat), std::move(what), mass, mu, std::move(f), std::move(note)});
  };
  // ---- 35 items like the Amazon Picking Challenge 2016 / Robotics Challenge 2017 sets
  S("duct_tape_roll", "apc2016", "Scotch/Duck duct tape roll, 48 mm x 18 m", 0.20, 0.8,
    [] { return ring(0.038, 0.050, 0.048, 32, 10); });
  S("glue_sticks", "apc2016", "Elmer's/Cool Shot glue sticks blister pack", 0.12, 0.7,
    [] { return simple_box(0.14, 0.09, 0.03, 0.004); });
  S("crayon_box", "apc2016", "Crayola 64-count crayon box", 0.36, 0.7,
    [] { return simple_box(0.145, 0.105, 0.04, 0.003); });
  S("index_cards", "apc2016", "Staples 3x5 in ruled index cards, 100-pack", 0.15, 0.7,
    [] { return simple_box(0.13, 0.078, 0.02, 0.002); });
  S("pencil_box", "apc2016", "Ticonderoga pencils, box of 12", 0.09, 0.7,
    [] { return simple_box(0.195, 0.048, 0.016, 0.002); });
  S("tennis_ball_can", "arc2017", "Penn tennis ball can, 3 balls", 0.21, 0.7,
    [] { return lathe({{0, 0}, {0.035, 0}, {0.037, 0.004}, {0.037, 0.235}, {0.038, 0.238}, {0.038, 0.245}, {0, 0.245}}, 32); });
  S("water_bottle", "apc2016", "Dasani 500 ml water bottle, full", 0.52, 0.6, [] {
    return lathe({{0, 0}, {0.030, 0}, {0.033, 0.005}, {0.033, 0.14}, {0.028, 0.17}, {0.016, 0.19},
                  {0.0145, 0.192}, {0.0145, 0.21}, {0, 0.21}},
                 24, {0.14, 0.17, 0.19});
  });
  S("soap_bar", "apc2016", "Dove beauty bar, 113 g", 0.113, 0.5,
    [] { return simple_box(0.095, 0.06, 0.033, 0.012); });
  S("toothbrush_pack", "apc2016", "Oral-B toothbrush blister pack", 0.06, 0.6,
    [] { return simple_box(0.22, 0.07, 0.025, 0.003); });
  S("hand_weight", "apc2016", "Fitness Gear 3 lb hex dumbbell", 1.36, 0.9, [] {
    Shape s = lying(moved(cylinder(0.016, 0.10, 16), Vector3d(0, 0, -0.05)));
    s = moved(s, Vector3d(0, 0, 0.04 * std::cos(kPi / 6)));
    for (double x : {-0.07, 0.07}) {
      Shape head = lying(moved(cylinder(0.04, 0.04, 6, 0.003), Vector3d(0, 0, -0.02)));
      add(s, moved(head, Vector3d(x, 0, 0.04 * std::cos(kPi / 6))));
    }
    return s;
  });
  S("dry_erase_eraser", "apc2016", "Expo dry-erase block eraser", 0.06, 0.8, [] {
    Shape top = moved(box(0.12, 0.04, 0.016, 0.006), Vector3d(0, 0, 0.02 - kOverlap));
    Shape out = box(0.13, 0.05, 0.02, 0.002);
    add(out, top);
    return out;
  });
  S("bottle_brush", "apc2016", "Dr. Brown's bottle brush", 0.05, 0.8, [] {
    Shape s = moved(lying(moved(lathe({{0, 0}, {0.02, 0.005}, {0.025, 0.03}, {0.025, 0.09}, {0.01, 0.11}, {0, 0.11}}, 16), Vector3d(0, 0, -0.055))),
                    Vector3d(-0.085, 0, 0.025 * std::cos(kPi / 16)));
    add(s, moved(box(0.18, 0.016, 0.01, 0.003), Vector3d(0.05, 0, 0)));
    return s;
  });
  S("toilet_brush", "arc2017", "Clorox toilet bowl brush", 0.14, 0.8, [] {
    Shape s = moved(lying(moved(lathe({{0, 0}, {0.03, 0.005}, {0.04, 0.03}, {0.04, 0.07}, {0.025, 0.09}, {0, 0.095}}, 16), Vector3d(0, 0, -0.0475))),
                    Vector3d(-0.10, 0, 0.04 * std::cos(kPi / 16)));
    add(s, moved(box(0.20, 0.022, 0.018, 0.006), Vector3d(0.045, 0, 0)));
    return s;
  });
  S("scissors", "arc2017", "Fiskars 8 in scissors", 0.08, 0.6, [] {
    Shape s;
    for (double sgn : {-1.0, 1.0}) {
      Shape blade = moved(box(0.11, 0.014, 0.005, 0.0015), Vector3d(0.055, 0, 0));
      add(s, rotated(blade, Vector3d::UnitZ(), sgn * 0.06));
      Points loop = loop_path(0.028, 0.015, 12, 0.0035);
      Shape handle = tube(loop, std::vector<double>(loop.size(), 0.0035), 8, 3, true);
      add(s, moved(handle, Vector3d(-0.026, sgn * 0.018, 0)));
    }
    return s;
  });
  S("flashlight", "arc2017", "Maglite-style LED flashlight, 2 AA", 0.17, 0.7, [] {
    return lathe({{0, 0}, {0.013, 0}, {0.014, 0.002}, {0.014, 0.13}, {0.019, 0.15}, {0.019, 0.17}, {0.017, 0.172}, {0, 0.172}},
                 24, {0.13});
  });
  S("mesh_pencil_cup", "apc2016", "Rolodex jumbo mesh pencil cup", 0.14, 0.7,
    [] { return cup_like(0.050, 0.054, 0.136, 0.003, 0.004, 10); });
  S("dog_bowl", "apc2016", "Platinum Pets stainless steel dog bowl, 2 cups", 0.20, 0.5,
    [] { return cup_like(0.068, 0.090, 0.055, 0.003, 0.003, 10); });
  S("baseball", "apc2016", "Rawlings official baseball", 0.145, 0.8, [] {
    std::vector<RZ> p;
    arc_profile(p, 0.037, 0.037, 0.0, kPi, 12);
    p.front().r = 0;
    p.back().r = 0;
    Shape s = lathe(p, 24, {0.022, 0.052});
    // A polyhedral ball balanced on its bottom vertex rolls off it and, with
    // no noslip pass in the scenes, keeps rolling for seconds. The collision
    // hull gets a 6 mm flat instead of the pole (within 0.5 mm of the
    // sphere); the visual mesh keeps its pole.
    Points& bottom = s.parts.front();
    bottom.erase(std::remove_if(bottom.begin(), bottom.end(), [](const Vector3d& q) { return q.z() < 1e-9; }),
                 bottom.end());
    const int flat = std::min(8, 64 - static_cast<int>(bottom.size()));  // hull vertex budget
    for (int k = 0; k < flat; ++k) {
      const double a = 2 * kPi * k / flat;
      bottom.emplace_back(0.006 * std::cos(a), 0.006 * std::sin(a), 0.0);
    }
    return s;
  });
  S("light_bulb", "apc2016", "GE soft white 60 W A19 light bulb", 0.03, 0.5, [] {
    std::vector<RZ> p = {{0, 0}, {0.011, 0}, {0.013, 0.003}, {0.013, 0.03}, {0.015, 0.045}};
    arc_profile(p, 0.03, 0.08, 0.6, kPi, 10);
    p.back().r = 0;
    return lathe(p, 20, {0.03, 0.06, 0.09});
  });
  S("sippy_cup", "apc2016", "Munchkin/Easter-turtle sippy cup (no lid)", 0.08, 0.7,
    [] { return cup_like(0.032, 0.038, 0.12, 0.003, 0.004, 10); });
  S("composition_book", "arc2017", "Mead composition book, 100 sheets", 0.30, 0.7,
    [] { return simple_box(0.248, 0.19, 0.01, 0.001); });
  S("dvd_case", "apc2016", "DVD in its keep case", 0.10, 0.5,
    [] { return simple_box(0.19, 0.135, 0.015, 0.002); });
  S("joke_book", "apc2016", "Laugh-Out-Loud Jokes for Kids paperback", 0.15, 0.7,
    [] { return simple_box(0.19, 0.13, 0.012, 0.0015); });
  S("binder", "arc2017", "Avery 1 in ring binder", 0.45, 0.6,
    [] { return simple_box(0.29, 0.265, 0.045, 0.006); });
  S("ice_cube_tray", "arc2017", "Plastic ice cube tray, 2 x 6 cells", 0.10, 0.6, [] {
    const double L = 0.24, W = 0.11, H = 0.035, t = 0.003;
    Shape out = box(L, W, t, 0.0005);
    for (double sy : {-1.0, 1.0}) add(out, moved(box(L, t, H, 0.0005), Vector3d(0, sy * (W - t) / 2, 0)));
    for (double sx : {-1.0, 1.0}) add(out, moved(box(t, W - 2 * t + 2 * kOverlap, H, 0.0005), Vector3d(sx * (L - t) / 2, 0, 0)));
    add(out, box(L - 2 * t + 2 * kOverlap, t, H * 0.8, 0.0005));
    for (int i = 1; i < 6; ++i)
      add(out, moved(box(t, W - 2 * t + 2 * kOverlap, H * 0.8, 0.0005), Vector3d(-L / 2 + L * i / 6, 0, 0)));
    return out;
  });
  S("measuring_spoons", "arc2017", "Nested stainless measuring spoons on a ring", 0.05, 0.5, [] {
    Shape s = lathe({{0, 0}, {0.012, 0}, {0.022, 0.008}, {0.025, 0.016}, {0, 0.016}}, 16);
    add(s, moved(box(0.12, 0.014, 0.003, 0.001), Vector3d(0.075, 0, 0.013)));
    add(s, moved(box(0.012, 0.014, 0.0145, 0.001), Vector3d(0.135 - 0.006, 0, 0.0)));
    return s;
  });
  S("mouse_trap", "arc2017", "Victor wooden snap mouse trap", 0.03, 0.8, [] {
    Shape sp = moved(rotated(lying(moved(cylinder(0.006, 0.03, 12), Vector3d(0, 0, -0.015))), Vector3d::UnitZ(), kPi / 2),
                     Vector3d(0.0, 0, 0.0155 - kOverlap));
    Shape out = box(0.098, 0.048, 0.010, 0.001);
    add(out, sp);
    add(out, moved(box(0.05, 0.04, 0.003, 0.0005), Vector3d(0.025, 0, 0.0095)));
    return out;
  });
  S("pie_plates", "arc2017", "Reynolds 9 in aluminium pie pans, stack of 3", 0.08, 0.5,
    [] { return cup_like(0.090, 0.115, 0.032, 0.003, 0.003, 12); });
  S("plastic_wine_glass", "arc2017", "Plastic stemmed wine glass", 0.05, 0.5, [] {
    Shape s = cylinder(0.035, 0.004, 24, 0.001);
    add(s, moved(cylinder(0.005, 0.075 - 0.004 + 2 * kOverlap, 12), Vector3d(0, 0, 0.004 - kOverlap)));
    // The bowl's lower cone is solid plastic (part of the bottom part), so the
    // wall is one band of ten sectors.
    const std::vector<RZ> outer = {{0.012, 0.075}, {0.03, 0.085}, {0.037, 0.11}, {0.038, 0.155}};
    const std::vector<RZ> inner = {{0.028, 0.095}, {0.034, 0.115}, {0.035, 0.155}};
    add(s, hollow_lathe(outer, inner, 30, 10, 1));
    return s;
  });
  S("epsom_salt_box", "arc2017", "Epsom salt carton, 1 lb", 0.50, 0.7,
    [] { return simple_box(0.14, 0.065, 0.19, 0.003); });
  S("deodorant_stick", "arc2017", "Speed Stick deodorant, 85 g", 0.10, 0.6, [] {
    return scaled(lathe({{0, 0}, {0.032, 0}, {0.036, 0.005}, {0.036, 0.12}, {0.03, 0.133}, {0, 0.135}}, 24),
                  Vector3d(1.0, 0.55, 1.0));
  });
  S("sponge_pack", "arc2017", "Scotch-Brite scrub sponges, 3-pack", 0.06, 0.9,
    [] { return simple_box(0.15, 0.11, 0.045, 0.005); });
  S("spray_bottle", "arc2017", "Windex glass cleaner spray bottle, 26 oz", 0.85, 0.6, [] {
    Shape s = box(0.10, 0.06, 0.17, 0.012);
    add(s, moved(cylinder(0.014, 0.03, 16), Vector3d(0, 0, 0.17 - kOverlap)));
    add(s, moved(box(0.075, 0.03, 0.045, 0.005), Vector3d(0.015, 0, 0.2 - kOverlap)));
    add(s, moved(box(0.012, 0.02, 0.04, 0.003), Vector3d(0.04, 0, 0.165)));
    return s;
  });
  S("foil_roll", "arc2017", "Reynolds Wrap aluminium foil, 75 sq ft box", 0.45, 0.6,
    [] { return simple_box(0.298, 0.052, 0.052, 0.002); });
  S("baby_wipes_pack", "arc2017", "Burt's Bees baby wipes soft pack, 72 ct", 0.50, 0.8,
    [] { return simple_box(0.19, 0.115, 0.07, 0.018); });

  // ---- 15 household / office items
  S("brush", "household", "Wooden scrub brush", 0.15, 0.8, [] {
    Shape s = box(0.15, 0.05, 0.022, 0.002);
    add(s, moved(box(0.17, 0.06, 0.025, 0.008), Vector3d(0, 0, 0.022 - kOverlap)));
    return s;
  });
  S("headphones", "household", "Over-ear headphones, lying flat", 0.25, 0.7, [] {
    const double rc = 0.04;
    Points p = arc_path(0.075, 0.08, 0.0, kPi, 12, rc);
    Shape s = tube(p, std::vector<double>(p.size(), 0.009), 8, 3);
    for (double sx : {-1.0, 1.0}) {
      Shape cup = lying(moved(cylinder(rc, 0.035, 16, 0.004), Vector3d(0, 0, -0.0175)));
      add(s, moved(cup, Vector3d(sx * 0.075, 0, rc * std::cos(kPi / 16))));
    }
    return s;
  });
  S("hand_drill", "household", "Cordless hand drill with battery", 1.30, 0.8, [] {
    Shape s = box(0.09, 0.075, 0.05, 0.008);                                                    // battery
    add(s, moved(rotated(box(0.045, 0.04, 0.12, 0.01), Vector3d::UnitY(), 0.15), Vector3d(0.005, 0, 0.05 - kOverlap)));
    add(s, moved(lying(moved(cylinder(0.032, 0.17, 16, 0.006), Vector3d(0, 0, -0.085))), Vector3d(0.04, 0, 0.19)));
    add(s, moved(lying(moved(lathe({{0, 0}, {0.018, 0}, {0.018, 0.03}, {0.01, 0.05}, {0, 0.05}}, 16), Vector3d(0, 0, 0))),
                 Vector3d(0.125 - kOverlap, 0, 0.19)));
    return s;
  });
  S("stapler", "office", "Swingline 747 desktop stapler", 0.60, 0.6, [] {
    Shape s = box(0.20, 0.045, 0.012, 0.003);
    add(s, moved(box(0.19, 0.036, 0.035, 0.008), Vector3d(0.005, 0, 0.022)));
    add(s, moved(box(0.04, 0.034, 0.012 + 2 * kOverlap, 0.002), Vector3d(0.075, 0, 0.012 - kOverlap)));
    return s;
  });
  S("mug", "household", "Ceramic coffee mug, 11 oz", 0.35, 0.7, [] {
    Shape s = cup_like(0.040, 0.041, 0.096, 0.005, 0.007, 9);
    Points p = arc_path(0.026, 0.032, -kPi / 2, kPi / 2, 9);
    for (auto& q : p) q = Vector3d(0.036 + q.x(), 0, 0.05 + q.y());
    add(s, tube(p, std::vector<double>(p.size(), 0.006), 8, 3));
    return s;
  });
  S("tape_dispenser", "office", "Scotch C-38 weighted tape dispenser", 0.50, 0.9, [] {
    Shape s = box(0.15, 0.06, 0.035, 0.01);
    add(s, moved(rotated(moved(cylinder(0.035, 0.03, 20), Vector3d(0, 0, -0.015)), Vector3d::UnitX(), kPi / 2),
                 Vector3d(-0.015, 0, 0.035 + 0.035 - 0.01)));
    add(s, moved(box(0.04, 0.03, 0.05, 0.005), Vector3d(0.045, 0, 0.035 - kOverlap)));
    return s;
  });
  S("marker", "office", "Expo chisel-tip dry-erase marker", 0.016, 0.6, [] {
    return lying(moved(lathe({{0, 0}, {0.008, 0}, {0.0085, 0.07}, {0.0085, 0.125}, {0.005, 0.136}, {0, 0.136}}, 8),
                       Vector3d(0, 0, -0.068)));
  });
  S("calculator", "office", "Casio desktop calculator", 0.15, 0.8,
    [] { return simple_box(0.165, 0.085, 0.02, 0.004); });
  S("banana", "household", "Banana, medium", 0.12, 0.7, [] {
    Points p = arc_path(0.11, 0.09, -kPi / 2 - 0.75, -kPi / 2 + 0.75, 10);
    std::vector<double> r;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(p.size() - 1);
      r.push_back(0.005 + 0.013 * std::sin(kPi * t));
    }
    for (std::size_t i = 0; i < p.size(); ++i) p[i].z() = r[i];
    return tube(p, r, 8, 2);
  });
  S("spray_can", "household", "Aerosol spray can, 400 ml", 0.40, 0.5, [] {
    return lathe({{0, 0}, {0.031, 0}, {0.033, 0.004}, {0.033, 0.16}, {0.028, 0.17}, {0.024, 0.172}, {0.024, 0.195},
                  {0.02, 0.2}, {0, 0.2}},
                 24, {0.165});
  });
  S("screwdriver", "household", "Phillips screwdriver, 6 in shaft", 0.10, 0.7, [] {
    Shape s = lathe({{0, 0}, {0.012, 0}, {0.015, 0.01}, {0.015, 0.09}, {0.009, 0.1}, {0, 0.1}}, 6);
    add(s, moved(cylinder(0.0035, 0.11, 8), Vector3d(0, 0, 0.1 - kOverlap)));
    s = lying(moved(s, Vector3d(0, 0, -0.1)));
    return moved(s, Vector3d(0, 0, 0.015 * std::cos(kPi / 6)));
  });
  S("toy_car", "household", "Die-cast toy car, 1:24", 0.15, 0.8, [] {
    Shape s = moved(box(0.12, 0.05, 0.022, 0.004), Vector3d(0, 0, 0.008));
    add(s, moved(box(0.06, 0.044, 0.018, 0.006), Vector3d(-0.01, 0, 0.03 - kOverlap)));
    for (double x : {-0.038, 0.038})
      for (double y : {-0.024, 0.024}) {
        Shape w = rotated(moved(cylinder(0.012, 0.01, 12), Vector3d(0, 0, -0.005)), Vector3d::UnitX(), kPi / 2);
        add(s, moved(w, Vector3d(x, y, 0.012 * std::cos(kPi / 12))));
      }
    return s;
  });
  S("coffee_can", "household", "Folgers ground coffee steel can, 11.3 oz", 0.40, 0.6, [] {
    return lathe({{0, 0}, {0.047, 0}, {0.05, 0.003}, {0.05, 0.137}, {0.047, 0.14}, {0, 0.14}}, 32);
  });
  S("tissue_box", "household", "Kleenex slim tissue box, 120 sheets", 0.15, 0.7,
    [] { return simple_box(0.22, 0.115, 0.075, 0.004); });
  S("plastic_cup", "household", "Plastic drinking tumbler, 16 oz", 0.05, 0.6,
    [] { return cup_like(0.030, 0.045, 0.12, 0.003, 0.004, 10); });
  return v;
}

// ---- The graded set (models/graded/): 25 objects on a 5 x 5 grid, like
// EGAD's (Morrison et al. 2020: shape complexity x grasp difficulty), built
// so that a planner's success can be read off per cell. Every object is a
// grip section of the row's size swept along x, with the column's parts:
//
//   columns (complexity, parts as designed, before split_base's four):
//     c0 bar (1), c1 L shape (the bar and an end block, 2), c2 dumbbell (end
//     blocks at both ends, 3), c3 comb (the bar in two and four fins across
//     it, 22-27 mm apart: about a finger's width, 6), c4 arc (12 segments on a half circle, 12);
//   rows (difficulty), the grip section across the bar (width a, height b):
//     d0 easy: 45 x 40 mm, 150 g, friction 0.9 (room on both sides of the
//        fingers, flat faces, well above the 25 mm depth margin);
//     d1 narrow: 28 x 27 mm, 60 g (a small target for a palm point: an
//        error of 14 mm misses it);
//     d2 thin: 60 x 14 mm, 80 g (below the paper's 25 mm depth margin:
//        stage 2 cannot see it over the floor);
//     d3 round: a cylinder of 55 mm, 200 g, friction 0.5 (rolls, and curved
//        sides under the pads);
//     d4 heavy near the stroke: 76 x 50 mm, 900 g, friction 0.7 (9 mm of
//        the 85 mm stroke to spare, and a mass the grip must hold).
// "Tall" is not a row: dropped into clutter, a tall object lies down (the
// built-in set has tall items). Names: cC_dD_<shape>_<difficulty>; binpick
// objects grade reads the cell from them.
struct GradedRow {
  const char* name;
  double a, b, length, mass_kg, friction;
  bool round;
  const char* what;
};
constexpr GradedRow kGradedRows[5] = {
    {"easy", 0.045, 0.040, 0.13, 0.15, 0.9, false, "wide easy grip, 45 x 40 mm section"},
    {"narrow", 0.028, 0.027, 0.12, 0.06, 0.8, false, "narrow grip, 28 x 27 mm section"},
    {"thin", 0.060, 0.014, 0.12, 0.08, 0.8, false, "thin, 60 x 14 mm section (below the 25 mm depth margin)"},
    {"round", 0.055, 0.055, 0.13, 0.20, 0.5, true, "round, a 55 mm cylinder, friction 0.5"},
    {"heavy", 0.076, 0.050, 0.14, 0.90, 0.7, false, "heavy near the stroke, 76 x 50 mm section, 900 g"},
};
constexpr const char* kGradedColumns[5] = {"bar", "lshape", "dumbbell", "comb", "arc"};
constexpr const char* kGradedColumnText[5] = {"a bar", "an L shape", "a dumbbell", "a comb", "an arc"};

// A piece of the row's section from x0 to x1 along x, `grow` wider and
// taller (a block or a disc), resting on z = 0 and centred in y.
// `sides`: the disc's (the arc's 12 pieces take fewer, to keep the visual
// mesh under 2,000 triangles).
Shape section(const GradedRow& row, double x0, double x1, double grow = 0.0, int sides = 24) {
  if (row.round) {
    const double r = 0.5 * row.a + 0.5 * grow;
    // The discs on the bar's axis (z = 0 here: the object is recentred on
    // its centre of mass when written).
    return moved(rotated(cylinder(r, x1 - x0, sides, 0.002), Vector3d::UnitY(), kPi / 2), Vector3d(x0, 0, 0));
  }
  return moved(box(x1 - x0, row.a + grow, row.b + grow, 0.002), Vector3d(0.5 * (x0 + x1), 0, 0));
}

Shape graded_shape(int column, const GradedRow& row) {
  const double h = 0.5 * row.length, block = 0.03, fin = 0.008;
  Shape s;
  switch (column) {
    case 0:
      return section(row, -h, h);
    case 1:
      add(s, section(row, -h, h - block + kOverlap));
      add(s, section(row, h - block, h, 0.024));
      return s;
    case 2:
      add(s, section(row, -h + block - kOverlap, h - block + kOverlap));
      add(s, section(row, -h, -h + block, 0.024));
      add(s, section(row, h - block, h, 0.024));
      return s;
    case 3:
      add(s, section(row, -h, kOverlap / 2));
      add(s, section(row, -kOverlap / 2, h));
      for (int k = 0; k < 4; ++k) {
        const double x = -h + (k + 0.5) * row.length / 4;
        add(s, section(row, x - fin / 2, x + fin / 2, 0.03));
      }
      return s;
    default: {
      // 12 segments on a half circle of radius length / 2, each overlapping
      // the next; the arc's chord along x.
      const int n = 12;
      const double seg = kPi * h / n;
      for (int k = 0; k < n; ++k) {
        const double angle = kPi * (k + 0.5) / n;
        Shape piece = section(row, -0.5 * seg - kOverlap, 0.5 * seg + kOverlap, 0.0, 16);
        piece = rotated(std::move(piece), Vector3d::UnitZ(), angle + kPi / 2);
        add(s, moved(std::move(piece), Vector3d(h * std::cos(angle), h * std::sin(angle), 0)));
      }
      return s;
    }
  }
}

std::vector<Spec> graded_specs() {
  std::vector<Spec> v;
  for (int d = 0; d < 5; ++d) {
    const GradedRow& row = kGradedRows[d];
    for (int c = 0; c < 5; ++c) {
      const std::string name =
          "c" + std::to_string(c) + "_d" + std::to_string(d) + "_" + kGradedColumns[c] + "_" + row.name;
      v.push_back({name, "graded",
                   std::string("graded set: ") + kGradedColumnText[c] + ", " + row.what, row.mass_kg, row.friction,
                   [c, &row] { return graded_shape(c, row); },
                   "grid cell: complexity " + std::to_string(c) + " (" + kGradedColumns[c] + "), difficulty " +
                       std::to_string(d) + " (" + row.name + ")"});
    }
  }
  return v;
}

// The convex hull of `pts` clipped to the half-space n.x <= d (its points).
Points clipped(const Points& pts, const Vector3d& n, double d) {
  const bo::Mesh h = bo::convex_hull(pts);
  Points out;
  for (const auto& v : h.vertices)
    if (n.dot(v) <= d) out.push_back(v);
  for (const auto& t : h.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vector3d& a = h.vertices[t[k]];
      const Vector3d& b = h.vertices[t[(k + 1) % 3]];
      const double da = n.dot(a) - d, db = n.dot(b) - d;
      if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
  return out;
}

// MuJoCo 2.2.2 gives a mesh resting on a plane at most three contacts: the
// deepest vertex and two of its hull neighbours. On a flat face with many
// (or four) coplanar vertices those can all sit on one side of the centre of
// mass and the object rocks for ever. So the resting part with the largest
// footprint is split into four quadrants (overlapping 1 mm): twelve contacts
// around the centre of mass.
void split_base(Shape& s) {
  double zmin = 1e9;
  for (const auto& v : s.visual.vertices) zmin = std::min(zmin, v.z());
  int best = -1;
  double best_area = 0;
  Eigen::Vector2d best_centre(0, 0);
  for (std::size_t i = 0; i < s.parts.size(); ++i) {
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    int count = 0;
    for (const auto& v : s.parts[i])
      if (v.z() < zmin + 1e-4) {
        lo = lo.cwiseMin(v.head<2>());
        hi = hi.cwiseMax(v.head<2>());
        ++count;
      }
    if (count < 3) continue;
    const double area = (hi - lo).prod();
    if (area > best_area) {
      best_area = area;
      best = static_cast<int>(i);
      best_centre = (lo + hi) / 2;
    }
  }
  if (best < 0 || s.parts.size() + 3 > 16) return;
  const Points base = s.parts[best];
  std::vector<Points> quads;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      // Keep sx * (x - cx) >= -overlap/2, i.e. -sx * x <= overlap/2 - sx * cx.
      Points q = clipped(base, Vector3d(-sx, 0, 0), kOverlap / 2 - sx * best_centre.x());
      q = clipped(q, Vector3d(0, -sy, 0), kOverlap / 2 - sy * best_centre.y());
      quads.push_back(q);
    }
  s.parts.erase(s.parts.begin() + best);
  s.parts.insert(s.parts.begin() + best, quads.begin(), quads.end());
}

double round7(double x) { return std::round(x * 1e7) / 1e7; }

void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

const std::string kGradedReadme =
    "# The graded object set\n\n"
    "Generated by `tools/make_objects.cpp` (`cmake --build build --target make_objects && "
    "build/tools/make_objects --graded .`); do not edit by hand. 25 objects on a 5 x 5 grid, as EGAD's "
    "(Morrison et al., 2020): shape complexity across, grasp difficulty down. Each object is a grip section "
    "swept along x with the column's parts; the files are laid out as the built-in set's "
    "(models/objects/README.md), collision parts convex, the resting part split in four.\n\n"
    "| | c0 bar (1 part) | c1 L shape (2) | c2 dumbbell (3) | c3 comb (6) | c4 arc (12) |\n"
    "|---|---|---|---|---|---|\n"
    "| d0 easy: 45 x 40 mm, 150 g, friction 0.9 | c0_d0 | c1_d0 | c2_d0 | c3_d0 | c4_d0 |\n"
    "| d1 narrow: 28 x 27 mm, 60 g | c0_d1 | c1_d1 | c2_d1 | c3_d1 | c4_d1 |\n"
    "| d2 thin: 60 x 14 mm (below the 25 mm depth margin), 80 g | c0_d2 | c1_d2 | c2_d2 | c3_d2 | c4_d2 |\n"
    "| d3 round: a 55 mm cylinder, 200 g, friction 0.5 | c0_d3 | c1_d3 | c2_d3 | c3_d3 | c4_d3 |\n"
    "| d4 heavy near the stroke: 76 x 50 mm, 900 g, friction 0.7 | c0_d4 | c1_d4 | c2_d4 | c3_d4 | c4_d4 |\n\n"
    "The L and the dumbbell have end blocks 30 mm long, 24 mm wider and taller than the section (wider "
    "than the stroke in the heavy row: there only the bar fits the gripper); the comb's four fins are 8 mm "
    "thick and 30 mm wider and taller, 22-27 mm apart (about a finger's 22 mm); the arc is 12 segments on "
    "a half circle of the bar's length. \"Tall\" is not a row: dropped into clutter a tall object lies "
    "down (the built-in set has tall items). `binpick objects grade` reads each object's cell from its "
    "name (cC_dD_...).\n\n";

// Writes `specs` into `dir` (a folder per object and catalog.yaml); returns
// the README's table of them.
std::string write_library(const std::filesystem::path& dir, const std::vector<Spec>& specs) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  bo::Catalog cat;
  cat.folder = dir.string();
  std::string table =
      "| name | category | stands for | size x y z [mm] | mass [g] | parts | visual triangles |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const Spec& spec : specs) {
    Shape s = spec.build();
    split_base(s);
    // Rest on z = 0, then recentre on the centre of mass (of the visual solid).
    bo::Mesh vis = s.visual;
    const bo::MassProperties mp0 = bo::mass_properties(vis);
    if (!(mp0.volume_m3 > 0)) throw std::runtime_error(spec.name + ": visual volume not positive");
    const Vector3d c = mp0.centroid;
    for (auto& v : vis.vertices) v = (v - c).unaryExpr([](double x) { return round7(x); });
    const bo::MassProperties mp = bo::mass_properties(vis);
    const double density = spec.mass_kg / mp.volume_m3;
    const Eigen::Matrix3d I = mp.inertia_unit_density * density;
    const bo::MeshReport rep = bo::inspect(vis);
    if (!rep.watertight() || rep.degenerate_triangles || rep.triangles > 2000)
      throw std::runtime_error(spec.name + ": visual mesh not clean (" + std::to_string(rep.boundary_edges) +
                               " boundary, " + std::to_string(rep.non_manifold_edges) + " non-manifold, " +
                               std::to_string(rep.degenerate_triangles) + " degenerate, " +
                               std::to_string(rep.triangles) + " triangles)");
    if (s.parts.size() > 16) throw std::runtime_error(spec.name + ": more than 16 parts");
    const fs::path odir = dir / spec.name;
    fs::remove_all(odir);
    fs::create_directories(odir);
    write_file(odir / "visual.obj", bo::obj_text(vis, "binpick object " + spec.name + ": visual mesh, metres"));
    bo::CatalogEntry e;
    e.name = spec.name;
    e.category = spec.category;
    e.stands_for = spec.stands_for;
    e.dimensions_m = bo::extent(vis).unaryExpr([](double x) { return round7(x); });
    e.mass_kg = spec.mass_kg;
    e.friction = spec.friction;
    e.volume_m3 = std::round(mp.volume_m3 * 1e12) / 1e12;
    // Seven significant digits of the largest moment (products of inertia
    // that are only round-off become 0).
    const double quantum = std::pow(10.0, std::floor(std::log10(I.diagonal().maxCoeff())) - 6);
    auto r = [quantum](double x) { return std::round(x / quantum) * quantum; };
    e.inertia_kg_m2 << r(I(0, 0)), r(I(1, 1)), r(I(2, 2)), r(I(0, 1)), r(I(0, 2)), r(I(1, 2));
    e.visual_file = spec.name + "/visual.obj";
    e.visual_file = spec.name + "/visual.obj";
    for (std::size_t k = 0; k < s.parts.size(); ++k) {
      Points pts = s.parts[k];
      for (auto& v : pts) v = (v - c).unaryExpr([](double x) { return round7(x); });
      bo::Mesh hull = bo::convex_hull(pts);
      if (hull.vertices.size() > 64) throw std::runtime_error(spec.name + ": part with more than 64 hull vertices");
      char fname[32];
      std::snprintf(fname, sizeof fname, "collision_%02d.obj", static_cast<int>(k));
      write_file(odir / fname, bo::obj_text(hull, "binpick object " + spec.name + ": convex collision part " +
                                                       std::to_string(k)));
      e.collision_files.push_back(spec.name + "/" + fname);
    }
    e.note = spec.note;
    cat.objects.push_back(e);
    char row[512];
    std::snprintf(row, sizeof row, "| %s | %s | %s | %.0f x %.0f x %.0f | %.0f | %d | %d |\n", e.name.c_str(),
                  e.category.c_str(), e.stands_for.c_str(), e.dimensions_m.x() * 1e3, e.dimensions_m.y() * 1e3,
                  e.dimensions_m.z() * 1e3, e.mass_kg * 1e3, e.parts(), rep.triangles);
    table += row;
    std::cout << row;
  }
  write_file(dir / "catalog.yaml", bo::catalog_yaml(cat));
  std::cout << cat.objects.size() << " objects written to " << dir.string() << "\n";
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    namespace fs = std::filesystem;
    bool graded = false;
    fs::path root = ".";
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--graded") graded = true;
      else if (arg == "-h" || arg == "--help") {
        std::cout << "Usage: make_objects [--graded] [ROOT]\n"
                     "Writes the built-in objects into ROOT/models/objects/ (default ROOT: .), or with\n"
                     "--graded the graded 5 x 5 set into ROOT/models/graded/. The same build writes the\n"
                     "same bytes.\n";
        return 0;
      } else root = arg;
    }
    if (graded) {
      const fs::path dir = root / "models" / "graded";
      const std::string table = write_library(dir, graded_specs());
      write_file(dir / "README.md", kGradedReadme + table);
      return 0;
    }
    const fs::path dir = root / "models" / "objects";
    const std::string table = write_library(dir, specs());
    write_file(dir / "README.md",
               "# Built-in objects\n\n"
               "Generated by `tools/make_objects.cpp` (`cmake --build build --target make_objects && "
               "build/tools/make_objects .`); do not edit by hand. Each folder holds `visual.obj` (closed, "
               "with the cavity for hollow items) and `collision_NN.obj` (convex parts, each the convex hull of "
               "its part's points, overlapping ~1 mm where they meet). Object frame: origin at the centre of "
               "mass, z up, resting on -z. Masses are the real items'; volume and inertia come from the visual "
               "mesh at uniform density (mass / volume). Compound shapes (pieces of one object that overlap by "
               "~1 mm) count the overlap twice, a negligible error. Sizes are the visual mesh's extent.\n\n"
               "MuJoCo 2.2.2 collides each mesh geom as its convex hull and gives a mesh resting on a plane at "
               "most three contacts (the deepest vertex and two hull neighbours); on a flat face those can sit "
               "on one side of the centre of mass and the object rocks for ever. The resting part with the "
               "largest footprint is therefore split into four quadrants (overlapping 1 mm), which gives up to "
               "twelve contacts around the centre of mass (tests/objects/mujoco_objects_test.cpp checks that "
               "all 50 come to rest).\n\n"
               "Every item fits the 85 mm gripper in at least one direction except where the real item does "
               "not: `coffee_can` (100 mm steel can) and `mesh_pencil_cup` (107 mm; its wall can be pinched at "
               "the rim, like `dog_bowl`, `pie_plates` and the cups).\n\n"
               "Categories: `apc2016` / `arc2017` are look-alikes of Amazon Picking Challenge 2016 and Amazon "
               "Robotics Challenge 2017 rigid items; `household` / `office` are everyday items.\n\n" +
                   table);
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << "make_objects: " << ex.what() << "\n";
    return 1;
  }
}
