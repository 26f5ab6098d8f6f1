#include "figures/figure_input.hpp"

#include "scene/work_estimate.hpp"
#include "util/error.hpp"

namespace toptrace::figures {

std::string FigureInput::title(std::size_t i, const std::string& fallback) const {
  return i < def().titles.size() ? def().titles[i] : fallback;
}

FigureInput read_figure_input(const std::filesystem::path& file, const std::string& relative) {
  FigureInput in;
  in.scene = scene::load_scene(file);
  if (!in.scene.figure)
    throw InputError(file.string() +
                     ": expected a [figure] table (name, kind): every scene of the figure set "
                     "names the figure it makes");
  in.caption = read_scene_caption(file);
  in.variants = scene::load_figure_variants(in.scene);
  // What it will integrate and draw, before anything is (`check` and `figures` both read here).
  scene::check_figure_work(in.scene, in.variants);
  in.relative_path = relative;
  return in;
}

}  // namespace toptrace::figures
