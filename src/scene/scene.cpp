#include "scene/scene.hpp"

#include <array>

#include "scene/scene_variant_impl.hpp"
#include "scene/sections.hpp"
#include "scene/toml_reader.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"

namespace toptrace::scene {
namespace {

// Every top-level key a scene file may hold, each read by its own read_<section>().
constexpr std::array<std::string_view, 10> kRootKeys = {
    "title", "body",   "gravity",   "initial", "simulation",
    "view",  "render", "animation", "output",  "figure"};

}  // namespace

std::string_view motion_name(Motion m) {
  for (std::size_t i = 0; i < kPresetMotions.size(); ++i)
    if (kPresetMotions[i] == m) return kPresetNames[i];
  return "custom";
}

Scene parse_scene(std::string_view text, std::string_view source_name,
                  const SceneVariant& variant) {
  toml::table document = parse_toml(text, source_name);
  const Origins origins = apply_variant(document, variant);
  const TableReader root(document, "", std::string(source_name), &origins);
  root.refuse_unknown_keys(kRootKeys);

  Scene scene;
  scene.source = std::filesystem::path(source_name);
  scene.title = root.optional_string("title").value_or(scene.source.stem().string());
  read_body(root, scene);
  const GravityInput gravity = read_gravity(root, scene);
  read_initial(root, gravity, scene);
  read_simulation(root, scene);
  read_view(root, scene);
  read_render(root, scene);
  read_animation(root, scene);
  read_outputs(root, scene);
  read_figure(root, scene);
  return scene;
}

Scene load_scene(const std::filesystem::path& path, const SceneVariant& variant) {
  return parse_scene(read_input_file(path, kMaxTextInputBytes, "scene file"), path.string(),
                     variant);
}

std::vector<Scene> load_figure_variants(const Scene& scene) {
  if (!scene.figure || scene.figure->variants.empty()) return parse_figure_variants(scene, "");
  return parse_figure_variants(scene,
                               read_input_file(scene.source, kMaxTextInputBytes, "scene file"));
}

std::vector<Scene> parse_figure_variants(const Scene& scene, std::string_view text) {
  if (!scene.figure) return {scene};
  std::vector<Scene> out;
  for (const SceneVariant& v : scene.figure->variants)
    out.push_back(parse_scene(text, scene.source.string(), v));
  if (out.empty()) out.push_back(scene);
  if (const auto check = figure_kind_spec(scene.figure->kind).check_variants) check(scene, out);
  return out;
}

}  // namespace toptrace::scene
