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
#include <string>

#include <CLI/CLI.hpp>

namespace binpick::cli {

/// Adds subcommands to `app`; `command` is the command line as typed.
using AddCommands = std::function<void(CLI::App& app, const std::string& command, std::function<int()>& run)>;
/// Parses and runs: the process's exit code.
int run_app(int argc, char** argv, const AddCommands& add);

}  // namespace binpick::cli
