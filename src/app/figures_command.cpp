// The work of `toptrace figures` (in the drawing module).
#include "app/figures_command.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "app/data_dir.hpp"
#include "app/exit_codes.hpp"
#include "figures/figure_set.hpp"
#include "util/interrupt.hpp"

namespace toptrace::app {

int FiguresCommand::run(const FiguresFlags& f) {
  const auto t0 = std::chrono::steady_clock::now();
  std::filesystem::path scenes = f.scenes_dir;
  if (scenes.empty()) {
    std::error_code ec;
    scenes = default_figure_scenes(std::filesystem::read_symlink("/proc/self/exe", ec));
  }
  const figures::FigureSetResult r = figures::make_figure_set({scenes, f.output_dir, f.quiet});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.interrupted) {
    std::cerr << fmt::format(
        "figures: interrupted by {} after {} figures; nothing in {} was changed (a set goes "
        "into place whole or not at all), index.html was not written\n",
        interrupt_signal_name(), r.figures.size(), f.output_dir);
    return kExitInterrupted;
  }
  std::cerr << fmt::format("figures: wrote {} files into {} in {:.1f} s; open {}/index.html\n",
                           r.files.size(), f.output_dir, seconds, f.output_dir);
  return kExitSuccess;
}

}  // namespace toptrace::app
