#include "figures/figure_input.hpp"

#include "scene/work_estimate.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"

namespace toptrace::figures {

std::string FigureInput::title(std::size_t i, const std::string& fallback) const {
  return i < def().titles.size() ? def().titles[i] : fallback;
}

FigureInput read_figure_input(const std::filesystem::path& file, const std::string& relative) {
  // Read once: the scene, its caption and its variants come from the same bytes.
  return parse_figure_input(read_input_file(file, kMaxTextInputBytes, "scene file"), file.string(),
                            relative);
}

FigureInput parse_figure_input(std::string_view text, const std::string& name,
                               const std::string& relative) {
  FigureInput in;
  in.scene = scene::parse_scene(text, name);
  if (!in.scene.figure)
    throw InputError(name +
                     ": expected a [figure] table (name, kind): every scene of the figure set "
                     "names the figure it makes");
  in.caption = parse_scene_caption(text, name);
  in.variants = scene::parse_figure_variants(in.scene, text);
  // What it will integrate and draw, before anything is (`check` and `figures` both read here).
  scene::check_figure_work(in.scene, in.variants);
  in.relative_path = relative;
  return in;
}

}  // namespace toptrace::figures
