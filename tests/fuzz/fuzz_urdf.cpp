// libFuzzer target: robot::ArmModel::from_urdf_string, the arm's URDF
// (`binpick-driver check --urdf`, BINPICK_DATA_DIR's models/ur5/ur5.urdf)
// read through urdfdom. A refusal is std::runtime_error naming the source;
// any other exception escapes and is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "binpick/robot/kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)binpick::robot::ArmModel::from_urdf_string(std::string(reinterpret_cast<const char*>(data), size), "fuzz.urdf");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
