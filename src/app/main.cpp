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

int main(int argc, char** argv) {
  using namespace toptrace;
  CLI::App root;
  app::configure_root(root);
  // A command that draws: the whole command line again, in the module.
  app::add_commands(root, app::Commands{}, [argc, argv](std::string_view command) {
    return app::run_in_draw_module(command, argc, argv);
  });
  return app::run_cli(root, argc, argv);
}
