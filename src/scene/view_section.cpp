// [view]: what a frame shows and how, in the subtables camera, light, style, show, trace and
// geometry. A cone body is drawn with its real proportions unless the geometry says otherwise.
#include <algorithm>
#include <array>

#include "scene/sections.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 6> kViewKeys = {"camera", "light", "style",
                                                       "show",   "trace", "geometry"};
// The longer of the cone's height and radius is drawn this long (world units, sphere radius 1),
// as viz's default cone height: the R3 rod still shows between the base and the sphere.
constexpr double kConeDrawnSize = 0.8;

template <typename Options>
void read_part(const std::optional<TableReader>& view, std::string_view key, Options& options,
               void (*read)(const TableReader&, Options&)) {
  if (!view) return;
  if (const std::optional<TableReader> part = view->optional_table(key)) read(*part, options);
}

}  // namespace

void read_view(const TableReader& root, Scene& scene) {
  options::ViewOptions& view = scene.rendering.view;
  view = options::ViewOptions{};
  if (scene.cone) {
    const double longer = std::max(scene.cone->height, scene.cone->radius);
    view.geometry.cone_height = kConeDrawnSize * scene.cone->height / longer;
    view.geometry.cone_radius = kConeDrawnSize * scene.cone->radius / longer;
  }
  const std::optional<TableReader> t = root.optional_table("view");
  if (t) t->refuse_unknown_keys(kViewKeys);
  read_part(t, "camera", view.camera, read_view_camera);
  read_part(t, "light", view.light, read_view_light);
  read_part(t, "style", view.style, read_view_style);
  read_part(t, "show", view.show, read_view_show);
  read_part(t, "trace", view.trace, read_view_trace);
  read_part(t, "geometry", view.geometry, read_view_geometry);
}

}  // namespace toptrace::scene
