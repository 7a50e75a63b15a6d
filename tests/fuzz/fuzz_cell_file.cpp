// libFuzzer target: the cell file (YAML) a user writes for the real cell:
// addresses, camera, frames, limits. Refusals are std::exception naming the
// file; nothing else may happen.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "binpick/driver/cell_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)binpick::driver::parse_cell_file(text, "fuzz.yaml");
  } catch (const std::exception&) {
  }
  return 0;
}
