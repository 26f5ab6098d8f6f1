#pragma once
// One figure of the set as read: the scene, its caption, and the scenes of its panels or curves
// ([figure.vary], each validated like a scene of its own; the scene itself when it varies none).
#include <string>
#include <string_view>
#include <vector>

#include "figures/scene_caption.hpp"
#include "scene/scene.hpp"

namespace toptrace::figures {

struct FigureInput {
  scene::Scene scene;  // as written; scene.figure is set
  SceneCaption caption;
  std::vector<scene::Scene> variants;  // one per panel or curve, at least one
  std::string relative_path;           // the scene file as the page names it
  const scene::FigureDef& def() const { return *scene.figure; }
  // The title of panel i: [figure].titles[i], else `fallback`.
  std::string title(std::size_t i, const std::string& fallback) const;
};

// Reads `file`: the scene, its caption and every variant. InputError (file:line:column) when
// any of them is refused, or when the scene has no [figure].
FigureInput read_figure_input(const std::filesystem::path& file, const std::string& relative);
// The same for the scene's text in memory; `name` stands for the file in messages. What `check`
// and `figures` run on every scene of a set (and the libFuzzer target figure_scene).
FigureInput parse_figure_input(std::string_view text, const std::string& name,
                               const std::string& relative);

}  // namespace toptrace::figures
