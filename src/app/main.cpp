// The `toptrace` executable: every command of app/commands.hpp. check, simulate and table1 run in
// this process; a command that draws has its flags checked here and then runs in toptrace-draw.so,
// loaded only then (draw_module.hpp), so that this executable links no GL, Cairo, PLplot or libav
// and starts in a few milliseconds.
#include <CLI/CLI.hpp>
#include <string_view>

#include "app/cli.hpp"
#include "app/command_cli.hpp"
#include "app/commands.hpp"
#include "app/draw_module.hpp"
#include "app/exit_codes.hpp"
#include "util/interrupt.hpp"

int main(int argc, char** argv) {
  using namespace toptrace;
  CLI::App root;
  app::configure_root(root);
  // A command that draws: the whole command line again, in the module.
  app::add_commands(root, app::Commands{}, [argc, argv](std::string_view command) {
    return app::run_in_draw_module(command, argc, argv);
  });
  const int code = app::run_cli(root, argc, argv);
  // Interrupted: a second signal arriving while the process exits (the guard gone) is ignored, so
  // that the exit code stays 130 (every file is whole already).
  if (code == app::kExitInterrupted) ignore_interrupts_until_exit();
  return code;
}
