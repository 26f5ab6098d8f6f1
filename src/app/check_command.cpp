#include "app/check_command.hpp"

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/exit_codes.hpp"
#include "figures/figure_input.hpp"
#include "figures/figure_set_input.hpp"
#include "scene/figure_set_file.hpp"
#include "scene/scene.hpp"
#include "scene/work_estimate.hpp"
#include "util/error.hpp"

namespace toptrace::app {

int CheckCommand::run(const CheckFlags& options) {
  int refused = 0;
  for (const std::string& path : options.scenes) {
    try {
      if (std::filesystem::path(path).filename() == scene::kFigureSetFileName) {
        // The reader `figures` uses: a folder, FIFO or device refused in the same words.
        const scene::FigureSetFile set = scene::read_figure_set_file(path);
        // And what concerns several files at once (two scenes of one name, an `order` entry no
        // scene makes), as `figures` refuses it before any work.
        std::filesystem::path folder = std::filesystem::path(path).parent_path();
        if (folder.empty()) folder = ".";
        const std::size_t count = figures::check_figure_set(folder);
        std::cout << "ok: " << path << " (figure set \"" << set.title.value_or("") << "\", "
                  << count << " figures)\n";
        continue;
      }
      const scene::Scene s = scene::load_scene(path);
      std::size_t variants = 0;
      if (s.figure) {  // everything `toptrace figures` reads of it: caption, variants, kind
        const figures::FigureInput in = figures::read_figure_input(path, path);
        variants = in.variants.size();
      } else {
        variants = scene::load_figure_variants(s).size();
        // What `simulate` and `render` would refuse before any work (scene/work_estimate.hpp).
        scene::check_scene_work(s);
      }
      std::cout << "ok: " << path << " (" << s.title << ", motion " << scene::motion_name(s.motion)
                << ", " << s.simulation.duration << " s"
                << (s.figure && !s.figure->variants.empty()
                        ? ", figure \"" + s.figure->name + "\" with " + std::to_string(variants) +
                              " variants"
                        : "")
                << ")\n";
    } catch (const InputError& e) {
      std::cerr << "toptrace: error: " << e.what() << "\n";
      ++refused;
    }
  }
  if (refused > 0)
    throw InputError(std::to_string(refused) + " of " + std::to_string(options.scenes.size()) +
                     " scene files refused");
  return kExitSuccess;
}

}  // namespace toptrace::app
