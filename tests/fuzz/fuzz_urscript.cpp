// libFuzzer target: urscript::parse_script, the virtual cell's reading of
// the programs the driver sends (movej, movel, stopj, stopl, the guarded
// descent). A refusal is std::invalid_argument, as documented and as the
// virtual cell catches it; any other exception escapes and is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "binpick/driver/urscript.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)binpick::driver::urscript::parse_script(text);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
