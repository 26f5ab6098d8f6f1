// [render]: image size, anti-aliasing, backend, background and labels.
#include <array>

#include "options/checks.hpp"
#include "options/names.hpp"
#include "scene/sections.hpp"
#include "scene/value_readers.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 5> kRenderKeys = {"size", "msaa", "backend", "transparent",
                                                         "labels"};

}  // namespace

void read_render(const TableReader& root, Scene& scene) {
  options::RenderOptions& r = scene.rendering.render;
  r = options::RenderOptions{};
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
    if (const options::Problem problem = options::check_msaa(*msaa)) t->fail("msaa", *problem);
    r.msaa = static_cast<int>(*msaa);
  }
  if (auto i = optional_choice(*t, "backend", options::kBackendNames))
    r.backend = options::kBackends[*i];
  if (auto transparent = t->optional_bool("transparent")) r.transparent = *transparent;
  if (auto labels = t->optional_bool("labels")) r.labels = *labels;
}

}  // namespace toptrace::scene
