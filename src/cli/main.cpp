// binpick-full: every binpick subcommand (binpick runs `plan` and `scene`
// itself and hands the others here: cli/app.hpp). Exit codes: 0 success,
// 1 no grasp found, 2 bad input or usage.
#include "cli/app.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
  using namespace binpick::cli;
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
