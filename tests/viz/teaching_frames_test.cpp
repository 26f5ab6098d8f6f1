// What issue 11 added to the frames: text sized with the image, the shutter's sweep (exact for
// slow spins, whole periods where a camera would strobe), the traced axis of a body whose centre
// of mass is off R3, the HUD's |ΔE|/E from the integrator's own states, the growing inset chart
// and side by side on one clock.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>

#include "options/checks.hpp"
#include "options/names.hpp"
#include "physics/closed_forms.hpp"
#include "physics/invariants.hpp"
#include "physics/observable_registry.hpp"
#include "physics/observables.hpp"
#include "physics/sampling.hpp"
#include "util/error.hpp"
#include "viz/animation_frames.hpp"
#include "viz/build_frame.hpp"
#include "viz/hud.hpp"
#include "viz/image_scale.hpp"
#include "viz/inset_chart.hpp"
#include "viz/shutter.hpp"
#include "viz/side_by_side.hpp"
#include "viz/traced_axis.hpp"

namespace toptrace::viz {
namespace {

struct Awakened {
  physics::Model model = physics::make_model(physics::cone_body(0.1, 0.12, 0.06), {});
  physics::AwakenedTop top{physics::lagrange_params(model), 0.2, 2 * std::numbers::pi * 10};
  physics::Trajectory trajectory{model, top.initial(), physics::IntegratorOptions{}, 1.0};
  options::ViewOptions view;
  options::AnimationOptions animation = [] {
    options::AnimationOptions a;
    a.fps = 30;
    a.speed = 0.35;
    a.duration = 0.7;
    return a;
  }();
};

TEST(ImageScale, TextFollowsTheImageHeightWithAFloor) {
  EXPECT_FLOAT_EQ(scaled_text_px(22, 720), 22);
  EXPECT_FLOAT_EQ(scaled_text_px(22, 2160), 66);  // 4K: three times
  EXPECT_FLOAT_EQ(scaled_text_px(22, 1080), 33);
  EXPECT_FLOAT_EQ(scaled_text_px(22, 320), 9.7777777f);
  EXPECT_FLOAT_EQ(scaled_text_px(22, 120), 9);  // never below 9 px
  EXPECT_FLOAT_EQ(scaled_text_px(6, 120), 6);   // nor above what was asked
  const Awakened s;
  for (int h : {240, 720, 2160}) {
    const FrameScene f = still_frame(s.trajectory, s.view, 0.5, h);
    ASSERT_FALSE(f.labels.empty());
    for (const Label& l : f.labels) EXPECT_FLOAT_EQ(l.size_px, scaled_text_px(22, h)) << l.text;
  }
}

TEST(Shutter, ExposureAndSweepFollowTheShutterAngle) {
  options::AnimationOptions a;
  a.fps = 30;
  a.speed = 0.5;
  a.shutter_deg = 180;
  const Exposure e = exposure_of(a);
  EXPECT_DOUBLE_EQ(e.seconds, 0.5 / 30 / 2);
  EXPECT_DOUBLE_EQ(e.frame_interval_s, 0.5 / 30);
  EXPECT_EQ(sector_period(8, 2), 2);
  EXPECT_EQ(sector_period(8, 3), 8);
  const double period = std::numbers::pi / 2;  // 2 of 8 sectors
  // 0.2 periods per frame: the plain shutter, |ω| · exposure.
  const double slow = 0.2 * period / e.frame_interval_s;
  EXPECT_DOUBLE_EQ(shown_sweep_rad(slow, e, period), slow * e.seconds);
  EXPECT_DOUBLE_EQ(shown_sweep_rad(-slow, e, period), slow * e.seconds);
  // 50 rev/s (fast_top.toml): 3.33 periods per frame, 1.67 swept, shown as 2 whole periods.
  EXPECT_NEAR(shown_sweep_rad(2 * std::numbers::pi * 50, e, period), 2 * period, 1e-12);
  // Between 0.3 and 0.5 periods per frame the sweep grows continuously to one period.
  const auto at = [&](double turn) {
    return shown_sweep_rad(turn * period / e.frame_interval_s, e, period) / period;
  };
  EXPECT_NEAR(at(0.3), 0.15, 1e-9);
  EXPECT_NEAR(at(0.5), 1.0, 1e-9);
  EXPECT_GT(at(0.4), 0.2);
  EXPECT_LT(at(0.4), 1.0);
  EXPECT_NEAR(at(0.3 + 1e-7), at(0.3), 1e-6);
  a.shutter_deg = 0;
  EXPECT_EQ(shown_sweep_rad(2 * std::numbers::pi * 50, exposure_of(a), period), 0.0);
}

TEST(Shutter, AnimationFramesCarryTheSweepOfTheirSpin) {
  Awakened s;
  s.animation.shutter_deg = 90;
  AnimationFrames frames(s.trajectory, s.view, s.animation, 0.7, 320, 240);
  // Ω3 = ψ̇0 + φ̇0 = 10.625 rev/s (an10) is constant: 0.124 rev = 0.496 periods per frame, in the
  // widening band: between the plain sweep (0.124 periods) and one period.
  const double omega3 = 2 * std::numbers::pi * 10.625;
  const double plain = omega3 * 0.25 * 0.35 / 30;
  const double sweep = frames.spin_sweep(5);
  EXPECT_GT(sweep, plain);
  EXPECT_LT(sweep, std::numbers::pi / 2 + 1e-9);
  const FrameScene f = frames.frame(5);
  ASSERT_FALSE(f.meshes.empty());
  bool cone = false;
  for (const MeshInstance& m : f.meshes)
    if (m.sectors > 0) {
      EXPECT_DOUBLE_EQ(m.sector_sweep_rad, sweep);
      cone = true;
    }
  EXPECT_TRUE(cone);
}

// asymmetric_offaxis.toml's body: the centre of mass (0.01, -0.02, 0.05) m is off R3.
TEST(TracedAxis, BodyWithTheCentreOfMassOffR3IsDrawnAndTracedAlongZ) {
  physics::BodyDef body;
  body.inertia << 2.0e-3, 1.0e-4, -5.0e-5, 1.0e-4, 3.0e-3, 2.0e-4, -5.0e-5, 2.0e-4, 1.6e-3;
  body.mass = 0.2;
  body.com = Eigen::Vector3d(0.01, -0.02, 0.05);
  const physics::Model model = physics::make_model(body, {});
  const TracedAxis axis = traced_axis(model);
  EXPECT_TRUE(axis.along_center_of_mass);
  EXPECT_TRUE(axis.unusual_body);
  EXPECT_EQ(axis_name(axis), "z");
  EXPECT_EQ(axis_caption(axis), "traced: z(t), toward the centre of mass C");
  // z(0) in body axes is the centre of mass's direction, whatever R(0) the model uses.
  physics::State s0;
  s0.omega << 1.5, -0.8, 25.0;
  const physics::Trajectory trajectory(model, s0, {}, 0.5);
  const Eigen::Vector3d zb(axis.body.x, axis.body.y, axis.body.z);
  EXPECT_NEAR(zb.norm(), 1, 1e-12);
  const options::ViewOptions view;
  const physics::State s = trajectory.at(0.4);
  const Eigen::Vector3d z = s.R * zb;
  const FrameScene f = still_frame(trajectory, view, 0.4, 720);
  // The trace ends at z(t), not at R3(t).
  ASSERT_FALSE(f.lines.empty());
  bool found = false;
  for (const Polyline& line : f.lines)
    if (!line.points.empty() &&
        glm::length(glm::dvec3(line.points.back()) - glm::dvec3(z.x(), z.y(), z.z())) < 1e-5)
      found = true;
  EXPECT_TRUE(found);
  EXPECT_GT((s.R.col(2) - z).norm(), 0.3);  // and R3 is elsewhere
  // The picture says which axis is traced, and labels the tip.
  bool caption = false, tip = false;
  for (const ScreenText& t : f.screen_texts) caption = caption || t.text == axis_caption(axis);
  for (const Label& l : f.labels) tip = tip || l.text == "z";
  EXPECT_TRUE(caption);
  EXPECT_TRUE(tip);
  // The HUD's θ is the angle of z(t) with k.
  EXPECT_NEAR(physics::nutation_angle(model, s, zb), std::acos(z.z()), 1e-12);
}

TEST(TracedAxis, LagrangeTopKeepsR3AndNoCaption) {
  const Awakened s;
  const TracedAxis axis = traced_axis(s.model);
  EXPECT_FALSE(axis.along_center_of_mass);
  EXPECT_FALSE(axis.unusual_body);
  EXPECT_EQ(axis.body, glm::dvec3(0, 0, 1));
  EXPECT_EQ(axis_caption(axis), "");
}

// The HUD's energy error is the registry's energy_error, |E − E0|/|E0| (what `simulate` and the
// figures write), of the integrator's states: at a sample time exactly the error of the stored
// state, between samples between their errors — not the error of the interpolated state.
TEST(HudEnergy, IsTheIntegratorsDriftNotTheInterpolations) {
  const Awakened s;
  const std::vector<double> errors = sample_energy_errors(s.trajectory);
  const double e0 = physics::invariants(s.model, s.trajectory.states().front()).energy;
  const auto relative = [&](const physics::State& st) {
    return std::abs(physics::invariants(s.model, st).energy - e0) / std::abs(e0);
  };
  ASSERT_GT(s.trajectory.times().size(), 10u);
  for (std::size_t i : {std::size_t{1}, std::size_t{7}, s.trajectory.times().size() - 1}) {
    EXPECT_EQ(errors[i], relative(s.trajectory.states()[i]));
    EXPECT_EQ(energy_error_at(s.trajectory, errors, s.trajectory.times()[i]), errors[i]);
  }
  const double t = 0.5 * (s.trajectory.times()[7] + s.trajectory.times()[8]);
  const double e = energy_error_at(s.trajectory, errors, t);
  EXPECT_NEAR(e, 0.5 * (errors[7] + errors[8]), 1e-30);
  const double interpolated = relative(s.trajectory.at(t));
  std::printf("|dE|/E at t = %.6f s: integrator %.3e, interpolated state %.3e\n", t, e,
              interpolated);
  EXPECT_GT(interpolated, e);  // the interpolation would show its own error, not the drift
  // The HUD prints it: frame 0 shows the initial state's error, 0.
  AnimationFrames frames(s.trajectory, s.view, s.animation, 0.7, 320, 240);
  EXPECT_NE(frames.hud(0).find("|E − E₀|/|E₀| = 0.0e+00"), std::string::npos) << frames.hud(0);
}

// The inset is data, not pixels (the renderer draws it: tests/render/render_chart_test.cpp):
// θ at the chart's times as physics computes it independently (the angle of R3 to k), |ΔE|/E as
// the envelope of the integrator's own errors, fixed limits round all the data, the palette's
// colours, the labels, one shared description for every frame, bottom right at the HUD's margin.
TEST(InsetChart, DescribesItsStripsAsDataSharedByEveryFrame) {
  Awakened s;
  s.animation.plot = {"theta", "energy_error"};
  AnimationFrames frames(s.trajectory, s.view, s.animation, 0.7, 1280, 720);
  const InsetSize size = inset_size(2, 1280, 720);
  EXPECT_EQ(size.width, 420);
  EXPECT_EQ(size.height, 150);
  EXPECT_EQ(inset_size(2, 640, 720).width, 320);  // a side-by-side half: half its width
  const FrameScene early = frames.frame(5), late = frames.frame(frames.count() - 1);
  ASSERT_EQ(early.charts.size(), 1u);
  ASSERT_EQ(late.charts.size(), 1u);
  const StripChart& chart = early.charts[0];
  EXPECT_EQ(chart.data, late.charts[0].data);  // one description, no copy per frame
  EXPECT_DOUBLE_EQ(chart.cursor_s, frames.time(5));
  EXPECT_DOUBLE_EQ(late.charts[0].cursor_s, frames.time(frames.count() - 1));
  EXPECT_EQ(chart.anchor, ScreenText::Anchor::BottomRight);
  EXPECT_EQ(chart.position_px, glm::dvec2(12.0, 12.0));  // hud_margin_px at 720 px

  const StripChartData& d = *chart.data;
  EXPECT_EQ(d.width_px, 420);
  EXPECT_EQ(d.height_px, 150);
  EXPECT_DOUBLE_EQ(d.width_pt, 420);
  EXPECT_DOUBLE_EQ(d.height_pt, 40 + 2 * 55);
  EXPECT_DOUBLE_EQ(d.duration, 0.7);
  EXPECT_EQ(d.time_label, "t (s)");
  ASSERT_EQ(d.times.size(), std::min<std::size_t>(s.trajectory.times().size(), 1500));
  EXPECT_EQ(d.times.front(), 0.0);
  EXPECT_DOUBLE_EQ(d.times.back(), 0.7);
  EXPECT_EQ(d.background, s.view.style.hud_box);
  EXPECT_EQ(d.foreground, Color(glm::vec3(s.view.style.hud_text), 1.0f));
  ASSERT_EQ(d.strips.size(), 2u);

  const ChartStrip& theta = d.strips[0];
  EXPECT_EQ(theta.label, "θ (deg)");
  EXPECT_FALSE(theta.log);
  EXPECT_EQ(theta.color, rgb(0x0072B2));  // the palette's first colour: θ is kPlotNames[0]
  ASSERT_EQ(theta.y.size(), d.times.size());
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < d.times.size(); i += 37) {
    const physics::State st = s.trajectory.at(d.times[i]);
    const Eigen::Vector3d r3 = st.R.col(2);
    // The angle of R3 to k = e3, in degrees; 1e-9 deg: the two ways round differ in rounding.
    const double expected = std::atan2(std::hypot(r3.x(), r3.y()), r3.z()) * 180 / std::numbers::pi;
    EXPECT_NEAR(theta.y[i], expected, 1e-9) << "t = " << d.times[i];
  }
  for (double v : theta.y) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // Limits fixed for the whole video: the data's range and 8 % of it each side.
  EXPECT_NEAR(theta.y_min, lo - 0.08 * (hi - lo), 1e-12);
  EXPECT_NEAR(theta.y_max, hi + 0.08 * (hi - lo), 1e-12);

  const ChartStrip& energy = d.strips[1];
  EXPECT_EQ(energy.label, "|E − E_{0}|/|E_{0}|");  // the registry's symbol, as figures write it
  EXPECT_TRUE(energy.log);
  EXPECT_EQ(energy.color, rgb(0xCC79A7));  // the palette's fourth: energy_error is kPlotNames[3]
  const std::vector<double> errors = sample_energy_errors(s.trajectory);
  double worst = 0, shown = 0;  // over the states shown: the chart ends at 0.7 of the 1 s
  for (std::size_t i = 0; i < errors.size() && s.trajectory.times()[i] <= 0.7; ++i)
    worst = std::max(worst, errors[i]);
  for (double e : energy.y)
    if (std::isfinite(e)) shown = std::max(shown, e);
  EXPECT_EQ(shown, worst);  // the envelope keeps the largest error of any state
  // Whole decades round every positive error.
  EXPECT_DOUBLE_EQ(std::log10(energy.y_max), std::round(std::log10(energy.y_max)));
  EXPECT_DOUBLE_EQ(std::log10(energy.y_min), std::round(std::log10(energy.y_min)));
  EXPECT_GE(energy.y_max, worst);
  for (double e : energy.y)
    if (e > 0) {
      EXPECT_GE(e, energy.y_min);
    }

  options::AnimationOptions no_plot = s.animation;
  no_plot.plot.clear();
  AnimationFrames plain(s.trajectory, s.view, no_plot, 0.7, 1280, 720);
  EXPECT_TRUE(plain.frame(5).charts.empty());
}

TEST(SideBySide, OneClockTwoTitledHalvesOrARefusal) {
  const Awakened s;
  SideInput left{&s.trajectory, s.view, s.animation, 0.7, "left"};
  SideInput right = left;
  right.title = "right";
  right.duration = 0.35;  // the shorter side holds its last frame
  SideBySideFrames frames(left, right, 1280, 720);
  EXPECT_EQ(frames.layout().left_width, 640);
  EXPECT_EQ(frames.layout().right_width, 640);
  EXPECT_EQ(frames.count(), options::frame_count(0.7, 30, 0.35));
  EXPECT_DOUBLE_EQ(frames.time(10), 10 * 0.35 / 30);
  const FrameScene l = frames.left(frames.count() - 1), r = frames.right(frames.count() - 1);
  const auto has = [](const FrameScene& f, const std::string& text) {
    for (const ScreenText& t : f.screen_texts)
      if (t.text == text) return true;
    return false;
  };
  EXPECT_TRUE(has(l, "left"));
  EXPECT_TRUE(has(r, "right"));
  // The title sits in the bottom-left corner, stacked above a caption when there is one (the
  // renderer places it beyond that panel's real height).
  for (const ScreenText& t : l.screen_texts)
    if (t.text == "left") {
      EXPECT_EQ(t.anchor, ScreenText::Anchor::BottomLeft);
      EXPECT_EQ(t.position_px, glm::dvec2(12.0, 12.0));
      EXPECT_EQ(t.stack_gap_px, 6.0f);  // half the margin
    }
  EXPECT_NE(l.screen_texts.front().text, r.screen_texts.front().text);  // each its own HUD
  SideInput other = right;
  other.animation.fps = 60;
  try {
    SideBySideFrames refused(left, other, 1280, 720);
    FAIL() << "two clocks accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "side by side: found fps = 30, speed = 0.35 in left but fps = 60, speed = 0.35 "
                 "in right, expected the same fps and speed (side by side, both run on one "
                 "clock)");
  }
}

// The HUD and the inset name, unit and compute their quantities through the registry of
// observables (physics/observable_registry.hpp), the one place figures read too: every text is
// the registry's symbol (plain in the HUD, markup in the inset), every unit one of its unit
// choices, every value the ObservableReader's; [view.hud] units switches the rates of both.
const std::vector<std::string> kAllStrips = {"theta", "phi_dot", "psi_dot", "energy_error"};

// The HUD's text among a frame's screen texts (the one holding "t      = ").
std::string hud_of(const FrameScene& f) {
  for (const ScreenText& t : f.screen_texts)
    if (t.text.starts_with("t      = ")) return t.text;
  return "";
}

std::string plain(std::string_view name) {
  return physics::plain_symbol(physics::observable(name).symbol);
}

TEST(ObservableTexts, HudAndInsetUseTheRegistrysSymbolsAndUnits) {
  Awakened s;
  s.animation.plot = kAllStrips;
  AnimationFrames frames(s.trajectory, s.view, s.animation, 0.7, 1280, 720);
  const FrameScene f = frames.frame(4);
  const std::string hud = hud_of(f);
  ASSERT_FALSE(hud.empty());
  // Each line opens with the registry's symbol as plain text; rates in the default rev/s.
  EXPECT_EQ(hud.find(plain("t") + "      = "), 0u) << hud;
  EXPECT_NE(hud.find("\n" + plain("theta") + "      = "), std::string::npos) << hud;
  EXPECT_NE(hud.find("\n" + plain("phi_dot") + "      = "), std::string::npos) << hud;
  EXPECT_NE(hud.find("\n" + plain("psi_dot") + "      = "), std::string::npos) << hud;
  EXPECT_NE(hud.find("\n" + plain("energy_error") + " = "), std::string::npos) << hud;
  EXPECT_EQ(plain("phi_dot"), "φ̇");
  EXPECT_EQ(plain("energy_error"), "|E − E₀|/|E₀|");  // as the figures, not "|ΔE|/E"
  EXPECT_NE(hud.find(" rev/s\n"), std::string::npos) << hud;

  ASSERT_EQ(f.charts.size(), 1u);
  const StripChartData& d = *f.charts[0].data;
  ASSERT_EQ(d.strips.size(), 4u);
  for (std::size_t i = 0; i < d.strips.size(); ++i) {
    const physics::ObservableSpec& spec = physics::observable(kAllStrips[i]);
    EXPECT_EQ(d.strips[i].label,
              physics::axis_label(spec, physics::shown_unit(spec.kind, "rev/s")));
  }
  EXPECT_EQ(d.strips[1].label, "\\dot{φ} (rev/s)");
  EXPECT_EQ(d.strips[3].label, "|E − E_{0}|/|E_{0}|");
  EXPECT_EQ(d.strips[0].label, "θ (deg)");
}

// [view.hud] units = "rad/s" or "deg/s": the inset's rates are the rev/s values × 2π or × 360
// (1e-12 relative: one multiplication's rounding each way), θ and the energy error stay; the
// HUD writes the same numbers with the new unit, its other lines as they were.
TEST(ObservableTexts, HudUnitsSwitchTheRatesOfTheHudAndTheInset) {
  const Awakened s;
  std::vector<StripChartData> data;
  std::vector<std::string> huds;
  for (const char* unit : {"rev/s", "rad/s", "deg/s"}) {
    Awakened u;
    u.animation.plot = kAllStrips;
    u.view.hud.rate_unit = unit;
    AnimationFrames frames(u.trajectory, u.view, u.animation, 0.7, 1280, 720);
    const FrameScene f = frames.frame(6);
    data.push_back(*f.charts.at(0).data);
    huds.push_back(hud_of(f));
  }
  const double factor[] = {1.0, 2 * std::numbers::pi, 360.0};
  for (std::size_t u = 1; u < 3; ++u) {
    for (std::size_t strip : {std::size_t{1}, std::size_t{2}}) {  // φ̇, ψ̇
      const std::vector<double>& rev = data[0].strips[strip].y;
      const std::vector<double>& other = data[u].strips[strip].y;
      ASSERT_EQ(rev.size(), other.size());
      for (std::size_t i = 0; i < rev.size(); ++i)
        EXPECT_NEAR(other[i], rev[i] * factor[u], 1e-12 * std::abs(rev[i] * factor[u]))
            << "strip " << strip << " point " << i;
    }
    EXPECT_EQ(data[u].strips[0].y, data[0].strips[0].y);  // θ in degrees whatever the rates
    const std::vector<double>& e = data[u].strips[3].y;   // NaN where a bin holds no state
    ASSERT_EQ(e.size(), data[0].strips[3].y.size());
    for (std::size_t i = 0; i < e.size(); ++i)
      EXPECT_TRUE(e[i] == data[0].strips[3].y[i] ||
                  (std::isnan(e[i]) && std::isnan(data[0].strips[3].y[i])));
  }
  EXPECT_EQ(data[1].strips[1].label, "\\dot{φ} (rad/s)");
  EXPECT_EQ(data[2].strips[2].label, "\\dot{ψ} (deg/s)");
  // The HUD: ψ̇ = n = 10 rev/s at the start and about so later; the lines in each unit.
  const physics::State st = s.trajectory.at(6 * 0.35 / 30);
  const HudValues v = hud_values(s.model, st);
  char line[3][64];
  std::snprintf(line[0], sizeof line[0], "ψ̇      = %7.3f rev/s", v.psi_dot_rev_s);
  std::snprintf(line[1], sizeof line[1], "ψ̇      = %7.3f rad/s", v.psi_dot_rev_s * factor[1]);
  std::snprintf(line[2], sizeof line[2], "ψ̇      = %7.1f deg/s", v.psi_dot_rev_s * factor[2]);
  for (std::size_t u = 0; u < 3; ++u) {
    EXPECT_NE(huds[u].find(line[u]), std::string::npos) << huds[u] << "\nexpected " << line[u];
    EXPECT_EQ(huds[u].substr(0, huds[u].find('\n')), huds[0].substr(0, huds[0].find('\n')));
  }
}

// Every name the inset accepts is an observable of the registry (options cannot see physics: the
// list is checked here).
TEST(ObservableTexts, TheInsetsNamesAreRegistryNames) {
  for (const std::string_view name : options::kPlotNames)
    EXPECT_TRUE(physics::find_observable(name).has_value()) << name;
}

}  // namespace
}  // namespace toptrace::viz
