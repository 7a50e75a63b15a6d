// libFuzzer target: the cell file (YAML) a user writes for the real cell:
// addresses, camera, frames, limits. A refusal is io::InputError naming the
// file (documented); any other exception escapes and is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "binpick/io/error.hpp"
#include "binpick/driver/cell_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)binpick::driver::parse_cell_file(text, "fuzz.yaml");
  } catch (const binpick::io::InputError&) {
  }
  return 0;
}
