#include "app/figures_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <memory>

#include "app/exit_codes.hpp"
#include "figures/figure_set.hpp"
#include "util/interrupt.hpp"

namespace toptrace::app {
namespace {

struct FiguresFlags {
  std::string output_dir = "output/paper";
  std::string scenes_dir = "scenes/paper";  // relative: run from the repository root
  bool quiet = false;
};

int run(const FiguresFlags& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const figures::FigureSetResult r =
      figures::make_figure_set({f.scenes_dir, f.output_dir, f.quiet});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.interrupted) {
    std::cerr << fmt::format(
        "figures: interrupted by {} after {} figures; the {} files written are complete, "
        "index.html was not written\n",
        interrupt_signal_name(), r.figures.size(), r.files.size());
    return kExitInterrupted;
  }
  std::cerr << fmt::format("figures: wrote {} files into {} in {:.1f} s; open {}/index.html\n",
                           r.files.size(), f.output_dir, seconds, f.output_dir);
  return kExitSuccess;
}

}  // namespace

void add_figures_command(CLI::App& root) {
  auto f = std::make_shared<FiguresFlags>();
  CLI::App* cmd = root.add_subcommand(
      "figures", "The paper's figure set: figures, Table 1, videos and index.html in one folder");
  cmd->add_option("-o,--output-dir", f->output_dir, "Folder for the figure set")
      ->capture_default_str();
  cmd->add_option("--scenes", f->scenes_dir, "Folder of the set's scene files")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", f->quiet, "No progress output");
  cmd->footer(
      "Every scene in the scenes folder names one figure or video ([figure] in docs/scenes.md) "
      "and\nopens with the paper's caption. All are read and checked before anything is written.\n"
      "Examples:\n"
      "  toptrace figures                       # into output/paper, then open index.html\n"
      "  toptrace figures -o /tmp/paper --quiet\n"
      "Ctrl-C stops after the current figure (a video keeps its frames so far; exit code 130).");
  cmd->callback([f] {
    const int code = run(*f);
    if (code != kExitSuccess) throw CLI::RuntimeError(code);
  });
}

}  // namespace toptrace::app
