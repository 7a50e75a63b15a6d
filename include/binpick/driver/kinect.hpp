// The real depth camera behind trial::DepthSource: a Kinect V1 through
// libfreenect's synchronous API, depth in millimetres along the optical axis
// (FREENECT_DEPTH_MM; 0 = no data: projector shadows, dark or specular
// surfaces, out of range).
#pragma once

#include <cstdint>

#include "binpick/core/camera.hpp"
#include "binpick/core/depth_image.hpp"
#include "binpick/core/roi.hpp"
#include "binpick/trial/interfaces.hpp"

namespace binpick::driver {

struct KinectConfig {
  int device_index = 0;  ///< libfreenect's device number, [0, 7]
  /// Intrinsics (Kinect V1 default: fx = fy = 525, principal point at the
  /// centre, 640 x 480) and X_world_camera, from a hand-eye calibration.
  CameraModel camera{kinect_v1_intrinsics(), Eigen::Isometry3d::Identity()};
  RegionOfInterest roi;  ///< the task-space in the image (whole image by default)
  /// Frames dropped before the one returned, [0, 30]: the sync API hands out
  /// the newest frame it has, which can be from before the arm left the view.
  int frames_to_skip = 2;
  void validate() const;
};

/// libfreenect's millimetre frame (row-major, width x height) as metres;
/// 0 and values above FREENECT_DEPTH_MM_MAX_VALUE (10 m) are invalid (0).
DepthImage depth_from_millimetres(const std::uint16_t* mm, int width, int height);

class KinectDepth final : public trial::DepthSource {
 public:
  explicit KinectDepth(const KinectConfig& config);
  ~KinectDepth() override;  ///< stops libfreenect's capture thread
  KinectDepth(const KinectDepth&) = delete;
  KinectDepth& operator=(const KinectDepth&) = delete;

  /// A depth frame now. Throws std::runtime_error naming the device when
  /// libfreenect has no frame (no Kinect plugged in and powered, or it is
  /// in use by another program).
  trial::DepthFrame capture() override;

 private:
  KinectConfig config_;
};

}  // namespace binpick::driver
