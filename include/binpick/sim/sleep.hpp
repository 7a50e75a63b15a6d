// Sleeping objects: a group of touching objects that has been at rest for a
// while leaves the physics (no collision tests, no contacts to solve) until
// something awake touches one of them, as Bullet's deactivation and PhysX's
// sleeping do. MuJoCo 2.2.2 has no sleeping; this is built on what it has:
//
// - a sleeping object's collision geoms get contype = kSleepBit and
//   conaffinity 0, and every awake geom that can move (the other objects,
//   the arm, the gripper, mocap bodies) has kSleepBit in its conaffinity, so a
//   sleeper is tested against awake bodies only: never against the bin, the
//   table or another sleeper;
// - each step runs mj_step1 (positions, velocities, collisions), wakes the
//   group of every sleeper that has a contact and, if any woke, runs
//   mj_step1 again so that the step is solved with the woken objects' own
//   contacts; then mj_step2 (forces, constraints, Euler integration);
// - a sleeper's pose is put back after the step and its velocity kept at
//   zero, so gravity does not move it;
// - objects fall asleep together: a group is a set of objects connected by
//   object-object contacts, and it sleeps when every one of them is at rest
//   (below) and none touches the arm or the gripper (touching them also
//   restarts an object's still spell, so one let go falls). Objects that were
//   touching when they fell asleep wake together, so one that rests on
//   another is never left hanging when the one below is picked.
//
// "At rest" is judged by displacement, not speed: MuJoCo's soft contacts
// keep objects in a pile trembling at a few mm/s (a long brush turning
// back and forth at 0.03 rad/s) without going anywhere. An object is at
// rest when no point of it has left a ball of SleepConfig::motion_m around
// where it was SleepConfig::time_s ago (a still spell: a point leaving the
// ball starts a new spell from the current pose).
//
// The model's geom masks are changed while a Sleep exists and put back by
// its destructor. Nothing else may write a sleeper's pose:
// wake it first.
#pragma once

#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

namespace binpick::sim {

struct SleepConfig {
  bool enabled = true;
  /// At rest: no point of the object moved more than this [m], (0, 0.01] ...
  double motion_m = 0.0015;
  /// ... in this long, and so every object of the group [s], [0.01, 10].
  /// The defaults allow 5 mm/s on average, generate_scene's rest speed,
  /// over a spell longer than a half-swing of a rocking object.
  double time_s = 0.3;
  void validate() const;
};

class Sleep {
 public:
  /// The contact-filter bit of sleeping geoms; models must not use it.
  static constexpr int kSleepBit = 1 << 30;

  /// `objects`: the bodies that may sleep, each with one free joint. Throws
  /// std::invalid_argument for a body that has no free joint, or a model
  /// that uses kSleepBit or an integrator other than Euler.
  Sleep(mjModel* model, std::vector<int> objects, const SleepConfig& config);
  ~Sleep();
  Sleep(const Sleep&) = delete;
  Sleep& operator=(const Sleep&) = delete;

  /// One physics step of `data` (instead of mj_step).
  void step(mjData* data);
  /// Wakes every sleeper (e.g. before poses are written, or before checks
  /// that need every contact) and recomputes the contacts (mj_forward).
  /// They fall asleep again by the rules above.
  void wake_all(mjData* data);
  /// Wakes one sleeper (before its pose is written), alone; the others
  /// wake by the rules above if it touches them. Nothing if it is awake.
  void wake(std::size_t object);

  /// Objects asleep now.
  int asleep() const;
  bool asleep(std::size_t object) const { return bodies_[object].asleep; }
  /// Times a group woke because something touched it.
  std::uint64_t wakes() const { return wakes_; }
  /// Of the object-steps taken so far, the share spent asleep, [0, 1].
  double asleep_share() const {
    return steps_ && !bodies_.empty() ? double(asleep_steps_) / (double(steps_) * double(bodies_.size())) : 0.0;
  }
  const SleepConfig& config() const { return config_; }

 private:
  struct Body {
    int body = -1;
    int qpos = -1;  ///< address of the free joint's 7 qpos
    int dof = -1;   ///< address of its 6 dofs
    double radius_m = 0.0;  ///< bounding radius about the body's origin
    mjtNum since[7] = {};   ///< qpos where the current still spell began
    std::vector<int> geoms;  ///< collision geoms (contype or conaffinity set)
    std::vector<int> contype, conaffinity;  ///< their awake masks
    bool asleep = false;
    int group = -1;
    int calm_steps = 0;     ///< steps of the current still spell
    mjtNum pose[7] = {};  ///< qpos while asleep
  };
  bool wake_touched(const mjData* d);
  void wake_one(std::size_t i);
  void fall_asleep(mjData* d, std::size_t i, int group);
  void update(mjData* d);
  int find(int i);

  mjModel* m_;
  SleepConfig config_;
  std::vector<Body> bodies_;
  std::vector<int> object_of_body_;  ///< body id -> index in bodies_, -1 otherwise
  std::vector<int> object_of_geom_;  ///< geom id -> index in bodies_, -1 otherwise
  std::vector<char> robot_body_;     ///< moving bodies that are not objects (arm, gripper, mocap)
  std::vector<int> marked_;          ///< geoms given kSleepBit in their conaffinity
  std::vector<int> parent_;          ///< union-find over bodies_, per step
  std::vector<char> held_;           ///< per group root: touches the robot or is not calm
  int need_steps_ = 1;
  int next_group_ = 0;
  int asleep_ = 0;
  std::uint64_t wakes_ = 0;
  std::uint64_t steps_ = 0, asleep_steps_ = 0;
};

}  // namespace binpick::sim
