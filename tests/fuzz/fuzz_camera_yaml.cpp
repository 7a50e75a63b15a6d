// libFuzzer target: the intrinsics a user's camera comes with, in each layout
// io::read_camera reads: the input is written as camera.yaml (ROS
// camera_info, read_camera_yaml), camera.intr (perception/gqcnn
// JSON), camera.txt (a 3 x 3 matrix) and camera.cam (the layout its text
// looks like). The name is the first layout's, kept so the long runs in the
// README stay comparable. A refusal is io::InputError naming the file; any
// other exception escapes and is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include <opencv2/core/types.hpp>

#include "binpick/io/camera_io.hpp"
#include "binpick/io/error.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const char* name : {"camera.yaml", "camera.intr", "camera.txt", "camera.cam"}) {
    const std::string path = binpick::fuzz::scratch_file(name, data, size);
    try {
      (void)binpick::io::read_camera(path, cv::Size(640, 480));
    } catch (const binpick::io::InputError&) {
    }
  }
  return 0;
}
