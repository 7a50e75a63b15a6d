// Camera YAML in the ROS camera_info layout:
//
//   image_width: 640
//   image_height: 480
//   camera_name: kinect_v1              # optional
//   camera_matrix: {rows: 3, cols: 3, data: [fx, 0, cx, 0, fy, cy, 0, 0, 1]}
//   distortion_model: plumb_bob         # optional, must be zero if present
//   distortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}
//   X_world_camera: {rows: 4, cols: 4, data: [...16 row-major...]}   # optional, binpick
//
// Other ROS keys (rectification_matrix, projection_matrix) are accepted and
// ignored. read_camera() also reads two other layouts cameras and data sets
// come with:
//
//   JSON intrinsics, as Berkeley's perception / gqcnn tools save them (.intr):
//     {"_fx": 525.0, "_fy": 525.0, "_cx": 319.5, "_cy": 239.5, "_skew": 0.0,
//      "_width": 640, "_height": 480, "_frame": "kinect", "_K": 0}
//     (keys with or without the leading '_'; skew, frame and K optional)
//   a plain 3 x 3 camera matrix as text (numpy.savetxt, or with brackets and
//     commas): fx 0 cx / 0 fy cy / 0 0 1, rows in order; '#' starts a
//     comment. It holds no image size: the depth image's is used.
#pragma once

#include <optional>
#include <string>

#include <opencv2/core/types.hpp>

#include "binpick/core/camera.hpp"

namespace binpick::io {

enum class CameraLayout { kRosCameraInfo, kIntrinsicsJson, kMatrixText };
/// "ROS camera_info YAML", "perception/gqcnn intrinsics JSON", "3 x 3 matrix text".
const char* to_string(CameraLayout layout);

struct CameraFile {
  CameraModel camera;
  CameraLayout layout = CameraLayout::kRosCameraInfo;
  /// Whether the file gave the camera's pose (camera_info's X_world_camera);
  /// without it X_world_camera is the identity.
  bool has_pose = false;
};

/// Reads a camera in any of the three layouts: .yaml/.yml is camera_info,
/// .json/.intr JSON intrinsics, .txt a 3 x 3 matrix; another extension is
/// read as the layout its text looks like ('{' and an fx key: JSON; only
/// numbers: a matrix; else YAML). `image_size` is the depth image's (width,
/// height): a matrix takes its size from it, and without it a matrix is
/// refused. Throws InputError naming the file and the layout it was read as.
CameraFile read_camera(const std::string& path, std::optional<cv::Size> image_size = std::nullopt);

/// Reads a camera. Throws InputError naming the file for a missing file,
/// malformed YAML, a missing or non-numeric field, NaN, or values out of range.
CameraModel read_camera_yaml(const std::string& path);

/// The camera in the same layout, readable by read_camera_yaml.
std::string camera_yaml(const CameraModel& camera, const std::string& camera_name = "camera");

}  // namespace binpick::io
