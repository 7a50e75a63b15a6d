#include "binpick/sim/trial_cell.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "binpick/objects/mesh.hpp"
#include "core/rng.hpp"
#include "core/validate.hpp"

namespace binpick::sim {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr double kHomeHeight_m = 0.18;  // TCP above the drop zone's top

// MuJoCo's warnings are read from mjData's counters; printing them from the
// global handler would only interleave threads' output.
void quiet_warning(const char*) {}

int find(const mjModel* m, mjtObj type, const char* name) { return mj_name2id(m, type, name); }

bool descends_from(const mjModel* m, int body, int ancestor) {
  for (int b = body; b > 0; b = m->body_parentid[b])
    if (b == ancestor) return true;
  return ancestor == 0;
}

double minimum_jerk(double s) { return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s); }

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

void TrialCellConfig::validate() const {
  detail::check_range("cell.linear_speed_m_s", linear_speed_m_s, 0.0, 2.0, true);
  detail::check_range("cell.descent_speed_m_s", descent_speed_m_s, 0.0, 0.25, true);
  detail::check_range("cell.descent_accel_m_s2", descent_accel_m_s2, 0.0, 5.0, true);
  detail::check_range("cell.descent_slowdown_s", descent_slowdown_s, 0.0, 1.0, true);
  detail::check_range("cell.gripper_timeout_s", gripper_timeout_s, 0.0, 10.0, true);
  detail::check_range("cell.gripper_speed_m_s", gripper_speed_m_s, 0.02, 0.15);
  detail::check_range("cell.holding_min_opening_m", holding_min_opening_m, 0.0, 0.085);
  detail::check_range("cell.limits.max_velocity_rad_s", limits.max_velocity_rad_s, 0.0, 3.15, true);
  detail::check_range("cell.limits.max_acceleration_rad_s2", limits.max_acceleration_rad_s2, 0.0, 40.0, true);
  sleep.validate();
}

void CellVariation::validate() const {
  detail::check_range("variation.friction_scale", friction_scale, 0.1, 3.0);
  detail::check_range("variation.mass_scale", mass_scale, 0.1, 3.0);
  detail::check_range("variation.noise_scale", noise_scale, 0.0, 5.0);
  if (!camera_error.matrix().allFinite()) throw std::invalid_argument("variation.camera_error is not finite");
}

std::string CellVariation::text() const {
  const double mm = 1000.0 * camera_error.translation().norm();
  const double deg = Eigen::AngleAxisd(camera_error.linear()).angle() * 180.0 / M_PI;
  char out[160];
  std::snprintf(out, sizeof out, "friction x%.2f, mass x%.2f, noise x%.2f, camera %.1f mm %.2f deg", friction_scale,
                mass_scale, noise_scale, mm, deg);
  return out;
}

void CellUncertainty::validate() const {
  detail::check_int_range("band.draw", draw, 0, 1000000);
  detail::check_range("band.friction", friction, 0.0, 0.9);
  detail::check_range("band.mass", mass, 0.0, 0.9);
  detail::check_range("band.noise", noise, 0.0, 0.9);
  detail::check_range("band.camera_m", camera_m, 0.0, 0.05);
  detail::check_range("band.camera_deg", camera_deg, 0.0, 10.0);
}

CellVariation CellUncertainty::variation() const {
  validate();
  CellVariation v;
  if (draw == 0) return v;
  // Its own stream, the same for every experiment: draw k is one cell.
  detail::Rng rng(detail::derive_seed(0xce11'0000ull, static_cast<std::uint64_t>(draw)));
  v.friction_scale = rng.uniform(1.0 - friction, 1.0 + friction);
  v.mass_scale = rng.uniform(1.0 - mass, 1.0 + mass);
  v.noise_scale = rng.uniform(1.0 - noise, 1.0 + noise);
  Eigen::Vector3d t;
  for (int i = 0; i < 3; ++i) t[i] = rng.uniform(-camera_m, camera_m);
  // A uniformly random axis: a direction uniform on the sphere.
  const double z = rng.uniform(-1.0, 1.0), phi = rng.uniform(0.0, 2.0 * M_PI);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const Eigen::Vector3d axis(r * std::cos(phi), r * std::sin(phi), z);
  const double angle = rng.uniform(0.0, camera_deg) * M_PI / 180.0;
  v.camera_error.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  v.camera_error.translation() = t;
  return v;
}

TrialCell::TrialCell(const SceneSpec& spec, const objects::Catalog& catalog, const TrialCellConfig& config)
    : TrialCell(spec, config, [&] {
        if (!spec.arm) throw std::invalid_argument("a trial cell needs the arm (SceneSpec::arm)");
        mju_user_warning = quiet_warning;
        return load_scene(spec, catalog);
      }()) {}

TrialCell::TrialCell(const TrialCell& scene, const TrialCellConfig& config)
    : TrialCell(scene.spec_, config, ModelPtr(mj_copyModel(nullptr, scene.model_.get()), mj_deleteModel)) {
  copy_state_from(scene);
}

TrialCell::TrialCell(const SceneSpec& spec, const TrialCellConfig& config, ModelPtr model)
    : spec_(spec), config_(config), model_(std::move(model)), data_(nullptr, mj_deleteData),
      view_(nullptr, mj_deleteData) {
  config_.validate();
  if (!spec_.arm) throw std::invalid_argument("a trial cell needs the arm (SceneSpec::arm)");
  if (!model_) throw ModelError("a trial cell without a model (mj_copyModel failed?)");
  data_ = make_data(model_.get());
  view_ = make_data(model_.get());
  mjModel* m = model_.get();
  arm_ = std::make_unique<SimArm>(m, data_.get(),
                                  robot::ArmModel::from_urdf_file(data_dir() + "/models/ur5/ur5.urdf"));
  renderer_ = make_renderer(RenderBackend::kOsmesa, kWidth, kHeight);
  camera_ = camera_id(m, "kinect");
  prefilter_ = std::make_unique<BoxPrefilter>(m);
  arm_->set_prefilter(prefilter_.get());

  for (const auto& name : arm_->arm().joint_names()) arm_dofs_.push_back(model_->jnt_dofadr[find(m, mjOBJ_JOINT, name.c_str())]);

  // Which part of the cell each geom belongs to.
  const int gripper = find(m, mjOBJ_BODY, "gripper");
  const int left = find(m, mjOBJ_BODY, "finger_left");
  const int right = find(m, mjOBJ_BODY, "finger_right");
  const int base = find(m, mjOBJ_BODY, arm_->arm().base_link().c_str());
  if (gripper < 0 || left < 0 || right < 0 || base < 0) throw ModelError("the scene has no gripper or arm bodies");
  for (const auto& o : spec_.objects) {
    const int b = find(m, mjOBJ_BODY, o.body_name.c_str());
    if (b < 0) throw ModelError("the scene has no object body '" + o.body_name + "'");
    object_bodies_.push_back(b);
    object_radius_.push_back(0.0);
    out_of_play_.push_back(0);
  }
  geom_part_.assign(static_cast<std::size_t>(m->ngeom), Part::kEnvironment);
  geom_object_.assign(static_cast<std::size_t>(m->ngeom), -1);
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    Part part = Part::kEnvironment;
    if (descends_from(m, b, left)) part = Part::kLeftFinger;
    else if (descends_from(m, b, right)) part = Part::kRightFinger;
    else if (descends_from(m, b, gripper)) part = Part::kGripper;
    else if (descends_from(m, b, base)) part = Part::kArm;
    for (std::size_t i = 0; i < object_bodies_.size(); ++i) {
      if (b == object_bodies_[i]) {
        part = Part::kObject;
        geom_object_[static_cast<std::size_t>(g)] = static_cast<int>(i);
        // Bounding radius about the body's COM from the geom's bounding sphere.
        const Eigen::Vector3d gp(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
        const Eigen::Vector3d ip(m->body_ipos[3 * b], m->body_ipos[3 * b + 1], m->body_ipos[3 * b + 2]);
        object_radius_[i] = std::max(object_radius_[i], (gp - ip).norm() + m->geom_rbound[g]);
      }
    }
    geom_part_[static_cast<std::size_t>(g)] = part;
  }

  // The workspace: the task-space site, the bin's walls when there are some.
  const int task = find(m, mjOBJ_SITE, "task_space");
  if (task < 0) throw ModelError("the scene has no site 'task_space'");
  mj_kinematics(m, data_.get());
  workspace_.task_centre_m = Eigen::Vector3d(data_->site_xpos[3 * task], data_->site_xpos[3 * task + 1],
                                             data_->site_xpos[3 * task + 2]);
  workspace_.task_half_extent_m = Eigen::Vector2d(m->site_size[3 * task], m->site_size[3 * task + 1]);
  workspace_.floor_z_m = workspace_.task_centre_m.z();
  const int wall = find(m, mjOBJ_GEOM, "bin_wall_near");
  workspace_.walls = wall >= 0;
  if (workspace_.walls) workspace_.wall_height_m = data_->geom_xpos[3 * wall + 2] + m->geom_size[3 * wall + 2] - workspace_.floor_z_m;

  const int drop = find(m, mjOBJ_SITE, "drop_zone");
  if (drop < 0) throw ModelError("the scene has no site 'drop_zone'");
  for (int k = 0; k < 3; ++k) {
    drop_lo_[k] = data_->site_xpos[3 * drop + k] - m->site_size[3 * drop + k] - 0.01;
    drop_hi_[k] = data_->site_xpos[3 * drop + k] + m->site_size[3 * drop + k] + 0.01;
  }

  // Home: over the drop box, the tool pointing down as at the ready pose,
  // out of the camera's view of the task-space.
  arm_->set_joints(ready_joints());
  home_ = arm_->tcp();
  home_.translation() = 0.5 * (drop_lo_ + drop_hi_);
  home_.translation().z() = drop_hi_.z() + kHomeHeight_m;
  const auto q = arm_->solve(home_);
  if (!q) throw ModelError("the arm cannot reach its home over the drop box");
  home_joints_ = *q;
  arm_->set_joints(home_joints_);
  arm_->command_gripper(max_opening(), grip_force_n_);
  command_opening_ = max_opening();
  const int lf = m->jnt_qposadr[find(m, mjOBJ_JOINT, "finger_left")];
  const int rf = m->jnt_qposadr[find(m, mjOBJ_JOINT, "finger_right")];
  data_->qpos[lf] = data_->qpos[rf] = 0.0;  // open
  mj_forward(m, data_.get());
  camera_model_ = camera_model(m, data_.get(), camera_, kWidth, kHeight);
  roi_ = task_space_roi(m, data_.get(), camera_model_);
  set_sleep(config_.sleep);
}

TrialCell::~TrialCell() {
  if (arm_) arm_->set_sleep(nullptr);
}

void TrialCell::set_sleep(const SleepConfig& config) {
  config.validate();
  arm_->set_sleep(nullptr);
  if (sleep_) sleep_->wake_all(data_.get());
  sleep_.reset();
  config_.sleep = config;
  if (!config.enabled) return;
  sleep_ = std::make_unique<Sleep>(model_.get(), object_bodies_, config);
  arm_->set_sleep(sleep_.get());
}

void TrialCell::copy_state_from(const TrialCell& other) {
  const mjModel* a = model_.get();
  const mjModel* b = other.model_.get();
  if (a->nq != b->nq || a->nv != b->nv || a->nbody != b->nbody || a->ngeom != b->ngeom || a->nu != b->nu ||
      a->na != b->na || a->nmocap != b->nmocap || object_bodies_ != other.object_bodies_)
    throw std::invalid_argument("TrialCell::copy_state_from: another model");
  if (sleep_ || other.sleep_) throw std::invalid_argument("TrialCell::copy_state_from: a sleeping cell");
  mj_copyData(data_.get(), a, other.data_.get());
  mj_copyData(view_.get(), a, other.view_.get());
  grip_force_n_ = other.grip_force_n_;
  command_opening_ = other.command_opening_;
  frames_ = other.frames_;
  out_of_play_ = other.out_of_play_;
  taken_out_ = other.taken_out_;
  std::copy(std::begin(other.warnings_seen_), std::end(other.warnings_seen_), std::begin(warnings_seen_));
}

trial::Cell TrialCell::cell() {
  trial::Cell c;
  c.depth = this;
  c.arm = this;
  c.gripper = this;
  c.referee = this;
  c.workspace = workspace_;
  return c;
}

void TrialCell::step() {
  arm_->step();
  after_step();
}

void TrialCell::after_step() {
  // An object flung out of the cell is out of the trial. It is stopped as it
  // leaves: MuJoCo's Euler integrator adds energy to a thin body spinning fast
  // in free flight (a screwdriver squeezed out of the fingers at 66 rad/s
  // spun up to 10^6 rad/s in 1.5 s and ended its run with a bad-QACC
  // warning). Stopped, it falls to the ground and rests there.
  for (std::size_t i = 0; i < object_bodies_.size(); ++i) {
    const int joint = model_->body_jntadr[object_bodies_[i]];
    const mjtNum* p = data_->qpos + model_->jnt_qposadr[joint];
    const bool out = std::hypot(p[0], p[1]) > kOutOfPlayRadius_m || p[2] < kOutOfPlayBelow_m;
    if (out && !out_of_play_[i]) {
      mjtNum* v = data_->qvel + model_->jnt_dofadr[joint];
      std::fill(v, v + 6, 0.0);
    }
    out_of_play_[i] = out;  // back in play when put back (a scene's re-drop)
  }
  if (step_hook_) step_hook_();
}

int TrialCell::out_of_play() const {
  return static_cast<int>(std::count(out_of_play_.begin(), out_of_play_.end(), 1));
}

double TrialCell::max_object_speed() const {
  double fastest = 0.0;
  for (std::size_t i = 0; i < object_bodies_.size(); ++i) {
    const int dof = model_->jnt_dofadr[model_->body_jntadr[object_bodies_[i]]];
    const Eigen::Map<const Eigen::Vector3d> v(data_->qvel + dof), w(data_->qvel + dof + 3);
    fastest = std::max(fastest, v.norm() + w.norm() * object_radius_[i]);
  }
  return fastest;
}

bool TrialCell::settle(double speed_m_s, double timeout_s) {
  const double dt = model_->opt.timestep;
  const int need = static_cast<int>(std::ceil(0.1 / dt));
  int calm = 0;
  for (double t = 0; t < timeout_s; t += dt) {
    step();
    calm = max_object_speed() < speed_m_s ? calm + 1 : 0;
    if (calm >= need) return true;
  }
  return false;
}

std::string TrialCell::penetrations(double depth_m) const {
  std::string out;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const int a = geom_object_[static_cast<std::size_t>(c.geom1)];
    const int b = geom_object_[static_cast<std::size_t>(c.geom2)];
    if (a >= 0 && b >= 0 && a != b && c.dist < -depth_m) {
      out += (out.empty() ? "" : "; ") + spec_.objects[static_cast<std::size_t>(a)].body_name + " is " +
             fixed(-1000 * c.dist, 1) + " mm inside " + spec_.objects[static_cast<std::size_t>(b)].body_name;
    }
  }
  return out;
}

mjData* TrialCell::view() {
  // The pose now in a second mjData, with the kinematics a picture needs.
  // mj_forward on the simulation's own state would change what its next
  // step starts from (the solver's warm start, the bias forces the arm's
  // gravity compensation reads, the poses the referee reads), so a picture
  // or a video frame would change the run. (mj_copyData would also do, but
  // it copies the whole arena, about 50 MB here, for every frame.)
  const mjModel* m = model_.get();
  mjData* v = view_.get();
  v->time = data_->time;
  std::copy(data_->qpos, data_->qpos + m->nq, v->qpos);
  std::copy(data_->mocap_pos, data_->mocap_pos + 3 * m->nmocap, v->mocap_pos);
  std::copy(data_->mocap_quat, data_->mocap_quat + 4 * m->nmocap, v->mocap_quat);
  mj_kinematics(m, v);
  mj_camlight(m, v);
  return v;
}

cv::Mat3b TrialCell::render_rgb(const std::string& camera) {
  return renderer_->render(model_.get(), view(), camera_id(model_.get(), camera), {false, true, false}).rgb;
}

Frame TrialCell::render_camera(const std::string& camera, const RenderRequest& request) {
  return renderer_->render(model_.get(), view(), camera_id(model_.get(), camera), request);
}

CameraModel TrialCell::camera_model_of(const std::string& camera) {
  return camera_model(model_.get(), view(), camera_id(model_.get(), camera), renderer_->width(), renderer_->height());
}

cv::Mat1i TrialCell::object_segmentation() {
  const cv::Mat1i bodies = renderer_->render(model_.get(), view(), camera_, {false, false, true}).segmentation;
  std::vector<int> object_of_body(static_cast<std::size_t>(model_->nbody), -1);
  for (std::size_t i = 0; i < object_bodies_.size(); ++i)
    object_of_body[static_cast<std::size_t>(object_bodies_[i])] = static_cast<int>(i);
  cv::Mat1i out(bodies.size(), -1);
  for (int r = 0; r < bodies.rows; ++r)
    for (int c = 0; c < bodies.cols; ++c)
      if (bodies(r, c) >= 0) out(r, c) = object_of_body[static_cast<std::size_t>(bodies(r, c))];
  return out;
}

void TrialCell::vary(const CellVariation& variation) {
  variation.validate();
  mjModel* m = model_.get();
  if (built_friction_.empty()) {
    built_friction_.assign(m->geom_friction, m->geom_friction + 3 * m->ngeom);
    built_mass_.assign(m->body_mass, m->body_mass + m->nbody);
    built_inertia_.assign(m->body_inertia, m->body_inertia + 3 * m->nbody);
  }
  // Every geom's sliding friction: a contact's is the larger of its two
  // geoms' (MuJoCo's default mixing) or the higher-priority geom's (the
  // pads'), so every contact's scales alike.
  for (int g = 0; g < m->ngeom; ++g) m->geom_friction[3 * g] = variation.friction_scale * built_friction_[3 * g];
  for (const int b : object_bodies_) {
    m->body_mass[b] = variation.mass_scale * built_mass_[b];
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] = variation.mass_scale * built_inertia_[3 * b + k];
  }
  // The constants that follow from the masses (subtree masses, the
  // constraints' inverse weights), computed at qpos0 in data of their own:
  // mj_setConst overwrites its mjData's state.
  mjData* scratch = mj_makeData(m);
  mj_setConst(m, scratch);
  mj_deleteData(scratch);
  variation_ = variation;
}

trial::DepthFrame TrialCell::capture() {
  const Frame frame = renderer_->render(model_.get(), view(), camera_, {true, false, false});
  trial::DepthFrame out;
  synth::KinectNoiseConfig noise = config_.noise;
  noise.axial_scale *= variation_.noise_scale;
  out.depth = synth::apply_depth_noise(noise, frame.depth, camera_model_.intrinsics,
                                       detail::derive_seed(config_.noise_seed, frames_++));
  out.camera = camera_model_;
  out.camera.X_world_camera = camera_model_.X_world_camera * variation_.camera_error;
  out.roi = roi_;
  return out;
}

bool TrialCell::reachable(const Eigen::Isometry3d& X_world_tcp) const { return arm_->solve(X_world_tcp).has_value(); }

std::string TrialCell::cell_hit(const robot::Joints& q) const {
  // The arm at q in the second mjData (data_ stays as it is, see view()),
  // its deepest contact with the environment's geoms; the objects are left
  // out, as a real cell's collision model does not know where they are, and
  // so are the fingers, which are not yet opened as they will be (the
  // attempt's footprint check is theirs).
  const mjModel* m = model_.get();
  mjData* v = view_.get();
  std::copy(data_->qpos, data_->qpos + m->nq, v->qpos);
  arm_->put_joints(v, q);
  mj_kinematics(m, v);
  mj_collision(m, v);
  std::string out;
  double deepest = 0.0;
  for (int i = 0; i < v->ncon; ++i) {
    const mjContact& c = v->contact[i];
    const Part a = geom_part_[static_cast<std::size_t>(c.geom1)], b = geom_part_[static_cast<std::size_t>(c.geom2)];
    const bool robot_a = a == Part::kArm || a == Part::kGripper;
    const bool robot_b = b == Part::kArm || b == Part::kGripper;
    if (robot_a == robot_b || (robot_a ? b : a) != Part::kEnvironment || c.dist >= -deepest) continue;
    deepest = -c.dist;
    const char* mine = mj_id2name(m, mjOBJ_GEOM, robot_a ? c.geom1 : c.geom2);
    const char* other = mj_id2name(m, mjOBJ_GEOM, robot_a ? c.geom2 : c.geom1);
    out = std::string(mine ? mine : "the gripper") + " in " + (other ? other : "the cell") + ", " +
          fixed(1000.0 * deepest, 0) + " mm";
  }
  return out;
}

std::optional<robot::Joints> TrialCell::clear_solution(const Eigen::Isometry3d& X_world_tcp, std::string* hit) const {
  // The nearest joint solution that keeps the arm out of the bin and the
  // table (the nearest one can swing the shoulder round so that the upper
  // arm goes through the bin's near wall), as a real cell's planner with
  // its model of the cell would choose.
  const std::vector<robot::Joints> all = arm_->solutions(X_world_tcp);
  std::string first;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::string h = cell_hit(all[i]);
    if (h.empty()) return all[i];
    if (i == 0) first = h;
  }
  if (hit) *hit = first;
  return std::nullopt;
}

std::string TrialCell::meets_cell(const Eigen::Isometry3d& X_world_tcp) const {
  std::string hit;
  clear_solution(X_world_tcp, &hit);
  return hit;
}

trial::MotionStatus TrialCell::move_to(const Eigen::Isometry3d& X_world_tcp) {
  std::optional<robot::Joints> q = clear_solution(X_world_tcp, nullptr);
  if (!q) q = arm_->solve(X_world_tcp);
  if (!q) return trial::MotionStatus::kUnreachable;
  arm_->move_to(*q, config_.limits, [this] { after_step(); });
  wait_still();
  return trial::MotionStatus::kDone;
}

double TrialCell::environment_contact_force() const {
  double total = 0.0;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const Part a = geom_part_[static_cast<std::size_t>(c.geom1)];
    const Part b = geom_part_[static_cast<std::size_t>(c.geom2)];
    const bool robot_a = a != Part::kEnvironment && a != Part::kObject;
    const bool robot_b = b != Part::kEnvironment && b != Part::kObject;
    if (robot_a == robot_b || (robot_a ? b : a) != Part::kEnvironment) continue;
    mjtNum f[6];
    mj_contactForce(model_.get(), data_.get(), i, f);
    total += f[0];
  }
  return total;
}

Eigen::Matrix<double, 6, 1> TrialCell::robot_contact_wrench(const Eigen::Vector3d& point) const {
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    const bool robot_a = robot_geom(c.geom1), robot_b = robot_geom(c.geom2);
    if (robot_a == robot_b) continue;
    mjtNum f[6];
    mj_contactForce(model_.get(), data_.get(), i, f);
    // The contact frame's rows are its axes in the world; the force acts on
    // geom2 along the normal (from geom1 to geom2).
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> frame(c.frame);
    Eigen::Vector3d force = frame.transpose() * Eigen::Vector3d(f[0], f[1], f[2]);
    if (robot_a) force = -force;
    const Eigen::Vector3d at(c.pos[0], c.pos[1], c.pos[2]);
    w.head<3>() += force;
    w.tail<3>() += (at - point).cross(force);
  }
  return w;
}

robot::Joints TrialCell::arm_torques() const {
  robot::Joints tau;
  for (int i = 0; i < robot::kNumJoints; ++i) {
    const int dof = arm_dofs_.at(static_cast<std::size_t>(i));
    tau[i] = data_->qfrc_actuator[dof] + data_->qfrc_applied[dof];  // the servo and the gravity compensation
  }
  return tau;
}

double TrialCell::object_speed(const std::string& name) const {
  for (std::size_t i = 0; i < object_bodies_.size(); ++i) {
    if (spec_.objects[i].body_name != name) continue;
    const int joint = model_->body_jntadr[object_bodies_[i]];
    const mjtNum* v = data_->qvel + model_->jnt_dofadr[joint];
    return std::hypot(v[0], v[1], v[2]) + object_radius_[i] * std::hypot(v[3], v[4], v[5]);
  }
  throw std::invalid_argument("no object '" + name + "' in the cell");
}

trial::MotionStatus TrialCell::move_joints(const robot::Joints& q, const ArmLimits& limits) {
  arm_->move_to(q, limits, [this] { after_step(); });
  wait_still();
  return trial::MotionStatus::kDone;
}

void TrialCell::set_linear_speeds(double linear_speed_m_s, double descent_speed_m_s, double descent_accel_m_s2) {
  TrialCellConfig c = config_;
  c.linear_speed_m_s = linear_speed_m_s;
  c.descent_speed_m_s = descent_speed_m_s;
  c.descent_accel_m_s2 = descent_accel_m_s2;
  c.validate();
  config_ = c;
}

trial::MotionStatus TrialCell::move_home() {
  arm_->move_to(home_joints_, config_.limits, [this] { after_step(); });
  wait_still();
  return trial::MotionStatus::kDone;
}

void TrialCell::wait_still() {
  // The servos lag the path: let the arm come to rest (as a UR does before
  // it reports a move done), at most 0.5 s.
  const double dt = model_->opt.timestep;
  for (double t = 0; t < 0.5; t += dt) {
    double fastest = 0.0;
    for (int dof : arm_dofs_) fastest = std::max(fastest, std::abs(data_->qvel[dof]));
    if (fastest < 0.05) return;
    step();
  }
}

trial::MotionStatus TrialCell::move_linear(const Eigen::Isometry3d& X_world_tcp, double force_limit_n,
                                           trial::ContactReport* contact) {
  const Eigen::Isometry3d start = arm_->tcp();
  const Eigen::Quaterniond q0(start.linear()), q1(X_world_tcp.linear());
  const Eigen::Vector3d p0 = start.translation(), p1 = X_world_tcp.translation();
  const double distance = (p1 - p0).norm();
  const double dt = model_->opt.timestep;
  const bool guarded = std::isfinite(force_limit_n);
  robot::Joints last_q = arm_->joints();
  // The servo target at a share s of the way.
  auto go = [&](double s, bool first) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = q0.slerp(s, q1).toRotationMatrix();
    X.translation() = p0 + s * (p1 - p0);
    const auto q = arm_->solve(X);
    if (!q) {
      arm_->hold();
      return false;
    }
    arm_->set_target(*q, first ? robot::Joints::Zero() : robot::Joints((*q - last_q) / dt));
    last_q = *q;
    step();
    return true;
  };
  if (!guarded) {
    // Minimum jerk, peaking at linear_speed_m_s.
    const double duration = std::max(1.875 * distance / config_.linear_speed_m_s, 0.1);
    const int steps = static_cast<int>(std::ceil(duration / dt));
    for (int k = 1; k <= steps; ++k)
      if (!go(minimum_jerk(std::min(1.0, k * dt / duration)), k == 1)) return trial::MotionStatus::kUnreachable;
    return trial::MotionStatus::kDone;
  }
  // The real cell's guarded descent (urscript::guarded_descent): each step
  // the commanded speed goes towards descent_speed_m_s (the last stretch
  // towards distance left / descent_slowdown_s) by at most the acceleration;
  // arrived within the driver's 0.5 mm, or stopped on contact. The distance
  // is the commanded way's (the servos follow it), where the URScript reads
  // the actual TCP.
  constexpr double kTolerance_m = 0.0005;  // urscript::GuardedDescent::tolerance_m
  if (distance < kTolerance_m) return trial::MotionStatus::kDone;
  const double a = config_.descent_accel_m_s2 * dt;
  double v = 0.0, travelled = 0.0;
  const double most_s = 10.0 + distance / config_.descent_speed_m_s;  // the driver's timeout is 10 s and more
  for (int k = 1; distance - travelled >= kTolerance_m && k * dt < most_s; ++k) {
    const double left = distance - travelled;
    const double wanted = std::min(config_.descent_speed_m_s, left / config_.descent_slowdown_s);
    v += std::clamp(wanted - v, -a, a);
    travelled = std::min(distance, travelled + v * dt);
    if (!go(travelled / distance, k == 1)) return trial::MotionStatus::kUnreachable;
    // The contact force on the gripper and the arm, against the environment
    // and against objects.
    double env = 0.0, obj = 0.0;
    int env_contact = -1, obj_contact = -1;  // the last of each kind, named when the move stops
    for (int i = 0; i < data_->ncon; ++i) {
      const mjContact& c = data_->contact[i];
      const Part pa = geom_part_[static_cast<std::size_t>(c.geom1)];
      const Part pb = geom_part_[static_cast<std::size_t>(c.geom2)];
      const bool robot_a = pa != Part::kEnvironment && pa != Part::kObject;
      const bool robot_b = pb != Part::kEnvironment && pb != Part::kObject;
      if (robot_a == robot_b) continue;
      mjtNum f[6];
      mj_contactForce(model_.get(), data_.get(), i, f);
      if ((robot_a ? pb : pa) == Part::kEnvironment) {
        env += f[0];
        env_contact = i;
      } else {
        obj += f[0];
        obj_contact = i;
      }
    }
    if (env > force_limit_n || obj > force_limit_n) {
      if (contact) {
        contact->with_environment = env > force_limit_n;
        contact->force_n = contact->with_environment ? env : obj;
        contact->what = contact_text(contact->with_environment ? env_contact : obj_contact);
      }
      // stopl at the descent's acceleration: the arm goes on along the way
      // until its speed is spent.
      while (v > 0.0 && travelled < distance) {
        v = std::max(0.0, v - a);
        travelled = std::min(distance, travelled + v * dt);
        if (!go(travelled / distance, false)) return trial::MotionStatus::kUnreachable;
      }
      arm_->hold();
      return trial::MotionStatus::kContact;
    }
  }
  return trial::MotionStatus::kDone;
}

std::string TrialCell::contact_text(int i) const {
  // "<the robot's geom> on <the body it touches>".
  const mjContact& c = data_->contact[i];
  const Part a = geom_part_[static_cast<std::size_t>(c.geom1)];
  const bool robot_a = a != Part::kEnvironment && a != Part::kObject;
  const int mine = robot_a ? c.geom1 : c.geom2;
  const int other = robot_a ? c.geom2 : c.geom1;
  const char* name = mj_id2name(model_.get(), mjOBJ_GEOM, mine);
  return std::string(name ? name : "gripper") + " on " + mj_id2name(model_.get(), mjOBJ_BODY, model_->geom_bodyid[other]);
}

Eigen::Isometry3d TrialCell::tcp() const { return arm_->tcp(); }

void TrialCell::drive_gripper(double target_opening_m, double force_n) {
  // The command moves at the gripper's speed (a 2F-85 closes at 20-150
  // mm/s), not in one jump: a finger driven only by its force limit would
  // hit an object at over 1 m/s and fling it.
  const double dt = model_->opt.timestep;
  const double start = command_opening_;
  const double ramp_s = std::abs(target_opening_m - start) / config_.gripper_speed_m_s;
  const int need = static_cast<int>(std::ceil(0.05 / dt));
  int still = 0;
  double last = opening();
  for (double t = 0; t < ramp_s + config_.gripper_timeout_s; t += dt) {
    const double s = ramp_s > 0 ? std::min(1.0, (t + dt) / ramp_s) : 1.0;
    command_opening_ = start + s * (target_opening_m - start);
    arm_->command_gripper(command_opening_, force_n);
    step();
    const double now = opening();
    if (s >= 1.0) {
      if (std::abs(now - target_opening_m) < 0.0005) return;
      still = std::abs(now - last) < 1e-3 * dt ? still + 1 : 0;  // below 1 mm/s
      if (still >= need) return;
    }
    last = now;
  }
}

void TrialCell::open(double opening_m) { drive_gripper(std::clamp(opening_m, 0.0, max_opening()), grip_force_n_); }

void TrialCell::close(double force_n) {
  grip_force_n_ = force_n;
  drive_gripper(0.0, force_n);
}

double TrialCell::opening() const { return arm_->gripper_opening(); }

bool TrialCell::holding() const { return opening() > config_.holding_min_opening_m; }

bool TrialCell::in_task_space(const Eigen::Vector3d& p) const {
  const Eigen::Vector2d d = (p.head<2>() - workspace_.task_centre_m.head<2>()).cwiseAbs();
  const double top = workspace_.walls ? workspace_.wall_height_m + 0.05 : 0.25;
  return d.x() <= workspace_.task_half_extent_m.x() + 0.01 && d.y() <= workspace_.task_half_extent_m.y() + 0.01 &&
         p.z() >= workspace_.floor_z_m - 0.02 && p.z() <= workspace_.floor_z_m + top;
}

std::vector<trial::ObjectView> TrialCell::objects() const {
  std::vector<trial::ObjectView> views(object_bodies_.size());
  std::vector<unsigned char> left(object_bodies_.size(), 0), right(object_bodies_.size(), 0),
      gripper(object_bodies_.size(), 0);
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    for (int side = 0; side < 2; ++side) {
      const int o = geom_object_[static_cast<std::size_t>(side ? c.geom2 : c.geom1)];
      const Part p = geom_part_[static_cast<std::size_t>(side ? c.geom1 : c.geom2)];
      if (o < 0) continue;
      if (p == Part::kLeftFinger) left[static_cast<std::size_t>(o)] = 1;
      if (p == Part::kRightFinger) right[static_cast<std::size_t>(o)] = 1;
      if (p == Part::kLeftFinger || p == Part::kRightFinger || p == Part::kGripper) gripper[static_cast<std::size_t>(o)] = 1;
    }
  }
  const double rim = workspace_.floor_z_m + (workspace_.walls ? workspace_.wall_height_m : 0.0);
  for (std::size_t i = 0; i < object_bodies_.size(); ++i) {
    const int b = object_bodies_[i];
    const Eigen::Vector3d p(data_->xipos[3 * b], data_->xipos[3 * b + 1], data_->xipos[3 * b + 2]);
    trial::ObjectView& v = views[i];
    v.name = spec_.objects[i].body_name;
    v.finite = p.allFinite();
    v.position_m = p;
    v.in_gripper = (left[i] && right[i]) || (gripper[i] && p.z() > rim + 0.03);
    v.in_task_space = !v.in_gripper && in_task_space(p);
    v.in_drop_box = (p.array() >= drop_lo_.array()).all() && (p.array() <= drop_hi_.array()).all();
  }
  return views;
}

double TrialCell::surface_below(int geom, const Eigen::Vector3d& from) const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const mjtNum p[3] = {from.x(), from.y(), from.z()};
  const mjtNum down[3] = {0, 0, -1};
  const mjtNum hit = m->geom_type[geom] == mjGEOM_MESH
                         ? mj_rayMesh(m, d, geom, p, down)
                         : mju_rayGeom(d->geom_xpos + 3 * geom, d->geom_xmat + 9 * geom, m->geom_size + 3 * geom, p,
                                       down, m->geom_type[geom]);
  return hit >= 0 ? from.z() - hit : -std::numeric_limits<double>::infinity();
}

std::string TrialCell::object_near(const Eigen::Vector3d& point) const {
  // The object under the point: the highest object surface met by a ray
  // straight down from 10 cm above it, or, where the point is beside every
  // object (a grasp at an edge), by rays on rings 5, 10 and 20 mm around
  // it. Not the nearest bounding sphere: a 28 cm bottle brush's sphere holds
  // the grasps of its neighbours.
  for (const double r : {0.0, 0.005, 0.01, 0.02}) {
    int best = -1;
    double best_z = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < (r > 0.0 ? 8 : 1); ++k) {
      const double a = M_PI / 4.0 * k;
      const Eigen::Vector3d from = point + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.1);
      for (int g = 0; g < model_->ngeom; ++g) {
        const int object = geom_object(g);
        if (object < 0) continue;
        const double z = surface_below(g, from);
        if (z > best_z) {
          best_z = z;
          best = object;
        }
      }
    }
    if (best >= 0) return spec_.objects[static_cast<std::size_t>(best)].body_name;
  }
  return "";
}

void TrialCell::wait(double seconds) {
  const int steps = static_cast<int>(std::ceil(seconds / model_->opt.timestep));
  for (int k = 0; k < steps; ++k) step();
}

double TrialCell::time_s() const { return data_->time; }

void TrialCell::take_out(const std::string& object) {
  std::size_t i = 0;
  while (i < spec_.objects.size() && spec_.objects[i].body_name != object) ++i;
  if (i == spec_.objects.size()) throw std::invalid_argument("take_out: no object '" + object + "' in the cell");
  if (sleep_) sleep_->wake(i);
  // 5 a row, 0.4 m apart, 3 m and more from the arm's base behind the
  // overview camera (models/common/cell.xml), 0.3 m above the ground.
  const int k = taken_out_++;
  const int ground = find(model_.get(), mjOBJ_GEOM, "ground");
  const double ground_z = ground >= 0 ? model_->geom_pos[3 * ground + 2] : -0.75;
  const int joint = model_->body_jntadr[object_bodies_[i]];
  mjtNum* q = data_->qpos + model_->jnt_qposadr[joint];
  q[0] = 2.2 + 0.4 * (k % 5);
  q[1] = -2.2 - 0.4 * (k / 5);
  q[2] = ground_z + 0.3;
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
  mjtNum* v = data_->qvel + model_->jnt_dofadr[joint];
  std::fill(v, v + 6, 0.0);
  mj_forward(model_.get(), data_.get());
}

std::string TrialCell::failure() {
  std::string out;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (data_->warning[i].number > warnings_seen_[i]) {
      warnings_seen_[i] = data_->warning[i].number;
      out += (out.empty() ? "" : "; ") + std::string("MuJoCo warning: ") + mju_warningText(i, data_->warning[i].lastinfo);
    }
  }
  for (int i = 0; i < model_->nq; ++i) {
    if (!std::isfinite(data_->qpos[i])) {
      out += (out.empty() ? "" : "; ") + std::string("non-finite state (qpos ") + std::to_string(i) + ")";
      break;
    }
  }
  return out;
}

}  // namespace binpick::sim
