#pragma once
// `toptrace figures`: a figure set (the paper's by default), from a folder of scenes into one
// folder with index.html. Its work (figures_command.cpp) runs in the drawing module.
#include <string>

#include "app/command_spec.hpp"

namespace toptrace::app {

struct FiguresFlags {
  std::string output_dir = "output/paper";
  std::string scenes_dir;  // empty: the installed paper scenes, else ./scenes/paper (data_dir.hpp)
  bool quiet = false;
};

struct FiguresCommand : Command<FiguresFlags, RunsIn::DrawModule> {
  static CommandSpec<Flags> spec() {
    CommandSpec<Flags> c("figures",
                         "A figure set (the paper's by default): figures, data, "
                         "videos and index.html in one folder");
    c.add("-o,--output-dir", &Flags::output_dir, "Folder for the figure set")
        .show_default()
        .folder_path();
    c.add("--scenes", &Flags::scenes_dir,
          "Folder of the set's scene files; default: the paper's scenes installed with toptrace "
          "(PREFIX/share/toptrace/scenes/paper), else scenes/paper")
        .folder_path();
    c.add("-q,--quiet", &Flags::quiet, "No progress output");
    c.footer =
        "Every scene in the scenes folder names one figure or video ([figure] in docs/scenes.md) "
        "and\nopens with its caption; the folder's figures.toml names the page, its source and "
        "the\norder. All are read and checked before anything is written.\n"
        "Examples:\n"
        "  toptrace figures                       # into output/paper, then open index.html\n"
        "  toptrace figures -o /tmp/paper --quiet\n"
        "  toptrace figures --scenes scenes/textbook -o output/textbook\n"
        "The set goes beside the folder's other files and replaces or removes only its own (its\n"
        "record .toptrace-figures lists them); a file of yours at one of its paths is refused by\n"
        "name before any work. The set goes into place whole: a failure, or Ctrl-C (exit code\n"
        "130), leaves the folder as it was.";
    return c;
  }

  // Writes the figure set. Returns the exit code (130 when interrupted).
  static int run(const Flags& flags);
};

}  // namespace toptrace::app
