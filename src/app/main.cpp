// The `toptrace` executable: one add_<name>_command() per subcommand, then run.
#include <CLI/CLI.hpp>

#include "app/check_command.hpp"
#include "app/cli.hpp"
#include "app/figures_command.hpp"
#include "app/hash_command.hpp"
#include "app/render_command.hpp"
#include "app/simulate_command.hpp"
#include "app/sweep_command.hpp"
#include "app/table1_command.hpp"
#include "media/mp4_writer.hpp"

int main(int argc, char** argv) {
  toptrace::media::quiet_libav_log();
  CLI::App root;
  toptrace::app::configure_root(root);
  toptrace::app::add_check_command(root);
  toptrace::app::add_simulate_command(root);
  toptrace::app::add_table1_command(root);
  toptrace::app::add_render_command(root);
  toptrace::app::add_figures_command(root);
  toptrace::app::add_sweep_command(root);
  toptrace::app::add_hash_command(root);
  return toptrace::app::run_cli(root, argc, argv);
}
