// libFuzzer target: io::read_depth and io::read_mask, the depth files and
// masks users bring (16-bit PNG, float TIFF, .npy). The input's first byte
// chooses the extension; the rest is the file. A refusal is io::InputError naming the file; any other
// exception escapes and is a finding. A header that claims a huge image must
// be refused before memory is allocated for it (libFuzzer's -rss_limit_mb
// and malloc limit catch it).
#include <cstddef>
#include <cstdint>
#include <string>

#include "binpick/io/error.hpp"
#include "binpick/io/depth_io.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".png", ".tiff", ".npy"};
  const std::string path = binpick::fuzz::scratch_file(std::string("depth") + kExtensions[data[0] % 3], data + 1, size - 1);
  try {
    const binpick::DepthImage depth = binpick::io::read_depth(path);
    (void)depth;
  } catch (const binpick::io::InputError&) {
  }
  try {
    (void)binpick::io::read_mask(path);  // the same bytes as a task-space mask
  } catch (const binpick::io::InputError&) {
  }
  return 0;
}
