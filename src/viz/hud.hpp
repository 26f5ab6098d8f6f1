#pragma once
// The animation's heads-up display: a block of text in the top-left corner of the image. Its
// names, symbols, units and values are the registry's (physics/observable_registry.hpp): t, θ,
// φ̇, ψ̇ and energy_error, read by physics::ObservableReader.
#include <glm/vec3.hpp>
#include <string>
#include <string_view>

#include "options/view_options.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::physics {
struct Model;
struct State;
}  // namespace toptrace::physics

namespace toptrace::viz {

// The HUD's quantities of the traced body axis `axis` (body axes, unit) at a state, in the HUD's
// default units (the page's 3D viewer keeps these as phi_dot_rev_s, psi_dot_rev_s).
struct HudValues {
  double theta_deg = 0;      // θ, the angle between the axis and k
  double phi_dot_rev_s = 0;  // φ̇ about k (0 for a top asleep at the pole, where it is undefined)
  double psi_dot_rev_s = 0;  // ψ̇ about the axis
};
HudValues hud_values(const physics::Model& model, const physics::State& state,
                     const glm::dvec3& axis = {0.0, 0.0, 1.0});

// The HUD text of a frame, one line per quantity: t, θ (about k), φ̇ and ψ̇ (about k, in
// `rate_unit`: a name of physics::unit_choices(Rate), [view.hud] units) and the relative energy
// error (the registry's energy_error), laid out for a monospaced font: each name (the registry's
// symbol as plain text) padded to 7 cells, numbers right-aligned at the decimal point. θ, φ̇, ψ̇
// are those of the traced body axis `axis` (body axes, unit: R3 by default, traced_axis.hpp);
// `axis_name`, when given, names it on the θ line ("θ(z)   = ...") for an axis other than R3.
std::string hud_text(const physics::Model& model, const physics::State& state, double t,
                     double relative_energy_error, const glm::dvec3& axis = {0.0, 0.0, 1.0},
                     const std::string& axis_name = "", std::string_view rate_unit = "rev/s");

// Appends one ScreenText holding `text` (lines separated by '\n') to frame.screen_texts, at
// style.hud_margin_px from the top-left corner, in style.hud_size_px / hud_text / hud_box /
// hud_font_family. Whether a frame has a HUD is the caller's choice ([animation].hud).
void add_hud(FrameScene& frame, const std::string& text, const options::ViewOptions& options);

}  // namespace toptrace::viz
