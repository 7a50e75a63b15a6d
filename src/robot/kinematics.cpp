#include "binpick/robot/kinematics.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

namespace binpick::robot {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& problem) {
  throw std::runtime_error(source + ": " + problem);
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  // urdfdom stores the rpy as a quaternion; normalise in case the text was rounded.
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

bool all_finite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

std::string joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

LinkInertial read_inertial(const std::string& source, const urdf::Link& link) {
  const urdf::Inertial& in = *link.inertial;
  LinkInertial out;
  out.link = link.name;
  out.mass = in.mass;
  const Eigen::Isometry3d X_link_inertial = to_isometry(in.origin);
  out.com = X_link_inertial.translation();
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz,  //
      in.ixy, in.iyy, in.iyz,   //
      in.ixz, in.iyz, in.izz;
  // The URDF tensor is in the inertial frame; re-express it along the link axes.
  const Eigen::Matrix3d R = X_link_inertial.linear();
  out.inertia = R * I * R.transpose();
  if (!std::isfinite(out.mass) || out.mass < 0.0 || !out.com.allFinite() ||
      !out.inertia.allFinite()) {
    fail(source, "link '" + link.name + "' has a non-finite or negative mass or inertia");
  }
  return out;
}

}  // namespace

ArmModel ArmModel::from_urdf_file(const std::string& path, const std::string& base,
                                  const std::string& tip) {
  // Read the file ourselves: urdfdom's own reader does not say why a file is unusable.
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail(path, "cannot read the URDF file");
  return from_urdf_string(text.str(), path, base, tip);
}

namespace {

// urdfdom says why it refuses a URDF through console_bridge, whose default
// handler prints each reason and its source line to stderr: several lines
// before binpick's own. While urdfdom parses, a handler of ours keeps the
// first error for binpick's one-line message and prints nothing.
class FirstError final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
  }
  std::string first;
};

/// Where `text` stops being well-formed UTF-8 (RFC 3629), or npos. A NUL
/// byte counts too: XML has none.
std::size_t first_bad_utf8(const std::string& text) {
  const auto byte = [&text](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char lead = byte(i);
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
    if (lead >= 0x01 && lead <= 0x7F) {
      length = 1;
    } else if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      if (lead == 0xE0) low = 0xA0;   // no overlong forms
      if (lead == 0xED) high = 0x9F;  // no surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      if (lead == 0xF0) low = 0x90;
      if (lead == 0xF4) high = 0x8F;  // nothing past U+10FFFF
    } else {
      return i;
    }
    if (i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      const unsigned char c = byte(i + k);
      if (c < (k == 1 ? low : 0x80) || c > (k == 1 ? high : 0xBF)) return i;
    }
    i += length;
  }
  return std::string::npos;
}

// The parse, with `errors` as console_bridge's (process-wide) handler.
urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& xml, FirstError& errors) {
  static std::mutex handler_mutex;
  std::lock_guard<std::mutex> lock(handler_mutex);
  struct Restore {
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    ~Restore() { console_bridge::useOutputHandler(previous); }
  } restore;
  console_bridge::useOutputHandler(&errors);
  return urdf::parseURDF(xml);
}

}  // namespace

ArmModel ArmModel::from_urdf_string(const std::string& xml, const std::string& source,
                                    const std::string& base, const std::string& tip) {
  // TinyXML, under urdfdom, steps over a UTF-8 sequence by its lead byte's
  // length, so a lead byte at the very end reads past the text (found by
  // fuzz_urdf: heap-buffer-overflow in TiXmlBase::ReadName). What it is given
  // is checked first.
  if (const std::size_t bad = first_bad_utf8(xml); bad != std::string::npos) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(xml[bad]));
    fail(source, std::string("not UTF-8 text: byte ") + hex + " at offset " + std::to_string(bad) +
                     " (save the URDF as UTF-8)");
  }
  urdf::ModelInterfaceSharedPtr urdf_model;
  FirstError errors;
  try {
    urdf_model = parse_urdf(xml, errors);
  } catch (const std::exception& e) {
    fail(source, std::string("not a valid URDF: ") + e.what());
  }
  if (!urdf_model)
    fail(source, "not a valid URDF: " + (errors.first.empty() ? std::string("malformed XML or URDF") : errors.first));
  // urdfdom links each link to its children by shared_ptr; a joint whose
  // child is its own parent (or any loop) makes a cycle that would outlive
  // the model (found by fuzz_urdf). Cut every link's child lists on the way out.
  struct CutTree {
    const urdf::ModelInterface& model;
    ~CutTree() {
      for (const auto& [name, link] : model.links_) {
        link->child_links.clear();
        link->child_joints.clear();
      }
    }
  } cut_tree{*urdf_model};

  const urdf::LinkConstSharedPtr base_link = urdf_model->getLink(base);
  if (!base_link) fail(source, "no link named '" + base + "'");
  const urdf::LinkConstSharedPtr tip_link = urdf_model->getLink(tip);
  if (!tip_link) fail(source, "no link named '" + tip + "'");

  // Walk up from the tip to the base, collecting the joints in tip-to-base order.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr link = tip_link; link->name != base;) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    const urdf::LinkConstSharedPtr parent = link->getParent();
    if (!joint || !parent) fail(source, "link '" + tip + "' is not below link '" + base + "'");
    if (chain.size() >= urdf_model->links_.size()) fail(source, "the links above '" + tip + "' form a loop");
    chain.push_back(joint);
    link = parent;
  }

  ArmModel model;
  model.source_ = source;
  model.robot_name_ = urdf_model->getName();
  model.base_link_ = base;
  model.tip_link_ = tip;
  if (base_link->inertial) model.inertials_.push_back(read_inertial(source, *base_link));

  // Base to tip: fixed joints accumulate into `pending` until the next revolute joint (or the
  // tip) absorbs them.
  int n = 0;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const urdf::Joint& joint = **it;
    const Eigen::Isometry3d X_parent_joint = to_isometry(joint.parent_to_joint_origin_transform);
    if (!all_finite(X_parent_joint)) {
      fail(source, "joint '" + joint.name + "' has a non-finite origin");
    }
    if (joint.type == urdf::Joint::FIXED) {
      pending = pending * X_parent_joint;
    } else if (joint.type == urdf::Joint::REVOLUTE) {
      if (n == kNumJoints) {
        fail(source, "the chain " + base + " -> " + tip + " has more than " +
                         std::to_string(kNumJoints) + " revolute joints");
      }
      const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
      if (!axis.allFinite() || axis.norm() < 1e-12) {
        fail(source, "joint '" + joint.name + "' has a zero or non-finite axis");
      }
      if (!joint.limits) fail(source, "joint '" + joint.name + "' has no <limit>");
      const JointLimits limits{joint.limits->lower, joint.limits->upper, joint.limits->velocity,
                               joint.limits->effort};
      if (!std::isfinite(limits.lower) || !std::isfinite(limits.upper) ||
          !(limits.lower < limits.upper) || !std::isfinite(limits.velocity) ||
          !(limits.velocity > 0.0) || !std::isfinite(limits.effort) || !(limits.effort > 0.0)) {
        fail(source, "joint '" + joint.name +
                         "' needs finite limits with lower < upper and positive velocity and "
                         "effort");
      }
      model.joint_names_[n] = joint.name;
      model.link_names_[n] = joint.child_link_name;
      model.origins_[n] = pending * X_parent_joint;
      model.axes_[n] = axis.normalized();
      model.limits_[n] = limits;
      pending = Eigen::Isometry3d::Identity();
      ++n;
    } else {
      fail(source, "joint '" + joint.name + "' on the chain " + base + " -> " + tip + " is " +
                       joint_type_name(joint.type) +
                       "; only revolute and fixed joints are allowed");
    }
    const urdf::LinkConstSharedPtr child = urdf_model->getLink(joint.child_link_name);
    if (child && child->inertial) model.inertials_.push_back(read_inertial(source, *child));
  }
  if (n != kNumJoints) {
    fail(source, "the chain " + base + " -> " + tip + " has " + std::to_string(n) +
                     " revolute joints; a " + std::to_string(kNumJoints) + "-joint arm is needed");
  }
  model.X_link6_tip_ = pending;
  return model;
}

Eigen::Isometry3d ArmModel::forward(const Joints& q) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kNumJoints; ++i) {
    X = X * origins_[i] * Eigen::AngleAxisd(q[i], axes_[i]);
  }
  return X * X_link6_tip_;
}

std::array<Eigen::Isometry3d, kNumJoints> ArmModel::link_frames(const Joints& q) const {
  std::array<Eigen::Isometry3d, kNumJoints> frames;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kNumJoints; ++i) {
    X = X * origins_[i] * Eigen::AngleAxisd(q[i], axes_[i]);
    frames[i] = X;
  }
  return frames;
}

Jacobian ArmModel::jacobian(const Joints& q) const {
  const std::array<Eigen::Isometry3d, kNumJoints> frames = link_frames(q);
  const Eigen::Vector3d p_tip = (frames[kNumJoints - 1] * X_link6_tip_).translation();
  Jacobian J;
  for (int i = 0; i < kNumJoints; ++i) {
    // The joint frame and its child link frame share origin and axis (the rotation is about it).
    const Eigen::Vector3d w = frames[i].linear() * axes_[i];
    const Eigen::Vector3d p = frames[i].translation();
    J.block<3, 1>(0, i) = w.cross(p_tip - p);
    J.block<3, 1>(3, i) = w;
  }
  return J;
}

}  // namespace binpick::robot
