#include "binpick/sim/sleep.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/validate.hpp"

namespace binpick::sim {

void SleepConfig::validate() const {
  detail::check_range("sleep.motion_m", motion_m, 0.0, 0.01, true);
  detail::check_range("sleep.time_s", time_s, 0.01, 10.0);
}

Sleep::Sleep(mjModel* model, std::vector<int> objects, const SleepConfig& config) : m_(model), config_(config) {
  config_.validate();
  // mj_step1 + mj_step2 integrate with Euler whatever the model says.
  if (m_->opt.integrator != mjINT_EULER) throw std::invalid_argument("sleep: the model must use the Euler integrator");
  object_of_body_.assign(static_cast<std::size_t>(m_->nbody), -1);
  object_of_geom_.assign(static_cast<std::size_t>(m_->ngeom), -1);
  robot_body_.assign(static_cast<std::size_t>(m_->nbody), 0);
  for (int b : objects) {
    if (b <= 0 || b >= m_->nbody || m_->body_jntnum[b] != 1 || m_->jnt_type[m_->body_jntadr[b]] != mjJNT_FREE)
      throw std::invalid_argument("sleep: body " + std::to_string(b) + " is not a free body");
    Body s;
    s.body = b;
    s.qpos = m_->jnt_qposadr[m_->body_jntadr[b]];
    s.dof = m_->jnt_dofadr[m_->body_jntadr[b]];
    object_of_body_[static_cast<std::size_t>(b)] = static_cast<int>(bodies_.size());
    bodies_.push_back(s);
  }
  // Moving bodies: with degrees of freedom, or mocap bodies and what is
  // welded to them.
  auto moving = [&](int b) { return m_->body_weldid[b] != 0 || m_->body_mocapid[m_->body_rootid[b]] >= 0; };
  for (int b = 1; b < m_->nbody; ++b)
    robot_body_[static_cast<std::size_t>(b)] = moving(b) && object_of_body_[static_cast<std::size_t>(b)] < 0;
  for (int g = 0; g < m_->ngeom; ++g) {
    if ((m_->geom_contype[g] | m_->geom_conaffinity[g]) & kSleepBit)
      throw std::invalid_argument("sleep: geom " + std::to_string(g) + " uses the sleep contact bit (1 << 30)");
  }
  for (int g = 0; g < m_->ngeom; ++g) {
    if ((m_->geom_contype[g] | m_->geom_conaffinity[g]) == 0) continue;
    const int b = m_->geom_bodyid[g];
    if (!moving(b)) continue;  // the bin, the table: never tested against sleepers
    m_->geom_conaffinity[g] |= kSleepBit;
    marked_.push_back(g);
    const int o = object_of_body_[static_cast<std::size_t>(b)];
    if (o < 0) continue;
    Body& s = bodies_[static_cast<std::size_t>(o)];
    object_of_geom_[static_cast<std::size_t>(g)] = o;
    s.geoms.push_back(g);
    s.contype.push_back(m_->geom_contype[g]);
    s.conaffinity.push_back(m_->geom_conaffinity[g]);
    s.radius_m = std::max(s.radius_m, mju_norm3(m_->geom_pos + 3 * g) + m_->geom_rbound[g]);
  }
  need_steps_ = std::max(1, static_cast<int>(std::ceil(config_.time_s / m_->opt.timestep)));
  parent_.resize(bodies_.size());
  held_.resize(bodies_.size());
}

Sleep::~Sleep() {
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].asleep) wake_one(i);
  for (int g : marked_) m_->geom_conaffinity[g] &= ~kSleepBit;
}

int Sleep::asleep() const { return asleep_; }

void Sleep::step(mjData* d) {
  mj_step1(m_, d);
  // Wake what is touched, then collide again with the woken objects' own
  // contacts (the bin, their neighbours) before the step is solved.
  while (asleep_ > 0 && wake_touched(d)) mj_step1(m_, d);
  mj_step2(m_, d);
  ++steps_;
  asleep_steps_ += static_cast<std::uint64_t>(asleep_);
  update(d);
}

void Sleep::wake_all(mjData* d) {
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].asleep) wake_one(i);
  mj_forward(m_, d);
}

bool Sleep::wake_touched(const mjData* d) {
  bool woke = false;
  for (int c = 0; c < d->ncon; ++c) {
    for (int g : {d->contact[c].geom1, d->contact[c].geom2}) {
      const int o = object_of_geom_[static_cast<std::size_t>(g)];
      if (o < 0 || !bodies_[static_cast<std::size_t>(o)].asleep) continue;
      const int group = bodies_[static_cast<std::size_t>(o)].group;
      for (std::size_t i = 0; i < bodies_.size(); ++i)
        if (bodies_[i].asleep && bodies_[i].group == group) wake_one(i);
      ++wakes_;
      woke = true;
    }
  }
  return woke;
}

void Sleep::wake(std::size_t object) {
  if (object < bodies_.size() && bodies_[object].asleep) wake_one(object);
}

void Sleep::wake_one(std::size_t i) {
  Body& s = bodies_[i];
  for (std::size_t k = 0; k < s.geoms.size(); ++k) {
    m_->geom_contype[s.geoms[k]] = s.contype[k];
    m_->geom_conaffinity[s.geoms[k]] = s.conaffinity[k];
  }
  s.asleep = false;
  s.calm_steps = 0;
  --asleep_;
}

void Sleep::fall_asleep(mjData* d, std::size_t i, int group) {
  Body& s = bodies_[i];
  std::copy(d->qpos + s.qpos, d->qpos + s.qpos + 7, s.pose);
  std::fill(d->qvel + s.dof, d->qvel + s.dof + 6, 0.0);
  for (int g : s.geoms) {
    m_->geom_contype[g] = kSleepBit;
    m_->geom_conaffinity[g] = 0;
  }
  s.asleep = true;
  s.group = group;
  ++asleep_;
}

int Sleep::find(int i) {
  while (parent_[static_cast<std::size_t>(i)] != i) {
    parent_[static_cast<std::size_t>(i)] = parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(i)])];
    i = parent_[static_cast<std::size_t>(i)];
  }
  return i;
}

void Sleep::update(mjData* d) {
  const int n = static_cast<int>(bodies_.size());
  for (int i = 0; i < n; ++i) {
    Body& s = bodies_[static_cast<std::size_t>(i)];
    parent_[static_cast<std::size_t>(i)] = i;
    if (s.asleep) {
      // Gravity moved it in the step: put it back.
      std::copy(s.pose, s.pose + 7, d->qpos + s.qpos);
      std::fill(d->qvel + s.dof, d->qvel + s.dof + 6, 0.0);
      held_[static_cast<std::size_t>(i)] = 1;
      continue;
    }
    // How far a point of it can have gone since the spell began: the
    // origin's displacement plus the turn's angle times the radius.
    const mjtNum* q = d->qpos + s.qpos;
    mjtNum dp[3];
    mju_sub3(dp, q, s.since);
    const double cos_half = std::min(1.0, std::abs(mju_dot(q + 3, s.since + 3, 4)));
    const double moved = mju_norm3(dp) + 2.0 * std::acos(cos_half) * s.radius_m;
    if (moved > config_.motion_m || s.calm_steps == 0) {
      std::copy(q, q + 7, s.since);
      s.calm_steps = 1;
    } else {
      ++s.calm_steps;
    }
    held_[static_cast<std::size_t>(i)] = s.calm_steps < need_steps_;
  }
  // Groups: objects joined by contacts. A group touching the robot, or with
  // an object still moving, stays awake. Touching the robot also restarts
  // an object's still spell: held still in the gripper is not at rest, and
  // let go it must not sleep in the air.
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    const int a = object_of_geom_[static_cast<std::size_t>(g1)];
    const int b = object_of_geom_[static_cast<std::size_t>(g2)];
    if (a >= 0 && b >= 0) {
      const int ra = find(a), rb = find(b);
      if (ra != rb) {
        parent_[static_cast<std::size_t>(rb)] = ra;
        held_[static_cast<std::size_t>(ra)] |= held_[static_cast<std::size_t>(rb)];
      }
    } else if (a >= 0 && robot_body_[static_cast<std::size_t>(m_->geom_bodyid[g2])]) {
      held_[static_cast<std::size_t>(find(a))] = 1;
      bodies_[static_cast<std::size_t>(a)].calm_steps = 0;
    } else if (b >= 0 && robot_body_[static_cast<std::size_t>(m_->geom_bodyid[g1])]) {
      held_[static_cast<std::size_t>(find(b))] = 1;
      bodies_[static_cast<std::size_t>(b)].calm_steps = 0;
    }
  }
  for (int i = 0; i < n; ++i) {  // a member's flag onto its root
    const int r = find(i);
    held_[static_cast<std::size_t>(r)] |= held_[static_cast<std::size_t>(i)];
  }
  int first_new = -1;
  for (int i = 0; i < n; ++i) {
    if (bodies_[static_cast<std::size_t>(i)].asleep || held_[static_cast<std::size_t>(find(i))]) continue;
    // The group is named after its root, made unique per step.
    if (first_new < 0) first_new = next_group_;
    const int group = first_new + find(i);
    fall_asleep(d, static_cast<std::size_t>(i), group);
    next_group_ = std::max(next_group_, group + 1);
  }
}

}  // namespace binpick::sim
