#include "viz/hud.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "physics/observables.hpp"
#include "util/angle_units.hpp"

namespace toptrace::viz {

std::string hud_text(const physics::Model& model, const physics::State& state, double t,
                     double relative_energy_error, const glm::dvec3& axis) {
  const Eigen::Vector3d a(axis.x, axis.y, axis.z);
  const double theta = physics::nutation_angle(model, state, a);
  const double phi_dot = physics::azimuth_rate(model, state, a);
  const double psi_dot = physics::spin_rate(model, state, a);
  // For the monospaced HUD font: names padded to 6 cells, numbers right-aligned at the
  // decimal point. φ̇, ψ̇ are φ, ψ + U+0307 (combining dot above), centred by the overlay.
  return fmt::format(
      "t      = {:7.3f} s\nθ      = {:6.2f}°\nφ̇      = {:7.3f} rev/s\nψ̇      = {:7.3f} rev/s\n"
      "|ΔE|/E = {:7.1e}",
      t, theta * 180 / std::numbers::pi, std::isfinite(phi_dot) ? phi_dot * kRevPerRad : 0.0,
      psi_dot * kRevPerRad, relative_energy_error);
}

void add_hud(FrameScene& frame, const std::string& text, const options::ViewOptions& options) {
  const options::StyleOptions& style = options.style;
  ScreenText hud;
  hud.anchor = ScreenText::Anchor::TopLeft;
  hud.position_px = {style.hud_margin_px, style.hud_margin_px};
  hud.text = text;
  hud.color = style.hud_text;
  hud.box = style.hud_box;
  hud.size_px = style.hud_size_px;
  hud.padding_px = 0.5f * style.hud_size_px;  // the panel grows with the text
  hud.font_family = style.hud_font_family;
  frame.screen_texts.push_back(std::move(hud));
}

}  // namespace toptrace::viz
