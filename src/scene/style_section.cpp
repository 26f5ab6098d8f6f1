// [view.style]: colours, cone sectors, line widths and the label font.
#include <array>
#include <string>

#include "scene/render_settings.hpp"
#include "scene/value_readers.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

struct ColorKey {
  std::string_view key;
  viz::Color viz::StyleOptions::*field;
};
constexpr std::array kColorKeys = {
    ColorKey{"background", &viz::StyleOptions::background},
    ColorKey{"lab_axes", &viz::StyleOptions::lab_axes},
    ColorKey{"k_vector", &viz::StyleOptions::k_vector},
    ColorKey{"gravity", &viz::StyleOptions::gravity},
    ColorKey{"body_axes", &viz::StyleOptions::body_axes},
    ColorKey{"fixed_point", &viz::StyleOptions::fixed_point},
    ColorKey{"trace", &viz::StyleOptions::trace},
    ColorKey{"trace_old", &viz::StyleOptions::trace_old},
    ColorKey{"sphere_grid", &viz::StyleOptions::sphere_grid},
    ColorKey{"sphere_equator", &viz::StyleOptions::sphere_equator},
    ColorKey{"sphere_shell", &viz::StyleOptions::sphere_shell},
    ColorKey{"ground", &viz::StyleOptions::ground},
    ColorKey{"label", &viz::StyleOptions::label},
};

struct PixelKey {
  std::string_view key;
  float viz::StyleOptions::*field;
  bool zero_allowed;  // arrow_width = 0 draws lit cylinders instead of lines
};
constexpr std::array kPixelKeys = {
    PixelKey{"trace_width", &viz::StyleOptions::trace_width_px, false},
    PixelKey{"grid_width", &viz::StyleOptions::grid_width_px, false},
    PixelKey{"arrow_width", &viz::StyleOptions::arrow_width_px, true},
    PixelKey{"label_size", &viz::StyleOptions::label_size_px, false},
};

constexpr auto kStyleKeys = [] {
  std::array<std::string_view, kColorKeys.size() + kPixelKeys.size() + 3> keys{};
  std::size_t i = 0;
  for (const ColorKey& c : kColorKeys) keys[i++] = c.key;
  keys[i++] = "cone_colors";
  keys[i++] = "cone_sectors";
  for (const PixelKey& p : kPixelKeys) keys[i++] = p.key;
  keys[i++] = "font";
  return keys;
}();

std::vector<viz::Color> read_cone_colors(const TableReader& t) {
  const toml::node& n = *t.node("cone_colors");
  const toml::array* a = n.as_array();
  const std::string expected = "an array of 1 to " + std::to_string(kMaxConeColors) +
                               " colours, e.g. [\"#e07b39\", \"#f4e6cc\"]";
  if (!a || a->empty() || a->size() > static_cast<std::size_t>(kMaxConeColors))
    t.fail_found("cone_colors", expected);
  std::vector<viz::Color> colors;
  for (std::size_t i = 0; i < a->size(); ++i)
    colors.push_back(
        color_from(t, (*a)[i], t.key_path("cone_colors") + "[" + std::to_string(i) + "]"));
  return colors;
}

}  // namespace

void read_view_style(const TableReader& t, viz::StyleOptions& style) {
  t.refuse_unknown_keys(kStyleKeys);
  for (const ColorKey& c : kColorKeys)
    if (auto color = optional_color(t, c.key)) style.*c.field = *color;
  if (t.has("cone_colors")) style.cone_colors = read_cone_colors(t);
  if (auto n = optional_integer_in(t, "cone_sectors", 0, kMaxConeSectors))
    style.cone_sectors = static_cast<int>(*n);
  for (const PixelKey& p : kPixelKeys)
    if (auto px = optional_bounded(t, p.key, Quantity::Dimensionless,
                                   {0, kMaxPixelSize, !p.zero_allowed, false}, kPlain))
      style.*p.field = static_cast<float>(*px);
  if (auto font = t.optional_string("font")) {
    if (font->empty()) t.fail("font", "found an empty string, expected a font family name");
    style.font_family = *font;
  }
}

}  // namespace toptrace::scene
