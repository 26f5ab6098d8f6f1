#pragma once
// `toptrace figures`: the paper's figure set, from scenes/paper/ into one folder with index.html.
// The options are defined in the executable (figures_command.cpp), the work is done in the
// drawing module (run_figures.cpp).
#include <string>

#include "app/command_runner.hpp"

namespace toptrace::app {

struct FiguresFlags {
  std::string output_dir = "output/paper";
  std::string scenes_dir;  // empty: the installed paper scenes, else ./scenes/paper (data_dir.hpp)
  bool quiet = false;
};

// Registers `figures` on `root`; `run` does the work.
void add_figures_command(CLI::App& root, Runner<FiguresFlags> run);

// Writes the figure set (in toptrace-draw.so and the tests). Returns the exit code.
int run_command(const FiguresFlags& flags);

}  // namespace toptrace::app
