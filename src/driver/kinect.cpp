#include "binpick/driver/kinect.hpp"

#include <libfreenect.h>
#include <libfreenect_sync.h>

#include <stdexcept>
#include <string>

namespace binpick::driver {

void KinectConfig::validate() const {
  if (device_index < 0 || device_index > 7)
    throw std::invalid_argument("kinect.device_index must be in [0, 7], got " + std::to_string(device_index));
  if (frames_to_skip < 0 || frames_to_skip > 30)
    throw std::invalid_argument("kinect.frames_to_skip must be in [0, 30], got " + std::to_string(frames_to_skip));
  camera.validate();
  if (camera.intrinsics.width != 640 || camera.intrinsics.height != 480)
    throw std::invalid_argument("kinect.camera: the Kinect V1's depth is 640 x 480, got " +
                                std::to_string(camera.intrinsics.width) + " x " +
                                std::to_string(camera.intrinsics.height));
  if (!roi.is_whole_image()) roi.validate(camera.intrinsics.width, camera.intrinsics.height);
}

DepthImage depth_from_millimetres(const std::uint16_t* mm, int width, int height) {
  if (mm == nullptr || width <= 0 || height <= 0) throw std::invalid_argument("depth_from_millimetres: no frame");
  DepthImage depth(height, width);
  for (int v = 0; v < height; ++v) {
    const std::uint16_t* row = mm + static_cast<std::ptrdiff_t>(v) * width;
    float* out = depth.ptr<float>(v);
    for (int u = 0; u < width; ++u)
      out[u] = (row[u] == FREENECT_DEPTH_MM_NO_VALUE || row[u] > FREENECT_DEPTH_MM_MAX_VALUE)
                   ? 0.0f
                   : static_cast<float>(row[u]) * 0.001f;
  }
  return depth;
}

KinectDepth::KinectDepth(const KinectConfig& config) : config_(config) { config_.validate(); }

KinectDepth::~KinectDepth() { freenect_sync_stop(); }

trial::DepthFrame KinectDepth::capture() {
  void* buffer = nullptr;
  std::uint32_t timestamp = 0;
  for (int k = 0; k <= config_.frames_to_skip; ++k) {
    if (freenect_sync_get_depth(&buffer, &timestamp, config_.device_index, FREENECT_DEPTH_MM) != 0 || !buffer)
      throw std::runtime_error("kinect " + std::to_string(config_.device_index) +
                               ": libfreenect gave no depth frame (is a Kinect V1 plugged in, powered and "
                               "not used by another program?)");
  }
  trial::DepthFrame frame;
  // The buffer is libfreenect's until the next call: converted (copied) now.
  frame.depth = depth_from_millimetres(static_cast<const std::uint16_t*>(buffer), 640, 480);
  frame.camera = config_.camera;
  frame.roi = config_.roi;
  return frame;
}

}  // namespace binpick::driver
