// libFuzzer target: urscript::parse_script, the virtual cell's reading of
// the programs the driver sends (movej, movel, stopj, stopl, the guarded
// descent). Refusals are std::exception; nothing else may happen.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "binpick/driver/urscript.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)binpick::driver::urscript::parse_script(text);
  } catch (const std::exception&) {
  }
  return 0;
}
