#include "viz/hud.hpp"

#include <fmt/format.h>

#include <cmath>

#include "physics/observables.hpp"
#include "util/angles.hpp"
#include "viz/text_box.hpp"

namespace toptrace::viz {

HudValues hud_values(const physics::Model& model, const physics::State& state,
                     const glm::dvec3& axis) {
  const Eigen::Vector3d a(axis.x, axis.y, axis.z);
  const double phi_dot = physics::azimuth_rate(model, state, a);
  return {physics::nutation_angle(model, state, a) * kDegPerRad,
          std::isfinite(phi_dot) ? phi_dot * kRevPerRad : 0.0,
          physics::spin_rate(model, state, a) * kRevPerRad};
}

std::string hud_text(const physics::Model& model, const physics::State& state, double t,
                     double relative_energy_error, const glm::dvec3& axis,
                     const std::string& axis_name) {
  const HudValues v = hud_values(model, state, axis);
  // For the monospaced HUD font: names padded to 6 cells, numbers right-aligned at the
  // decimal point. φ̇, ψ̇ are φ, ψ + U+0307 (combining dot above), centred by the overlay.
  // "θ(R₁)" fills 5 of the 7 cells before '=' (a subscript is one cell).
  const std::string theta_name =
      axis_name.empty() ? "θ      " : "θ(" + axis_name + ")  " + (axis_name == "z" ? " " : "");
  return fmt::format(
      "t      = {:7.3f} s\n{}= {:6.2f}°\nφ̇      = {:7.3f} rev/s\nψ̇      = {:7.3f} rev/s\n"
      "|ΔE|/E = {:7.1e}",
      t, theta_name, v.theta_deg, v.phi_dot_rev_s, v.psi_dot_rev_s, relative_energy_error);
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
