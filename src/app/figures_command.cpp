#include "app/figures_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>
#include <utility>

namespace toptrace::app {

void add_figures_command(CLI::App& root, Runner<FiguresFlags> run) {
  auto f = std::make_shared<FiguresFlags>();
  CLI::App* cmd = root.add_subcommand(
      "figures",
      "A figure set (the paper's by default): figures, data, videos and index.html in one folder");
  cmd->add_option("-o,--output-dir", f->output_dir, "Folder for the figure set")
      ->capture_default_str();
  cmd->add_option("--scenes", f->scenes_dir,
                  "Folder of the set's scene files; default: the paper's scenes installed with "
                  "toptrace (PREFIX/share/toptrace/scenes/paper), else scenes/paper");
  cmd->add_flag("-q,--quiet", f->quiet, "No progress output");
  cmd->footer(
      "Every scene in the scenes folder names one figure or video ([figure] in docs/scenes.md) "
      "and\nopens with its caption; the folder's figures.toml names the page, its source and the\n"
      "order. All are read and checked before anything is written.\n"
      "Examples:\n"
      "  toptrace figures                       # into output/paper, then open index.html\n"
      "  toptrace figures -o /tmp/paper --quiet\n"
      "  toptrace figures --scenes scenes/textbook -o output/textbook\n"
      "Ctrl-C stops after the current figure (a video keeps its frames so far; exit code 130).");
  run_on_parse<FiguresFlags>(*cmd, f, std::move(run));
}

}  // namespace toptrace::app
