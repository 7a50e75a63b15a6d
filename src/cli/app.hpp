// What both binpick executables share: the app's description, its global
// options (-q, --version), the logger, parsing and the exit code.
//
// `binpick` itself is small: it runs `plan` and `scene` (the grasp core and
// the file readers, nothing else linked: a frame planned in well under
// 50 ms, most of the old 0.2 s being the start-up of MuJoCo, assimp, HACD,
// libfreenect and their libraries) and hands every other subcommand to
// `binpick-full` (beside it, or in <libexec>/binpick once installed), which
// has them all, with the same command line, messages and exit codes.
#pragma once

#include <functional>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

namespace binpick::cli {

/// Adds subcommands to `app`; `command` is the command line as typed.
using AddCommands = std::function<void(CLI::App& app, const std::string& command, std::function<int()>& run)>;
/// Parses and runs: the process's exit code.
int run_app(int argc, char** argv, const AddCommands& add);

/// The exit code of a command line CLI11 refused: --help and --version print
/// what they print and give 0; anything else prints one line naming the
/// (sub)command, `binpick plan: error: --depth: File does not exist: x.png
/// (binpick plan --help)`, and gives 2.
inline int exit_for(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) return app.exit(e);  // 0
  std::string who = app.get_name();
  for (const CLI::App* sub = &app;;) {
    const auto parsed = sub->get_subcommands();
    if (parsed.empty()) break;
    sub = parsed.front();
    who += " " + sub->get_name();
  }
  std::cerr << who << ": error: " << e.what() << " (" << who << " --help)\n";
  return 2;
}

}  // namespace binpick::cli
