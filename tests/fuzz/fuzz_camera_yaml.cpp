// libFuzzer target: io::read_camera_yaml, the intrinsics a user's camera
// comes with (ROS camera_info YAML). A refusal is io::InputError naming the
// file; any other exception escapes and is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "binpick/io/error.hpp"
#include "binpick/io/camera_io.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = binpick::fuzz::scratch_file("camera.yaml", data, size);
  try {
    (void)binpick::io::read_camera_yaml(path);
  } catch (const binpick::io::InputError&) {
  }
  return 0;
}
