#include "figures/figure_set_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <system_error>

#include "scene/figure_set_file.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"

namespace toptrace::figures {

namespace fs = std::filesystem;

std::vector<fs::path> figure_scene_files(const fs::path& scenes_dir,
                                         std::vector<fs::path>* in_subfolders) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(scenes_dir, ec)) {
    if (e.path().extension() == ".toml" && e.path().filename() != scene::kFigureSetFileName) {
      // A FIFO, device or folder named like a scene is refused as `check` refuses it, not
      // skipped; a link to nothing is kept, and its reading says why it cannot be read.
      require_regular_input_file(e.path(), "scene file");
      files.push_back(e.path());
      continue;
    }
    if (in_subfolders && e.is_directory()) {
      std::error_code sub_ec;
      for (const auto& f : fs::recursive_directory_iterator(e.path(), sub_ec))
        if (f.is_regular_file() && f.path().extension() == ".toml" &&
            f.path().filename() != scene::kFigureSetFileName)
          in_subfolders->push_back(f.path());
    }
  }
  if (ec)
    throw InputError(scenes_dir.string() + ": cannot read the scenes folder (" + ec.message() +
                     ")");
  if (files.empty()) throw InputError(scenes_dir.string() + ": no scene files (*.toml) in it");
  std::sort(files.begin(), files.end());
  if (in_subfolders) std::sort(in_subfolders->begin(), in_subfolders->end());
  return files;
}

std::vector<FigureInput> read_figure_set_inputs(const fs::path& scenes_dir,
                                                const scene::FigureSetFile& set,
                                                const std::vector<fs::path>& files) {
  std::vector<FigureInput> inputs;
  std::vector<std::string> errors;
  std::set<std::string> names;
  for (const fs::path& file : files) {
    try {
      FigureInput in = read_figure_input(file, file.lexically_normal().generic_string());
      if (!names.insert(in.def().name).second)
        throw InputError(file.string() + ": figure.name: found \"" + in.def().name +
                         "\", which another scene in " + scenes_dir.string() +
                         " names too, expected a name of its own");
      inputs.push_back(std::move(in));
    } catch (const InputError& e) {
      errors.push_back(e.what());
    }
  }
  for (const scene::FigureSetFile::Entry& e : set.order)
    if (e.name == "table1" ? !set.table1 : !names.count(e.name))
      errors.push_back(e.where + ": found \"" + e.name + "\", " +
                       (e.name == "table1"
                            ? std::string("but table1 = false")
                            : "which no scene in " + scenes_dir.string() + " names") +
                       ", expected the name of a figure of the set");
  if (!errors.empty()) {
    // Each refusal named, up to a screenful: a set of a million bad names says how many more.
    constexpr std::size_t kErrorsShown = 50;
    std::string message;
    for (std::size_t i = 0; i < errors.size() && i < kErrorsShown; ++i) message += errors[i] + "\n";
    if (errors.size() > kErrorsShown)
      message += fmt::format("... and {} more\n", errors.size() - kErrorsShown);
    message += fmt::format("{} of {} scene files in {} refused; nothing was written", errors.size(),
                           files.size(), scenes_dir.string());
    throw InputError(message);
  }
  return inputs;
}

std::size_t check_figure_set(const fs::path& scenes_dir) {
  const std::vector<fs::path> files = figure_scene_files(scenes_dir);
  return read_figure_set_inputs(scenes_dir, scene::load_figure_set_file(scenes_dir), files).size();
}

}  // namespace toptrace::figures
