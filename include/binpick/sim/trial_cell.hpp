// The simulated cell behind the trial interfaces: a generated scene (the arm,
// the bin or the table, objects from a catalogue), its Kinect V1 and the
// physics as referee. One TrialCell per thread: it owns its model, state and
// renderer.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "binpick/objects/catalog.hpp"
#include "binpick/sim/arm.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/kinect_noise.hpp"
#include "binpick/sim/renderer.hpp"
#include "binpick/sim/scene_builder.hpp"
#include "binpick/sim/sleep.hpp"
#include "binpick/trial/attempt.hpp"

namespace binpick::sim {

struct TrialCellConfig {
  ArmLimits limits{3.14, 6.0};        ///< joint moves
  double linear_speed_m_s = 0.5;      ///< straight TCP moves without a guard (the lift): their peak speed (minimum jerk: 1.875 x the mean), (0, 2]
  /// The guarded descent moves as the real cell's does (the driver's
  /// urscript::guarded_descent, with driver::ArmConfig's numbers): speedl
  /// towards the target at descent_speed_m_s, ramped at descent_accel_m_s2,
  /// the last stretch at distance / descent_slowdown_s; on contact, stopl
  /// at descent_accel_m_s2.
  double descent_speed_m_s = 0.1;     ///< [m/s], (0, 0.25]
  double descent_accel_m_s2 = 0.5;    ///< [m/s^2], (0, 5]
  double descent_slowdown_s = 0.1;    ///< [s], (0, 1]
  double gripper_timeout_s = 1.0;     ///< longest wait for the fingers to stop after the command arrives, (0, 10]
  double gripper_speed_m_s = 0.15;    ///< how fast the opening changes, [0.02, 0.15] (2F-85: 20-150 mm/s)
  double holding_min_opening_m = 0.002;  ///< closed wider than this = "holding", [0, 0.085]
  /// Objects at rest leave the physics until touched (sim::Sleep);
  /// generate_scene turns it on once the scene has settled.
  SleepConfig sleep;
  synth::KinectNoiseConfig noise;     ///< the depth camera's noise (Kinect V1 by default)
  std::uint64_t noise_seed = 0;       ///< frame k uses derive(noise_seed, k)
  void validate() const;
};

/// How a cell differs from the nominal one in what a real cell's nobody
/// measured (issue 39 item 6): the objects' friction and mass, the camera's
/// calibration, the depth noise. The identity leaves the cell as it is.
struct CellVariation {
  double friction_scale = 1.0;  ///< every geom's sliding friction times this (every contact's), [0.1, 3]
  double mass_scale = 1.0;      ///< the objects' mass and inertia times this, [0.1, 3]
  double noise_scale = 1.0;     ///< the depth noise's axial sigma times this (KinectNoiseConfig), [0, 5]
  /// The camera pose the planner is given against the true one (a
  /// calibration error) in the camera's own frame: X_believed = X_true *
  /// camera_error (a rotation about its optical centre, a shift along its
  /// axes).
  Eigen::Isometry3d camera_error = Eigen::Isometry3d::Identity();
  /// "friction x1.12, mass x0.93, noise x1.05, camera 2.1 mm 0.6 deg".
  std::string text() const;
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// The declared distribution of CellVariation the band is drawn from: each
/// scale uniform in [1 - x, 1 + x], the camera's translation error uniform
/// in +-camera_m on each axis, its rotation about a uniformly random axis
/// by an angle uniform in [0, camera_deg].
struct CellUncertainty {
  /// 0: the nominal cell; k >= 1: the k-th draw, from a stream of its own
  /// (the same draw k for every experiment: one cell for a whole table).
  int draw = 0;
  double friction = 0.3;     ///< [0, 0.9]; issue 39: +-30 %
  double mass = 0.2;         ///< [0, 0.9]
  double noise = 0.3;        ///< [0, 0.9]
  double camera_m = 0.003;   ///< [m], [0, 0.05]: a hand-eye calibration's few millimetres
  double camera_deg = 1.0;   ///< [deg], [0, 10]: and its degree
  /// The variation of draw `draw` (the identity for draw 0).
  CellVariation variation() const;
  /// Throws std::invalid_argument naming the field (as an experiment's
  /// `band` block names it: band.friction, ...).
  void validate() const;
};

/// Thrown when a scene cannot be set up (objects that do not stay in the
/// task-space, start inside each other, or a contact buffer too small).
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TrialCell final : public trial::DepthSource,
                        public trial::Arm,
                        public trial::Gripper,
                        public trial::Referee {
 public:
  /// Builds `spec` (with the arm) and puts the arm at home, gripper open.
  TrialCell(const SceneSpec& spec, const objects::Catalog& catalog, const TrialCellConfig& config);
  /// A cell of `scene`'s compiled model (copied, not compiled again) in
  /// `scene`'s state (copy_state_from), with `config`.
  TrialCell(const TrialCell& scene, const TrialCellConfig& config);
  ~TrialCell() override;

  mjModel* model() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  const SceneSpec& spec() const { return spec_; }
  SimArm& sim_arm() { return *arm_; }
  /// The interfaces, for run_attempt / run_clear.
  trial::Cell cell();
  const trial::Workspace& workspace() const { return workspace_; }
  /// The object bodies, in spec order.
  const std::vector<int>& object_bodies() const { return object_bodies_; }
  /// The object a geom belongs to (an index into object_bodies()), -1 for none.
  int geom_object(int geom) const { return geom_object_.at(static_cast<std::size_t>(geom)); }
  /// Where a ray straight down from `from` first meets a geom: the height of
  /// its surface there [m, world z]; -infinity where the ray misses it.
  double surface_below(int geom, const Eigen::Vector3d& from) const;
  /// Whether a geom belongs to the arm or the gripper.
  bool robot_geom(int geom) const {
    const Part p = geom_part_.at(static_cast<std::size_t>(geom));
    return p != Part::kEnvironment && p != Part::kObject;
  }
  /// Speed of the fastest object point [m/s] (COM speed + spin x radius).
  double max_object_speed() const;
  /// Steps until every object is at rest for 0.1 s (max_object_speed below
  /// `speed_m_s`) or `timeout_s` passed; returns whether it came to rest.
  bool settle(double speed_m_s, double timeout_s);
  /// Pairs of objects penetrating deeper than `depth_m`, as text ("" if none).
  std::string penetrations(double depth_m) const;
  /// Sleeping objects from now on with `config` (replacing any earlier
  /// sleep; every object wakes first), or none when !config.enabled.
  void set_sleep(const SleepConfig& config);
  /// Takes the whole state of `other`, a cell of the same spec and catalogue
  /// without sleep (the simulation's data, warnings, gripper command, frame
  /// count, objects out of play): from here on this cell steps bit for bit
  /// as `other` would. Throws std::invalid_argument when the models differ
  /// in size or either sleeps.
  void copy_state_from(const TrialCell& other);
  /// The sleeping objects; nullptr when sleep is off.
  const Sleep* sleep() const { return sleep_.get(); }
  /// Called after every physics step (e.g. a video recorder); empty: none.
  void set_step_hook(std::function<void()> hook) { step_hook_ = std::move(hook); }
  /// Objects that have left the cell (out of play, see kOutOfPlay*): each is
  /// stopped once when it leaves, then falls to the ground and stays there.
  int out_of_play() const;
  /// An object whose origin is further than this from the arm's base
  /// horizontally, or lower than kOutOfPlayBelow_m, is out of play: past
  /// the drop box and the task-space, falling to the ground or on it.
  static constexpr double kOutOfPlayRadius_m = 1.2;
  static constexpr double kOutOfPlayBelow_m = -0.35;  ///< 15 cm under the drop box floor
  /// An RGB frame of a camera of the cell: "kinect" or "overview" (for
  /// pictures and videos).
  cv::Mat3b render_rgb(const std::string& camera = "kinect");
  /// A frame of any camera of the cell (the bin's kinect_tilted, say) as it
  /// is now, noise-free, at the Kinect's 640 x 480, and that camera's model.
  /// Throws ModelError for a camera the cell does not have.
  Frame render_camera(const std::string& camera, const RenderRequest& request);
  CameraModel camera_model_of(const std::string& camera);
  /// What the Kinect sees now, as the index of the object at each pixel
  /// (into object_bodies()), -1 for anything else: ground truth, for the
  /// simulation's own planners.
  cv::Mat1i object_segmentation();

  /// This cell from now on as `variation` says (scaled from the model as
  /// built; a second call replaces the first): the objects' friction and
  /// mass in the model, the depth noise and the camera pose that capture()
  /// hands the planner. The scene's state is untouched.
  void vary(const CellVariation& variation);
  const CellVariation& variation() const { return variation_; }

  const TrialCellConfig& config() const { return config_; }
  /// The Kinect's true model and the task-space's region in its image
  /// (what capture() returns with each frame, but for a camera error that
  /// vary() set), without rendering.
  const CameraModel& kinect_model() const { return camera_model_; }
  const RegionOfInterest& roi() const { return roi_; }
  /// Closed wider than this is holding() [m].
  double holding_min_opening() const { return config_.holding_min_opening_m; }
  /// The normal force of every contact of the arm or the gripper with the
  /// cell's fixed geometry (bin, table, ground, stand) now [N].
  double environment_contact_force() const;
  /// The force and the moment about `point_world` of every contact on the
  /// arm and the gripper now, world frame [N, N m].
  Eigen::Matrix<double, 6, 1> robot_contact_wrench(const Eigen::Vector3d& point_world) const;
  /// The torques the arm's joints are driven with now [N m]: the servos'
  /// and the gravity and Coriolis compensation's (SimArm::step).
  robot::Joints arm_torques() const;
  /// The fastest point of object `name` [m/s]; throws std::invalid_argument
  /// for an unknown name.
  double object_speed(const std::string& name) const;
  /// A joint move to q (as move_to() after its IK) timed by `limits`: what
  /// a movej sent to the virtual cell runs.
  trial::MotionStatus move_joints(const robot::Joints& q, const ArmLimits& limits);
  /// The speeds of straight moves from now on (a program's own, in the
  /// virtual cell): the unguarded moves' peak speed and the guarded
  /// descent's speed and acceleration, in the ranges of TrialCellConfig.
  void set_linear_speeds(double linear_speed_m_s, double descent_speed_m_s, double descent_accel_m_s2);
  // trial::DepthSource
  trial::DepthFrame capture() override;
  // trial::Arm
  bool reachable(const Eigen::Isometry3d& X_world_tcp) const override;
  std::string meets_cell(const Eigen::Isometry3d& X_world_tcp) const override;
  trial::MotionStatus move_to(const Eigen::Isometry3d& X_world_tcp) override;
  trial::MotionStatus move_linear(const Eigen::Isometry3d& X_world_tcp, double force_limit_n,
                                  trial::ContactReport* contact) override;
  trial::MotionStatus move_home() override;
  Eigen::Isometry3d home_tcp() const override { return home_; }
  Eigen::Isometry3d tcp() const override;
  // trial::Gripper
  void open(double opening_m) override;
  void close(double force_n) override;
  double opening() const override;
  bool holding() const override;
  double max_opening() const override { return 0.085; }
  // trial::Referee
  std::vector<trial::ObjectView> objects() const override;
  std::string object_near(const Eigen::Vector3d& point_world) const override;
  void wait(double seconds) override;
  std::string failure() override;
  double time_s() const override;
  /// Puts the object on the ground far behind the overview camera, out of
  /// play and out of every camera's view, where it rests (and sleeps) on
  /// its own: objects let go into the drop box do not pile up in it (a
  /// standing 21 cm bottle stands 9 cm out of the 12 cm box, and the next
  /// objects land on it). Throws std::invalid_argument for an unknown name.
  void take_out(const std::string& object) override;

 private:
  TrialCell(const SceneSpec& spec, const TrialCellConfig& config, ModelPtr model);
  enum class Part : unsigned char { kEnvironment, kArm, kGripper, kLeftFinger, kRightFinger, kObject };
  void step();
  void after_step();
  /// The pose now with its kinematics (all a picture needs), in view_;
  /// data_ is left untouched.
  mjData* view();
  /// The arm at q against the cell's fixed geometry: what of it would be
  /// in what, "" when clear (uses view_).
  std::string cell_hit(const robot::Joints& q) const;
  /// The nearest joint solution for X_world_tcp with the arm clear of the
  /// cell; nullopt when none is, with the nearest's hit in `hit`.
  std::optional<robot::Joints> clear_solution(const Eigen::Isometry3d& X_world_tcp, std::string* hit) const;
  void drive_gripper(double target_opening_m, double force_n);
  std::string contact_text(int contact) const;
  void wait_still();
  bool in_task_space(const Eigen::Vector3d& p) const;

  SceneSpec spec_;
  TrialCellConfig config_;
  CellVariation variation_;
  std::vector<double> built_friction_, built_mass_, built_inertia_;  // the objects' as built, for vary()
  ModelPtr model_;
  DataPtr data_;
  DataPtr view_;  ///< data_'s pose for pictures and depth frames (see view())
  std::unique_ptr<SimArm> arm_;
  std::unique_ptr<Sleep> sleep_;
  std::unique_ptr<BoxPrefilter> prefilter_;
  std::unique_ptr<Renderer> renderer_;
  int camera_ = -1;
  CameraModel camera_model_;
  RegionOfInterest roi_;
  trial::Workspace workspace_;
  Eigen::Isometry3d home_ = Eigen::Isometry3d::Identity();
  robot::Joints home_joints_;
  std::vector<int> arm_dofs_;
  std::vector<int> object_bodies_;
  std::vector<double> object_radius_;  ///< bounding radius about the COM [m]
  std::vector<Part> geom_part_;
  std::vector<int> geom_object_;       ///< index into object_bodies_, -1 otherwise
  Eigen::Vector3d drop_lo_, drop_hi_;  ///< the drop zone, world, axis-aligned
  double grip_force_n_ = 60.0;
  double command_opening_ = 0.085;
  std::uint64_t frames_ = 0;
  std::function<void()> step_hook_;
  std::vector<char> out_of_play_;  ///< per object
  int taken_out_ = 0;              ///< objects put aside by take_out()
  int warnings_seen_[mjNWARNING] = {};
};

/// How objects are put in the task-space.
enum class Arrangement { kClutter, kSeparated };
const char* to_string(Arrangement a);

/// What a separated scene promises. kStrict: every object's footprint at
/// least min_gap_m from every other and wall_gap_m inside the task-space's
/// edges, measured once the scene has settled (a scene that cannot meet it
/// is a SceneError: too many objects for the floor). kCrowded (what
/// separated meant before the strict rule): where they do not all fit the
/// gap is halved twice and then
/// dropped, and then the footprints are shrunk in 4 % steps (to 80 %), so
/// that in a full task-space objects touch.
enum class Separation { kStrict, kCrowded };
const char* to_string(Separation s);

struct SceneGenConfig {
  std::string environment = "bin";   ///< "bin" or "table"
  Arrangement arrangement = Arrangement::kClutter;
  int objects = 10;                  ///< [1, 60]
  std::vector<std::string> pool;     ///< catalogue names to draw from; empty: the whole catalogue
  bool keep_first = false;           ///< always draw pool[0] (the object being tried)
  double rest_speed_m_s = 0.005;     ///< at rest below this
  double settle_timeout_s = 3.0;     ///< longest settle of the whole scene [s] (a rolling cylinder never rests)
  int max_redrops = 3;               ///< rounds of dropping again the objects that left the task-space
  int max_tries = 5;                 ///< scenes tried (seeds derived from the seed) before giving up, [1, 100]
  /// Clutter drops each object at a random point within this fraction of
  /// the room the walls leave it, around the task-space's centre, (0, 1]: 1
  /// the whole task-space; the isolation table drops one object near the
  /// centre (0.25), so that it shows the object's resting poses, not a wall.
  double drop_spread = 1.0;
  Separation separation = Separation::kStrict;
  /// Separated: the footprints at least this far apart [m], [0, 0.1].
  /// Default: a finger's thickness along the closing direction (12 mm) and
  /// the paper's 2 cm clearance beside it, so that a finger fits between
  /// any two neighbours.
  double min_gap_m = 0.032;
  /// Separated: the footprints at least this far inside the task-space's
  /// edges (the bin's walls) [m], [0, 0.1]; default as min_gap_m: a finger
  /// fits between an object and a wall.
  double wall_gap_m = 0.032;
  /// Draw only objects whose middle dimension is at most this [m] (they fit
  /// the gripper in their resting pose); 0: no limit.
  double max_middle_dimension_m = 0.0;
  /// Draw only objects whose smallest dimension is at least this [m] (they
  /// stand above the planner's depth margin); 0: no limit.
  double min_smallest_dimension_m = 0.0;
  void validate() const;
};

/// The catalogue entries a scene draws from: config.pool (or the whole
/// catalogue) less those outside the dimension limits. Throws
/// std::invalid_argument for a name the catalogue does not have.
std::vector<const objects::CatalogEntry*> resolve_pool(const SceneGenConfig& config, const objects::Catalog& catalog);

/// Draws the objects (without repeats while the pool lasts) and their poses
/// from `seed`, builds the cell and settles it: clutter drops them in random
/// poses above the task-space; separated stands them apart in their natural
/// pose with a random yaw (now and then touching). Objects that leave the
/// task-space are dropped again; the scene is then checked (all in the
/// task-space, none inside another, contact buffer large enough). Throws
/// SceneError when a scene cannot be made from this seed. A scene that fails
/// its checks is drawn again from a seed derived from `seed` (up to
/// max_tries); `retries` (optional) says why each earlier try failed.
std::unique_ptr<TrialCell> generate_scene(const SceneGenConfig& config, const objects::Catalog& catalog,
                                          std::uint64_t seed, const TrialCellConfig& cell_config,
                                          std::string* retries = nullptr);
/// A made scene once more, for another method: what generate_scene gives
/// for `cell_config` when `scene` came from it with a config that differs
/// at most in the noise model and sleep (the compiled model and the
/// settled state copied, nothing compiled or run again: a repeat's scene
/// is made once for all its methods).
std::unique_ptr<TrialCell> copy_scene(const TrialCell& scene, const TrialCellConfig& cell_config);

/// How far apart the objects in the task-space stand now, seen from above
/// (an object's footprint: the convex hull of its collision meshes'
/// vertices projected on the floor); NaN gaps with fewer than two objects,
/// and NaN throughout with none.
trial::SceneLayout measure_separation(const TrialCell& cell);

}  // namespace binpick::sim
