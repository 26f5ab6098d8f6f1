#include "viz/hud.hpp"

#include <fmt/format.h>

#include <array>
#include <vector>

#include "physics/observable_registry.hpp"
#include "viz/text_box.hpp"

namespace toptrace::viz {
namespace {

// θ, φ̇, ψ̇ of the traced axis at one state, SI (rad, rad/s), as the registry reads them.
std::array<double, 3> hud_axis_reading(const physics::Model& model, const physics::State& state,
                                       const glm::dvec3& axis) {
  physics::ObservableReader reader(
      model, state,
      {*physics::find_observable("theta"), *physics::find_observable("phi_dot"),
       *physics::find_observable("psi_dot")},
      Eigen::Vector3d(axis.x, axis.y, axis.z));
  std::vector<double> row;
  reader.read(0.0, state, row);
  return {row[0], row[1], row[2]};
}

// The cells a monospaced font gives `text`: one per code point, none for a combining mark
// (U+0300 … U+036F, as the dot of φ̇).
std::size_t hud_cells(std::string_view text) {
  std::size_t cells = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c & 0xC0) == 0x80) continue;  // a continuation byte
    const bool combining = c == 0xCC || (c == 0xCD && i + 1 < text.size() &&
                                         static_cast<unsigned char>(text[i + 1]) < 0xB0);
    if (!combining) ++cells;
  }
  return cells;
}

// "φ̇      = ": a name padded to 7 cells, then "= " (a longer name: one space).
std::string hud_name(std::string_view name) {
  const std::size_t cells = hud_cells(name);
  return std::string(name) + std::string(cells < 7 ? 7 - cells : 1, ' ') + "= ";
}

// One line of a quantity in `unit`: the number right-aligned (angles in 6 columns, everything
// else in 7) with the unit's decimals and suffix.
std::string hud_line(std::string_view name, const physics::ObservableSpec& spec,
                     const physics::UnitChoice& unit, double si_value) {
  const int width = spec.kind == physics::ObservableKind::Angle ? 6 : 7;
  return hud_name(name) +
         fmt::format("{:{}.{}f}{}", si_value * unit.per_si, width, unit.decimals, unit.suffix);
}

}  // namespace

HudValues hud_values(const physics::Model& model, const physics::State& state,
                     const glm::dvec3& axis) {
  const std::array<double, 3> v = hud_axis_reading(model, state, axis);
  const auto in = [](std::string_view name, std::string_view unit, double si) {
    return si * physics::find_unit(physics::observable(name).kind, unit)->per_si;
  };
  return {in("theta", "deg", v[0]), in("phi_dot", physics::kDefaultHudRateUnit, v[1]),
          in("psi_dot", physics::kDefaultHudRateUnit, v[2])};
}

std::string hud_text(const physics::Model& model, const physics::State& state, double t,
                     double relative_energy_error, const glm::dvec3& axis,
                     const std::string& axis_name, std::string_view rate_unit) {
  const std::array<double, 3> v = hud_axis_reading(model, state, axis);
  const auto line = [&](std::string_view observable, double si, std::string_view name = {}) {
    const physics::ObservableSpec& spec = physics::observable(observable);
    const std::string symbol = physics::plain_symbol(spec.symbol);
    return hud_line(name.empty() ? std::string_view(symbol) : name, spec,
                    physics::shown_unit(spec.kind, rate_unit), si);
  };
  const std::string theta = physics::plain_symbol(physics::observable("theta").symbol);
  const physics::ObservableSpec& energy = physics::observable("energy_error");
  // "θ(R₁)" names an axis other than R3 on the θ line (a subscript is one cell).
  return line("t", t) + "\n" +
         line("theta", v[0], axis_name.empty() ? theta : theta + "(" + axis_name + ")") + "\n" +
         line("phi_dot", v[1]) + "\n" + line("psi_dot", v[2]) + "\n" +
         hud_name(physics::plain_symbol(energy.symbol)) +
         fmt::format("{:7.1e}", relative_energy_error);
}

void add_hud(FrameScene& frame, const std::string& text, const options::ViewOptions& options) {
  const options::StyleOptions& style = options.style;
  // The panel grows with the text.
  ScreenText hud = text_box(style, ScreenText::Anchor::TopLeft, text, style.hud_size_px,
                            0.5f * style.hud_size_px);
  hud.color = style.hud_text;
  hud.font_family = style.hud_font_family;
  frame.screen_texts.push_back(std::move(hud));
}

}  // namespace toptrace::viz
