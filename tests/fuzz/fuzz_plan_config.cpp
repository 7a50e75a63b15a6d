// libFuzzer target: io::parse_plan_config, the planner's YAML (stages, K,
// margins, the ROI). A refusal is io::InputError naming the source; any
// other exception escapes and is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "binpick/io/error.hpp"
#include "binpick/io/config_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)binpick::io::parse_plan_config(text, "fuzz.yaml");
  } catch (const binpick::io::InputError&) {
  }
  return 0;
}
