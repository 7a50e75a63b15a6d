// For fuzz targets whose reader takes a path: the input written to a file of
// its own (one folder per process under /tmp, so parallel fuzzers do not
// share it), overwritten at each execution.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace binpick::fuzz {

/// Writes `size` bytes to /tmp/binpick-fuzz-<pid>/<name> and returns its path.
inline std::string scratch_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    const std::string d = "/tmp/binpick-fuzz-" + std::to_string(::getpid());
    ::mkdir(d.c_str(), 0700);
    return d;
  }();
  const std::string path = dir + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace binpick::fuzz
