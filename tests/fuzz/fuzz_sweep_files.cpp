// libFuzzer target: what `binpick report` and `binpick sweep --resume` read
// from a sweep's folder — DIR/sweep.json (the plan: its experiments as JSON)
// and DIR/runs/ID.json (one finished run's record) — and the report made from
// them, and its page (index.html, the Markdown through cmark-gfm). The input's first byte says which file the rest is: even, sweep.json
// (read, then the report of its runs, none of them finished); odd, the record
// of run table2_3_separated_red_8__oracle__r0000 in a folder whose sweep.json
// is that experiment's, one repeat, the oracle only (read, then the report).
// Refusals are io::InputError naming the file; any other exception escapes
// and is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "binpick/bench/experiment.hpp"
#include "binpick/bench/results_page.hpp"
#include "binpick/bench/sweep.hpp"
#include "binpick/io/error.hpp"
#include "binpick/trial/method.hpp"
#include "scratch_file.hpp"

namespace {

namespace bench = binpick::bench;
namespace fs = std::filesystem;

// A folder holding `file` (the input), under this process's scratch folder.
std::string folder_with(const std::string& name, const std::string& file, const std::uint8_t* data,
                        std::size_t size) {
  const fs::path dir = fs::path(binpick::fuzz::scratch_file(".probe", nullptr, 0)).parent_path() / name;
  fs::create_directories(dir / "runs");
  std::ofstream(dir / file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return dir.string();
}

const bench::Sweep& one_run_sweep() {
  static const bench::Sweep sweep = [] {
    bench::Experiment e = bench::read_experiment(bench::experiment_path("table2_3_separated_red_8"));
    e = bench::quick(e);
    e.planners = {*binpick::trial::method_from_string("oracle")};
    bench::Sweep s;
    s.experiments = {e};
    return s;
  }();
  return sweep;
}

// The report of the folder's runs and its page.
void report(const bench::Sweep& sweep, const std::string& dir) {
  const binpick::io::OutputSet files = bench::report_files(sweep, bench::collect_runs(sweep, {dir}).runs);
  (void)bench::results_page(sweep, files, {});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  try {
    if (data[0] % 2 == 0) {
      const std::string dir = folder_with("plan", "sweep.json", data + 1, size - 1);
      report(bench::open_sweep(dir), dir);
    } else {
      const bench::Sweep& sweep = one_run_sweep();
      static const std::string dir = [&] {
        const std::string d = folder_with("record", ".keep", nullptr, 0);
        bench::start_sweep(d, sweep);
        return d;
      }();
      static const std::string id = bench::run_id(sweep.jobs().front());
      std::ofstream(fs::path(dir) / "runs" / (id + ".json"), std::ios::binary | std::ios::trunc)
          .write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
      report(sweep, dir);
    }
  } catch (const binpick::io::InputError&) {
  }
  return 0;
}
