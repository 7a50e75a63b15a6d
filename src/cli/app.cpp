#include "cli/app.hpp"

#include <iostream>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "binpick/version.hpp"
#include "cli/commands.hpp"

namespace binpick::cli {

std::string command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) s += ' ';
    s += argv[i];
  }
  return s;
}

int run_app(int argc, char** argv, const AddCommands& add) {
  // Log lines go to stderr; stdout carries results only.
  spdlog::set_default_logger(spdlog::stderr_color_mt("binpick"));
  spdlog::set_pattern("binpick: %v");

  CLI::App app{"binpick: a physics-simulated bin-picking benchmark. Plans grasps on depth images with the "
               "training-free GDI method (Pharswan et al.) or its baselines, renders the simulated UR5 "
               "cell's Kinect V1, manages and imports objects, and runs clear-the-bin trials that reproduce "
               "the paper's Tables I-III (binpick reproduce), sweeps of them on every core or a Slurm "
               "cluster (binpick sweep).\nExit codes: 0 success, 1 no grasp found, 2 bad input or usage.",
               "binpick"};
  app.set_version_flag("--version", std::string("binpick ") + kVersion + " (commit " + kGitCommit + ")");
  app.require_subcommand(1);
  app.fallthrough();  // -q works after the subcommand too
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "Only print results and errors")->configurable(false);
  std::function<int()> run;
  add(app, command_line(argc, argv), run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return exit_for(app, e);
  }
  if (quiet) spdlog::set_level(spdlog::level::warn);
  return run();
}

}  // namespace binpick::cli
