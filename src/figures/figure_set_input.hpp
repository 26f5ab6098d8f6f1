#pragma once
// A figure set's inputs as `toptrace figures` reads them before any work, and as `toptrace check
// DIR/figures.toml` reads them without drawing: the folder's scene files, its figures.toml, every
// scene read and validated, and what concerns several scenes at once (names, `order`).
#include <cstddef>
#include <filesystem>
#include <vector>

#include "figures/figure_input.hpp"

namespace toptrace::scene {
struct FigureSetFile;
}

namespace toptrace::figures {

// What make_figure_set refuses of its input before any work, without writing: the folder's scene
// files, its figures.toml, every scene (names unique, every `order` entry a figure of the set).
// Not the installed viewer library: that is the machine's, not the input's. InputError in
// make_figure_set's words; returns the figure count.
std::size_t check_figure_set(const std::filesystem::path& scenes_dir);

// The scene files of the set (every *.toml but figures.toml), sorted; InputError when the folder
// has none. `in_subfolders`: the scene files found below it, which are not part of the set.
std::vector<std::filesystem::path> figure_scene_files(
    const std::filesystem::path& scenes_dir,
    std::vector<std::filesystem::path>* in_subfolders = nullptr);

// Reads every scene of `files`; refuses the lot (InputError naming each bad file, at most 50,
// then how many more) if any is bad, two share a name, or an `order` entry names no figure.
std::vector<FigureInput> read_figure_set_inputs(const std::filesystem::path& scenes_dir,
                                                const scene::FigureSetFile& set,
                                                const std::vector<std::filesystem::path>& files);

}  // namespace toptrace::figures
