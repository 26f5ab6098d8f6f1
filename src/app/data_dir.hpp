#pragma once
// Where toptrace finds what it ships besides the program: an installed toptrace keeps the paper's
// and the example scenes in DATADIR/toptrace/scenes (e.g. /usr/share/toptrace/scenes), found
// from the executable's own place as the drawing module is (TOPTRACE_DATA_RELDIR, e.g.
// ../share/toptrace), so that the install tree can move as a whole (cmake --install --prefix P).
#include <filesystem>

namespace toptrace::app {

// DATADIR/toptrace relative to `executable` (its folder and TOPTRACE_DATA_RELDIR).
std::filesystem::path installed_data_dir(const std::filesystem::path& executable);

// The figure set's scenes when `figures` is given no --scenes: the installed paper scenes when
// they are there (an installed toptrace), else scenes/paper in the current folder (a build run
// from the repository root). InputError naming both places when neither is a folder.
std::filesystem::path default_figure_scenes(const std::filesystem::path& executable);

}  // namespace toptrace::app
