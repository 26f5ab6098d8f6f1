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
  Color options::StyleOptions::*field;
};
constexpr std::array kColorKeys = {
    ColorKey{"background", &options::StyleOptions::background},
    ColorKey{"lab_axes", &options::StyleOptions::lab_axes},
    ColorKey{"k_vector", &options::StyleOptions::k_vector},
    ColorKey{"gravity", &options::StyleOptions::gravity},
    ColorKey{"body_axes", &options::StyleOptions::body_axes},
    ColorKey{"fixed_point", &options::StyleOptions::fixed_point},
    ColorKey{"trace", &options::StyleOptions::trace},
    ColorKey{"trace_old", &options::StyleOptions::trace_old},
    ColorKey{"sphere_grid", &options::StyleOptions::sphere_grid},
    ColorKey{"sphere_equator", &options::StyleOptions::sphere_equator},
    ColorKey{"sphere_shell", &options::StyleOptions::sphere_shell},
    ColorKey{"ground", &options::StyleOptions::ground},
    ColorKey{"label", &options::StyleOptions::label},
    ColorKey{"body", &options::StyleOptions::body},
    ColorKey{"center_of_mass", &options::StyleOptions::center_of_mass},
    ColorKey{"bounds", &options::StyleOptions::bounds},
};

struct PixelKey {
  std::string_view key;
  float options::StyleOptions::*field;
  bool zero_allowed;  // arrow_width = 0 draws lit cylinders instead of lines
};
constexpr std::array kPixelKeys = {
    PixelKey{"trace_width", &options::StyleOptions::trace_width_px, false},
    PixelKey{"grid_width", &options::StyleOptions::grid_width_px, false},
    PixelKey{"arrow_width", &options::StyleOptions::arrow_width_px, true},
    PixelKey{"label_size", &options::StyleOptions::label_size_px, false},
    PixelKey{"bounds_width", &options::StyleOptions::bounds_width_px, false},
};

constexpr auto kStyleKeys = [] {
  std::array<std::string_view, kColorKeys.size() + kPixelKeys.size() + 4> keys{};
  std::size_t i = 0;
  for (const ColorKey& c : kColorKeys) keys[i++] = c.key;
  keys[i++] = "cone_colors";
  keys[i++] = "cone_sectors";
  for (const PixelKey& p : kPixelKeys) keys[i++] = p.key;
  keys[i++] = "font";
  keys[i++] = "body_axis_labels";
  return keys;
}();

std::vector<Color> read_cone_colors(const TableReader& t) {
  const toml::node& n = *t.node("cone_colors");
  const toml::array* a = n.as_array();
  const std::string expected = "an array of 1 to " + std::to_string(options::kMaxConeColors) +
                               " colours, e.g. [\"#e07b39\", \"#f4e6cc\"]";
  if (!a || a->empty() || a->size() > static_cast<std::size_t>(options::kMaxConeColors))
    t.fail_found("cone_colors", expected);
  std::vector<Color> colors;
  for (std::size_t i = 0; i < a->size(); ++i)
    colors.push_back(
        color_from(t, (*a)[i], t.key_path("cone_colors") + "[" + std::to_string(i) + "]"));
  return colors;
}

}  // namespace

void read_view_style(const TableReader& t, options::StyleOptions& style) {
  t.refuse_unknown_keys(kStyleKeys);
  for (const ColorKey& c : kColorKeys)
    if (auto color = optional_color(t, c.key)) style.*c.field = *color;
  if (t.has("cone_colors")) style.cone_colors = read_cone_colors(t);
  if (auto n = optional_integer_in(t, "cone_sectors", 0, options::kMaxConeSectors))
    style.cone_sectors = static_cast<int>(*n);
  for (const PixelKey& p : kPixelKeys)
    if (auto px = optional_bounded(t, p.key, Quantity::Dimensionless,
                                   {0, options::kMaxPixelSize, !p.zero_allowed, false}))
      style.*p.field = static_cast<float>(*px);
  if (const toml::node* n = t.node("body_axis_labels")) {
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3 || !a->is_homogeneous(toml::node_type::string))
      t.fail_found("body_axis_labels",
                   "3 strings, the labels of R1, R2, R3, e.g. [\"R₁(0)\", "
                   "\"R₂(0)\", \"R₃(0)\"]");
    style.body_axis_labels.clear();
    for (const toml::node& label : *a)
      style.body_axis_labels.emplace_back(*label.value<std::string_view>());
  }
  if (auto font = t.optional_string("font")) {
    if (font->empty()) t.fail("font", "found an empty string, expected a font family name");
    style.font_family = *font;
  }
}

}  // namespace toptrace::scene
