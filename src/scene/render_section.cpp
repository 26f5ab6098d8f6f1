// [render]: image size, anti-aliasing, backend, background and labels. The backend names are
// read here rather than with render::backend_from_name, so that the scene library does not link
// the renderer.
#include <array>

#include "scene/sections.hpp"
#include "scene/value_readers.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 5> kRenderKeys = {"size", "msaa", "backend", "transparent",
                                                         "labels"};
constexpr std::array<std::string_view, 2> kBackendNames = {"osmesa", "egl"};
constexpr std::array kBackends = {render::Backend::OSMesa, render::Backend::EGL};

}  // namespace

void read_render(const TableReader& root, Scene& scene) {
  render::RenderOptions& r = scene.rendering.render;
  r = render::RenderOptions{};
  const std::optional<TableReader> t = root.optional_table("render");
  if (!t) return;
  t->refuse_unknown_keys(kRenderKeys);
  if (auto size = optional_image_size(*t, "size")) {
    r.width = size->width;
    r.height = size->height;
  }
  if (const toml::node* n = t->node("msaa"); n && !n->is_integer())
    t->fail_found("msaa", "1, 2, 4 or 8 samples per pixel");
  if (auto msaa = t->optional_integer("msaa")) {
    if (*msaa != 1 && *msaa != 2 && *msaa != 4 && *msaa != 8)
      t->fail("msaa",
              "found " + std::to_string(*msaa) + ", expected 1 (off), 2, 4 or 8 samples per pixel");
    r.msaa = static_cast<int>(*msaa);
  }
  if (auto i = optional_choice(*t, "backend", kBackendNames)) r.backend = kBackends[*i];
  if (auto transparent = t->optional_bool("transparent")) r.transparent = *transparent;
  if (auto labels = t->optional_bool("labels")) r.labels = *labels;
}

}  // namespace toptrace::scene
