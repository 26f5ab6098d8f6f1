#pragma once
// `toptrace figures`: a figure set from the scene files of one folder (scenes/paper/ by
// default) and its figures.toml — every figure and video they name, Table 1 where the set has
// it, figures.json (the files and the numbers each figure
// marks) and index.html — written into one folder. It composes; the numbers come from physics.
#include <filesystem>
#include <string>
#include <vector>

#include "figures/figure_record.hpp"
#include "figures/figure_set_input.hpp"

namespace toptrace::figures {

struct FigureSetOptions {
  std::filesystem::path scenes_dir = "scenes/paper";
  std::filesystem::path out_dir = "output/paper";
  bool quiet = false;  // no progress on stderr
};

struct FigureSetResult {
  std::vector<FigureRecord> figures;
  std::vector<std::string> files;  // everything written, relative to out_dir
  bool interrupted = false;        // SIGINT/SIGTERM: nothing was put into out_dir
};

// Every scene is read and validated before anything is written (InputError naming each file
// refused); the folder is made, every path of the set checked not to hold a file of the user's
// (InputError naming each) and the folder proved writable before any work (set_folder.hpp). The
// set goes into place whole: a set that fails or is interrupted leaves out_dir as it was.
FigureSetResult make_figure_set(const FigureSetOptions& options);

}  // namespace toptrace::figures
