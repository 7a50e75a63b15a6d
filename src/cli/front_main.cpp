// binpick: `plan` and `scene` here, with only the grasp core and the file
// readers linked; every other subcommand (and --help, --version) by
// binpick-full, which has them all (cli/app.hpp).
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "cli/commands.hpp"

namespace {

namespace fs = std::filesystem;

// binpick-full: beside this executable (the build tree), else installed.
std::string full_executable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::exists(exe.parent_path() / "binpick-full")) return (exe.parent_path() / "binpick-full").string();
  return std::string(BINPICK_LIBEXEC_DIR) + "/binpick-full";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace binpick::cli;
  // The subcommand: the first argument that is not an option (the global
  // options before it, -q, take no value).
  const char* sub = nullptr;
  for (int i = 1; i < argc && !sub; ++i)
    if (argv[i][0] != '-') sub = argv[i];
  if (sub && (std::strcmp(sub, "plan") == 0 || std::strcmp(sub, "scene") == 0)) {
    return run_app(argc, argv, [](CLI::App& app, const std::string& command, std::function<int()>& run) {
      add_plan_command(app, command, run);
      add_scene_command(app, run);
    });
  }
  const std::string full = full_executable();
  ::execv(full.c_str(), argv);  // argv[0] as typed: the same provenance and messages
  std::cerr << "binpick: error: " << full << ": cannot run (" << std::strerror(errno)
            << "): binpick-full has every subcommand but plan and scene\n";
  return kExitBadInput;
}
