#include "app/check_command.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "figures/figure_input.hpp"
#include "scene/figure_set_file.hpp"
#include "scene/scene.hpp"
#include "util/error.hpp"

namespace toptrace::app {
namespace {

struct CheckOptions {
  std::vector<std::string> scenes;
};

void run_check(const CheckOptions& options) {
  int refused = 0;
  for (const std::string& path : options.scenes) {
    try {
      if (std::filesystem::path(path).filename() == scene::kFigureSetFileName) {
        if (!std::filesystem::is_regular_file(path))
          throw InputError(path + ": cannot open the figure set file");
        const scene::FigureSetFile set =
            scene::load_figure_set_file(std::filesystem::path(path).parent_path());
        std::cout << "ok: " << path << " (figure set \"" << set.title.value_or("") << "\")\n";
        continue;
      }
      const scene::Scene s = scene::load_scene(path);
      std::size_t variants = 0;
      if (s.figure) {  // everything `toptrace figures` reads of it: caption, variants, kind
        const figures::FigureInput in = figures::read_figure_input(path, path);
        variants = in.variants.size();
      } else {
        variants = scene::load_figure_variants(s).size();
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
}

}  // namespace

void add_check_command(CLI::App& root) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* cmd = root.add_subcommand("check", "Validate scene files (nothing is simulated)");
  cmd->add_option("scenes", options->scenes, "Scene files (TOML, see docs/scenes.md)")->required();
  cmd->footer(
      "Prints 'ok: FILE' for each good file and 'FILE:LINE:COLUMN: key: found ..., expected ...'\n"
      "for each bad one; exits 2 when any file is refused.\n"
      "Examples:\n"
      "  toptrace check scenes/sleeping.toml\n"
      "  toptrace check scenes/*.toml\n"
      "  toptrace check scenes/textbook/*.toml   (figure scenes and figures.toml: everything\n"
      "                                          `toptrace figures` checks of each file)\n");
  cmd->callback([options] { run_check(*options); });
}

}  // namespace toptrace::app
