// libFuzzer target: bench::read_experiment, an experiment file (the scene,
// the planners, K, the attempt, the limits, the planner's configuration),
// and the sweep's --grid axes applied to it. The input's first byte says
// whether it is the file alone (even) or a first line of --grid axes
// separated by ';' followed by the file (odd). Refusals are io::InputError
// naming the file (std::invalid_argument for a malformed axis); any other
// exception escapes and is a finding. Object names are checked against the
// built-in catalogue (BINPICK_SOURCE_DIR/models/objects).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "binpick/bench/experiment.hpp"
#include "binpick/io/error.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<std::string> axes;
  if (data[0] % 2 == 1) {
    const std::size_t eol = text.find('\n');
    const std::string line = text.substr(0, eol);
    text = eol == std::string::npos ? std::string() : text.substr(eol + 1);
    for (std::size_t start = 0; start <= line.size();) {
      const std::size_t end = std::min(line.find(';', start), line.size());
      if (end > start) axes.push_back(line.substr(start, end - start));
      start = end + 1;
    }
  }
  const std::string path =
      binpick::fuzz::scratch_file("experiment.yaml", reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  try {
    if (axes.empty()) {
      (void)binpick::bench::read_experiment(path);
    } else {
      std::vector<binpick::bench::GridAxis> grid;
      for (const auto& a : axes) grid.push_back(binpick::bench::parse_grid_axis(a));
      (void)binpick::bench::expand_grid(path, grid);
    }
  } catch (const binpick::io::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
