// The `toptrace` executable: every command's definition, registered here. check, simulate and
// table1 run in this process; the drawing commands run in toptrace-draw.so, loaded only then
// (drawing_commands.hpp, draw_module.hpp), so that this executable links no GL, Cairo, PLplot
// or libav and starts in a few milliseconds.
#include <CLI/CLI.hpp>

#include "app/check_command.hpp"
#include "app/cli.hpp"
#include "app/draw_module.hpp"
#include "app/drawing_commands.hpp"
#include "app/simulate_command.hpp"
#include "app/table1_command.hpp"

int main(int argc, char** argv) {
  using namespace toptrace;
  CLI::App root;
  app::configure_root(root);
  app::add_check_command(root);
  app::add_simulate_command(root);
  app::add_table1_command(root);
  // Whichever drawing command was chosen: the whole command line again, in the module.
  app::add_drawing_commands(root, [&root, argc, argv](const auto&) {
    return app::run_in_draw_module(root.get_subcommands().at(0)->get_name(), argc, argv);
  });
  return app::run_cli(root, argc, argv);
}
