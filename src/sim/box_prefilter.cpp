#include "binpick/sim/box_prefilter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace binpick::sim {
namespace {

// MuJoCo's own functions, saved before the table is wrapped.
mjfCollision original[mjNGEOMTYPES][mjNGEOMTYPES];
thread_local const BoxPrefilter* current = nullptr;

bool wrapped_type(int type) { return type == mjGEOM_MESH || type == mjGEOM_CYLINDER || type == mjGEOM_ELLIPSOID; }
bool boxed_type(int type) { return type != mjGEOM_PLANE && type != mjGEOM_HFIELD; }

}  // namespace

int prefiltered_collision(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2, mjtNum margin) {
  const BoxPrefilter* f = current;
  if (f && f->model_ == m && f->apart(d, g1, g2, margin)) return 0;
  return original[m->geom_type[g1]][m->geom_type[g2]](m, d, con, g1, g2, margin);
}

namespace {

void wrap_table() {
  // Once per process. A thread stepping another model meanwhile reads
  // either function, and both give the same contacts.
  static std::once_flag once;
  std::call_once(once, [] {
    for (int a = 0; a < mjNGEOMTYPES; ++a) {
      for (int b = 0; b < mjNGEOMTYPES; ++b) {
        original[a][b] = mjCOLLISIONFUNC[a][b];
        if (original[a][b] && boxed_type(a) && boxed_type(b) && (wrapped_type(a) || wrapped_type(b)))
          mjCOLLISIONFUNC[a][b] = prefiltered_collision;
      }
    }
  });
}

}  // namespace

BoxPrefilter::BoxPrefilter(const mjModel* model)
    : model_(model),
      centre_(3 * static_cast<std::size_t>(model->ngeom), 0.0),
      half_(3 * static_cast<std::size_t>(model->ngeom), 0.0) {
  const mjtNum inf = std::numeric_limits<mjtNum>::infinity();
  for (int g = 0; g < model->ngeom; ++g) {
    const mjtNum* s = model->geom_size + 3 * g;
    mjtNum* c = centre_.data() + 3 * g;
    mjtNum* h = half_.data() + 3 * g;
    switch (model->geom_type[g]) {
      case mjGEOM_SPHERE: h[0] = h[1] = h[2] = s[0]; break;
      case mjGEOM_CAPSULE: h[0] = h[1] = s[0]; h[2] = s[1] + s[0]; break;
      case mjGEOM_CYLINDER: h[0] = h[1] = s[0]; h[2] = s[1]; break;
      case mjGEOM_ELLIPSOID:
      case mjGEOM_BOX: std::copy(s, s + 3, h); break;
      case mjGEOM_MESH: {
        // The vertices are in the geom's frame (MuJoCo moves a mesh to its
        // own frame and the geom with it); the hull MPR tests is theirs.
        const int mesh = model->geom_dataid[g];
        mjtNum lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
        const float* v = model->mesh_vert + 3 * model->mesh_vertadr[mesh];
        for (int i = 0; i < model->mesh_vertnum[mesh]; ++i) {
          for (int k = 0; k < 3; ++k) {
            lo[k] = std::min<mjtNum>(lo[k], v[3 * i + k]);
            hi[k] = std::max<mjtNum>(hi[k], v[3 * i + k]);
          }
        }
        for (int k = 0; k < 3; ++k) {
          c[k] = 0.5 * (lo[k] + hi[k]);
          h[k] = 0.5 * (hi[k] - lo[k]);
        }
        break;
      }
      default: h[0] = h[1] = h[2] = inf;  // a plane, a height field: never apart
    }
  }
  wrap_table();
}

bool BoxPrefilter::apart(const mjData* d, int g1, int g2, mjtNum margin) const {
  ++asked_;
  const mjtNum* a = half_.data() + 3 * g1;
  const mjtNum* b = half_.data() + 3 * g2;
  if (!std::isfinite(a[0] + a[1] + a[2] + b[0] + b[1] + b[2])) return false;
  const mjtNum* Ra = d->geom_xmat + 9 * g1;  // row-major: column k is the geom's axis k in the world
  const mjtNum* Rb = d->geom_xmat + 9 * g2;
  // The boxes' centres in the world, their offset in box a's frame.
  mjtNum ca[3], cb[3], t_world[3], t[3];
  mju_rotVecMat(ca, centre_.data() + 3 * g1, Ra);
  mju_rotVecMat(cb, centre_.data() + 3 * g2, Rb);
  for (int k = 0; k < 3; ++k) t_world[k] = d->geom_xpos[3 * g2 + k] + cb[k] - d->geom_xpos[3 * g1 + k] - ca[k];
  mju_rotVecMatT(t, t_world, Ra);
  // R = Ra^T Rb: b's axes in a's frame; |R| grown a little so that parallel
  // edges do not make a zero cross product pass for a separating axis.
  mjtNum R[3][3], A[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      R[i][j] = Ra[i] * Rb[j] + Ra[3 + i] * Rb[3 + j] + Ra[6 + i] * Rb[6 + j];
      A[i][j] = std::abs(R[i][j]) + 1e-9;
    }
  }
  // Apart by more than the margin, and a micrometre for rounding.
  const mjtNum gap = margin + 1e-6;
  for (int i = 0; i < 3; ++i) {  // a's axes
    if (std::abs(t[i]) > a[i] + b[0] * A[i][0] + b[1] * A[i][1] + b[2] * A[i][2] + gap) return ++apart_, true;
  }
  for (int j = 0; j < 3; ++j) {  // b's axes
    const mjtNum tj = t[0] * R[0][j] + t[1] * R[1][j] + t[2] * R[2][j];
    if (std::abs(tj) > a[0] * A[0][j] + a[1] * A[1][j] + a[2] * A[2][j] + b[j] + gap) return ++apart_, true;
  }
  for (int i = 0; i < 3; ++i) {  // a's axis i x b's axis j
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const mjtNum dist = std::abs(t[i2] * R[i1][j] - t[i1] * R[i2][j]);
      const mjtNum ra = a[i1] * A[i2][j] + a[i2] * A[i1][j];
      const mjtNum rb = b[j1] * A[i][j2] + b[j2] * A[i][j1];
      if (dist > ra + rb + gap) return ++apart_, true;
    }
  }
  return false;
}

BoxPrefilter::Scope::Scope(const BoxPrefilter* filter) : before_(current) { current = filter; }
BoxPrefilter::Scope::~Scope() { current = before_; }

}  // namespace binpick::sim
