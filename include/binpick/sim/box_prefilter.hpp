// A cheaper first look in front of MuJoCo's convex collision tests.
//
// MuJoCo 2.2.2 sends every geom pair whose bounding spheres come within the
// contact margin to its narrow phase; for a mesh that is libccd's MPR, about
// 0.6 us a pair, and in a trial nine of ten such calls find nothing (a
// part of an object tested against each of the bin's five boxes whenever it
// lies within the half-diagonal of the floor). A BoxPrefilter keeps, for each
// geom of one model, the box about it in its own frame (a mesh's vertex
// bounds, a primitive's extent) and answers "no contact" where the two boxes,
// grown by the margin, are apart along one of the 15 separating axes of two
// boxes: the narrow phase would have found no contact there either, so the
// contacts, and the simulation, are unchanged bit for bit.
//
// It works through MuJoCo's public table of collision functions
// (mjCOLLISIONFUNC): on first use every pair with a mesh, cylinder or
// ellipsoid (and no plane or height field) is wrapped, and the wrapper asks
// the filter made current on this thread by a Scope, if it is of the same
// model; without one it calls MuJoCo's function straight away.
#pragma once

#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

namespace binpick::sim {

class BoxPrefilter {
 public:
  /// The geoms' boxes of `model`, which must outlive the filter and keep its
  /// geoms (their sizes, meshes and frames) as they are.
  explicit BoxPrefilter(const mjModel* model);

  /// True where g1 and g2 of `data`'s current poses are farther apart than
  /// `margin` [m] by their boxes: no contact is possible.
  bool apart(const mjData* data, int g1, int g2, mjtNum margin) const;

  const mjModel* model() const { return model_; }
  /// Pairs asked about and found apart since the filter was made.
  std::uint64_t asked() const { return asked_; }
  std::uint64_t found_apart() const { return apart_; }

  /// Makes `filter` current on this thread for its lifetime (nullptr: none);
  /// the one before is current again after it.
  class Scope {
   public:
    explicit Scope(const BoxPrefilter* filter);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    const BoxPrefilter* before_;
  };

 private:
  friend int prefiltered_collision(const mjModel*, const mjData*, mjContact*, int, int, mjtNum);
  const mjModel* model_;
  std::vector<mjtNum> centre_;  ///< the box's centre in the geom's frame (ngeom x 3)
  std::vector<mjtNum> half_;    ///< its half extents (ngeom x 3)
  mutable std::uint64_t asked_ = 0;
  mutable std::uint64_t apart_ = 0;
};

}  // namespace binpick::sim
