// binpick-full: every binpick subcommand (binpick runs `plan` and `scene`
// itself and hands the others here: cli/app.hpp). Exit codes: 0 success,
// 1 no grasp found, 2 bad input or usage.
#include <malloc.h>

#include "cli/app.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
  using namespace binpick::cli;
  // Freed memory stays with the process for the next run. Every run makes
  // its cell's mjData, which MuJoCo 2.2.2 zeroes whole: 134 MB for a
  // 20-object cell, most of it the dual solvers' njmax x njmax matrix, which
  // Newton never reads. glibc would hand each such block back to the kernel
  // when it is freed (mmap) and fault it in afresh for the next run: a
  // run's own copy of its scene took 0.6 s, 25 ms with this
  // (`BM_CopyTrialCell20`, README).
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, -1);
  return run_app(argc, argv, [](CLI::App& app, const std::string& command, std::function<int()>& run) {
    add_plan_command(app, command, run);
    add_scene_command(app, run);
    add_render_command(app, command, run);
    add_objects_command(app, run);
    add_objects_try_command(*app.get_subcommand("objects"), command, run);
    add_trial_commands(app, command, run);
    add_serve_command(app, run);
  });
}
