// libFuzzer target: io::read_camera_yaml, the intrinsics a user's camera
// comes with (ROS camera_info YAML). A refusal is io::InputError naming the
// file; any other exception escapes and is a finding.
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "binpick/io/error.hpp"
#include "binpick/io/camera_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    const std::string dir = "/tmp/binpick-fuzz-camera-" + std::to_string(::getpid());
    ::mkdir(dir.c_str(), 0700);
    return dir + "/camera.yaml";
  }();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)binpick::io::read_camera_yaml(path);
  } catch (const binpick::io::InputError&) {
  }
  return 0;
}
