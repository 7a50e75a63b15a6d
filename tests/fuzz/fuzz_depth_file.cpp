// libFuzzer target: io::read_depth, the depth files users bring (16-bit PNG,
// float TIFF, .npy). The input's first byte chooses the extension; the rest
// is the file. A refusal is io::InputError naming the file; any other
// exception escapes and is a finding. A header that claims a huge image must
// be refused before memory is allocated for it (libFuzzer's -rss_limit_mb
// and malloc limit catch it).
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "binpick/io/error.hpp"
#include "binpick/io/depth_io.hpp"

namespace {

std::string scratch_path(const char* extension) {
  static const std::string dir = [] {
    std::string d = "/tmp/binpick-fuzz-depth-" + std::to_string(::getpid());
    ::mkdir(d.c_str(), 0700);
    return d;
  }();
  return dir + "/in" + extension;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".png", ".tiff", ".npy"};
  const std::string path = scratch_path(kExtensions[data[0] % 3]);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    const binpick::DepthImage depth = binpick::io::read_depth(path);
    (void)depth;
  } catch (const binpick::io::InputError&) {
  }
  return 0;
}
