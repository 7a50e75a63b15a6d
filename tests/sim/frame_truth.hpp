// The ground truth of a frame the cell rendered, for tests that judge a
// planner's grasps on it: what is seen at a pixel (an object, the tote's
// floor, a wall or rim, or nothing of the tote), from the noise-free depth
// and the body seen there.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "binpick/core/camera.hpp"
#include "binpick/core/depth_image.hpp"
#include "binpick/core/grasp.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/trial_cell.hpp"

namespace binpick::test {

enum class Seen { kObject, kFloor, kWallOrRim, kOutside };

inline const char* name(Seen s) {
  switch (s) {
    case Seen::kObject: return "object";
    case Seen::kFloor: return "floor";
    case Seen::kWallOrRim: return "wall or rim";
    case Seen::kOutside: return "outside the tote";
  }
  return "?";
}

struct FrameTruth {
  DepthImage depth;  // noise-free [m]
  cv::Mat1i bodies;  // body id per pixel, -1 none
  CameraModel camera;
  int bin_body = -1;
  std::vector<int> object_bodies;
  // The tote's inner floor (the site task_space's top face), world.
  Eigen::Vector3d floor_min, floor_max;

  /// The truth of `camera`'s frame of `cell` as it stands (the frame: depth
  /// and segmentation of that camera, rendered by the caller).
  static FrameTruth of(sim::TrialCell& cell, const std::string& camera, const sim::Frame& frame) {
    FrameTruth t;
    t.depth = frame.depth;
    t.bodies = frame.segmentation;
    t.camera = cell.camera_model_of(camera);
    t.bin_body = mj_name2id(cell.model(), mjOBJ_BODY, "bin");
    t.object_bodies = cell.object_bodies();
    const std::array<Eigen::Vector3d, 4> corners = sim::task_space_corners(cell.model(), cell.data());
    t.floor_min = corners[0].cwiseMin(corners[2]);
    t.floor_max = corners[0].cwiseMax(corners[2]);
    return t;
  }

  /// The body seen at a pixel (-1: none, or outside the image).
  int body_at(cv::Point2d px) const {
    const int u = static_cast<int>(std::lround(px.x));
    const int v = static_cast<int>(std::lround(px.y));
    if (u < 0 || v < 0 || u >= depth.cols || v >= depth.rows) return -1;
    return bodies(v, u);
  }

  /// The noise-free depth at a pixel [m] (0 outside the image).
  double depth_at(cv::Point2d px) const {
    const int u = static_cast<int>(std::lround(px.x));
    const int v = static_cast<int>(std::lround(px.y));
    if (u < 0 || v < 0 || u >= depth.cols || v >= depth.rows) return 0.0;
    return depth(v, u);
  }

  Seen at(cv::Point2d px, Eigen::Vector3d* p_world = nullptr) const {
    const int u = static_cast<int>(std::lround(px.x));
    const int v = static_cast<int>(std::lround(px.y));
    if (u < 0 || v < 0 || u >= depth.cols || v >= depth.rows || !is_valid_depth(depth(v, u))) return Seen::kOutside;
    const Eigen::Vector3d p = camera.X_world_camera * deproject(camera.intrinsics, u, v, depth(v, u));
    if (p_world) *p_world = p;
    const int body = bodies(v, u);
    for (int b : object_bodies) {
      if (body == b) return Seen::kObject;
    }
    if (body != bin_body) return Seen::kOutside;  // ground, stand, drop box, robot
    // The bin: its floor is z = floor_max.z within 5 mm and between the
    // inner faces; anything else of it is a wall's face or its rim.
    const bool between_walls = p.x() > floor_min.x() + 0.002 && p.x() < floor_max.x() - 0.002 &&
                               p.y() > floor_min.y() + 0.002 && p.y() < floor_max.y() - 0.002;
    return between_walls && std::abs(p.z() - floor_max.z()) < 0.005 ? Seen::kFloor : Seen::kWallOrRim;
  }
};

/// A point on a grasp's closing line in the image, `distance_px` from its
/// centre on `side` (-1 or +1).
inline cv::Point2d along_closing_line(const Grasp& g, double side, double distance_px) {
  return g.centre_px + side * distance_px * cv::Point2d(std::cos(g.theta_rad), std::sin(g.theta_rad));
}

/// A finger's end of the closing line in the image (l_v / 2 from the centre).
inline cv::Point2d finger(const Grasp& g, double side) { return along_closing_line(g, side, 0.5 * g.opening_px); }

}  // namespace binpick::test
