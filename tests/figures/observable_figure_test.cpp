// Figures of kind series and phase: the numbers in <name>.csv are the integrated motion's, in
// the plotted units (checked against an integration done here through physics alone), a phase
// portrait of a Lagrange top closes on itself after one nutation period, and figures.json's
// axes say what is plotted in which unit.
#include "figures/observable_figure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "figures/figure_input.hpp"
#include "physics/integrator.hpp"
#include "physics/observable_registry.hpp"
#include "physics/sampling.hpp"
#include "temp_dir.hpp"
#include "util/angles.hpp"
#include "viz/animation_frames.hpp"

namespace toptrace::figures {
namespace {

constexpr const char* kSeriesHead = "# Fig. \"S\": \"A series.\"\n# Shows: observables.\n";
// The cone of (an17), tilted 30° from k and let go at rest spinning at 10 rev/s.
constexpr const char* kLetGoTop =
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nmotion = \"euler\"\ntheta = \"30 deg\"\ntheta_dot = 0\nphi_dot = 0\n"
    "psi_dot = \"10 rev/s\"\n";

struct CurveRow {
  std::string panel, curve;
  double x = 0, y = 0;
};

std::vector<CurveRow> read_curve_rows(const std::filesystem::path& file, std::string& header) {
  std::ifstream in(file);
  std::getline(in, header);
  std::vector<CurveRow> rows;
  for (std::string line; std::getline(in, line);) {
    std::stringstream s(line);
    CurveRow r;
    std::string x, y;
    std::getline(s, r.panel, ',');
    std::getline(s, r.curve, ',');
    std::getline(s, x, ',');
    std::getline(s, y, ',');
    r.x = std::stod(x);
    r.y = std::stod(y);
    rows.push_back(r);
  }
  return rows;
}

FigureInput series_input(const toptrace::testing::TempDir& dir, const std::string& text) {
  return read_figure_input(dir.write("s.toml", std::string(kSeriesHead) + text), "s.toml");
}

// θ(t) of the series is the angle between R3 and k of the scene integrated here — the same
// integrator options, sampled every dt from its dense output, θ = acos((R e3, k)) computed here
// — to 1e-8°: the integration is the same; the reader takes θ from R with its columns made unit
// again, and R's columns drift from unit length by ~1e-11 in 0.5 s at this tolerance (1e-8° is
// 1.7e-10 rad).
// φ̇ is in rad/s: at the cusps (θ = 30°, let go at rest) it is 0, and it is ≥ 0 throughout.
TEST(SeriesFigure, ThetaIsTheIntegratedAngleAtTheSampleTimes) {
  const toptrace::testing::TempDir dir("series");
  const FigureInput in = series_input(dir, std::string(kLetGoTop) +
                                               "[simulation]\nduration = 0.5\ntolerance = 1e-11\n"
                                               "dt = \"10 ms\"\n[figure]\nname = \"fig-s\"\n"
                                               "kind = \"series\"\ny = [\"theta\", \"phi_dot\"]\n");
  const FigureRecord r = make_series(in, dir.path());
  EXPECT_EQ(r.files,
            (std::vector<std::string>{"fig-s.png", "fig-s.pdf", "fig-s.svg", "fig-s.csv"}));
  std::string header;
  const std::vector<CurveRow> rows = read_curve_rows(dir.path() / "fig-s.csv", header);
  EXPECT_EQ(header, "panel,curve,x,y");
  ASSERT_EQ(rows.size(), 2u * 51u);

  const scene::Scene& s = in.variants.front();
  const physics::Model model = physics::make_model(s.body, s.gravity);
  const auto integrator = physics::make_integrator(model, s.initial, s.simulation.integrator);
  std::vector<double> times;
  for (int i = 0; i <= 50; ++i) times.push_back(0.01 * i);
  const std::vector<physics::State> states = physics::sample_at(*integrator, times);
  const Eigen::Vector3d k(0, 0, 1);  // motion = "euler" puts e3 along k
  for (int i = 0; i <= 50; ++i) {
    const CurveRow& row = rows[i];
    ASSERT_EQ(row.panel, "theta");
    EXPECT_NEAR(row.x, times[i], 1e-15);
    const double theta = std::acos(std::clamp((states[i].R.col(2)).dot(k), -1.0, 1.0)) * kDegPerRad;
    EXPECT_NEAR(row.y, theta, 1e-8) << "t = " << times[i];
  }
  EXPECT_NEAR(rows[0].y, 30.0, 1e-12);
  for (int i = 51; i < 102; ++i) {
    ASSERT_EQ(rows[i].panel, "phi_dot");
    EXPECT_GE(rows[i].y, -1e-9);
  }
  EXPECT_NEAR(rows[51].y, 0.0, 1e-12);
  ASSERT_EQ(r.axes.size(), 2u);
  EXPECT_EQ(r.axes[0].y_unit, "deg");
  EXPECT_EQ(r.axes[1].y_unit, "rad/s");
  EXPECT_EQ(r.axes[0].x_unit, "s");
}

// A Lagrange top reduces to one degree of freedom, so (θ, θ̇) goes round one closed curve. Let
// go at rest at θ0 = 30°, it comes back to (30°, 0) after one nutation period T, the first
// return of θ to its least value; from then on it retraces the first loop. Sampled every
// 0.2 ms, the return is located to within half a sample: |Δθ| ≤ ½ θ̈ (Δt/2)² and |θ̇| ≤ θ̈ Δt/2
// (θ̈ < 120 rad/s² here), so 1e-4° and 0.02 rad/s; points of the second loop lie within 0.02 of
// the first (in degrees and rad/s).
TEST(PhaseFigure, ALagrangeTopsPortraitClosesOnItself) {
  const toptrace::testing::TempDir dir("phase");
  const FigureInput in =
      series_input(dir, std::string(kLetGoTop) +
                            "[simulation]\nduration = 0.6\ntolerance = 1e-12\n"
                            "dt = \"0.2 ms\"\n[figure]\nname = \"fig-p\"\n"
                            "kind = \"phase\"\nx = \"theta\"\ny = \"theta_dot\"\n");
  const FigureRecord r = make_phase(in, dir.path());
  std::string header;
  const std::vector<CurveRow> rows = read_curve_rows(dir.path() / "fig-p.csv", header);
  ASSERT_EQ(rows.size(), 3001u);
  EXPECT_EQ(rows.front().panel, "theta_dot(theta)");
  EXPECT_NEAR(rows.front().x, 30.0, 1e-12);
  EXPECT_NEAR(rows.front().y, 0.0, 1e-12);
  // The first return: the first local minimum of θ after it has left 30° by 1°.
  std::size_t back = 0;
  bool left = false;
  for (std::size_t i = 1; i + 1 < rows.size() && back == 0; ++i) {
    left = left || rows[i].x > 31;
    if (left && rows[i].x <= rows[i - 1].x && rows[i].x <= rows[i + 1].x) back = i;
  }
  ASSERT_GT(back, 0u) << "no nutation period within 0.6 s";
  EXPECT_NEAR(rows[back].x, 30.0, 1e-4);
  EXPECT_NEAR(rows[back].y, 0.0, 0.02);
  double worst = 0;
  for (std::size_t i = back; i < rows.size(); ++i) {
    double nearest = 1e9;
    for (std::size_t j = 0; j <= back; ++j)
      nearest = std::min(nearest, std::hypot(rows[i].x - rows[j].x, rows[i].y - rows[j].y));
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 0.02);
  ASSERT_EQ(r.axes.size(), 1u);
  EXPECT_EQ(r.axes[0].x, "theta");
  EXPECT_EQ(r.axes[0].x_unit, "deg");
  EXPECT_EQ(r.axes[0].y_unit, "rad/s");
}

// Varying the integrator puts two integrators' energy_error on one log axis, one curve each,
// labelled; the samples where it is 0 (t = 0) are left out and the page says so.
TEST(SeriesFigure, TwoIntegratorsEnergyErrorOnALogAxis) {
  const toptrace::testing::TempDir dir("series-energy");
  const FigureInput in = series_input(
      dir, std::string(kLetGoTop) +
               "[simulation]\nduration = 0.2\nintegrator = \"rk4\"\nstep = \"1 ms\"\n"
               "dt = \"10 ms\"\n[figure]\nname = \"fig-e\"\nkind = \"series\"\n"
               "y = [\"energy_error\"]\nlabels = [\"RK4\", \"geometric\"]\n"
               "[figure.vary]\n\"simulation.integrator\" = [\"rk4\", \"geometric\"]\n");
  const FigureRecord r = make_series(in, dir.path());
  std::string header;
  const std::vector<CurveRow> rows = read_curve_rows(dir.path() / "fig-e.csv", header);
  std::map<std::string, int> per_curve;
  for (const CurveRow& row : rows) {
    ++per_curve[row.curve];
    EXPECT_GT(row.y, 0.0);
    EXPECT_LT(row.y, 1e-3);
  }
  EXPECT_EQ(per_curve["RK4"], 20);  // 21 samples but t = 0
  EXPECT_EQ(per_curve["geometric"], 20);
  ASSERT_EQ(r.axes.size(), 1u);
  EXPECT_TRUE(r.axes[0].y_log);
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_EQ(r.runs[0].integrator, "rk4");
  EXPECT_EQ(r.runs[1].integrator, "geometric");
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("2 of its samples are not drawn"), std::string::npos) << r.notes[0];
}

// One place names an observable: the series' axis labels, the HUD of the same scene's video and
// its inset strips all write θ̇, φ̇, ψ̇ and energy_error by the registry's symbol (the plot markup
// in the figure and the inset, its plain Unicode form in the HUD's monospaced text), with the
// registry's units: the figure in rad/s, the video in [view.hud] units (rev/s by default).
TEST(SeriesFigure, LabelsAreTheRegistrysAsInTheHudAndTheInset) {
  const toptrace::testing::TempDir dir("series");
  const FigureInput in = series_input(
      dir, std::string(kLetGoTop) +
               "[simulation]\nduration = 0.5\n[animation]\nplot = [\"theta\", \"phi_dot\", "
               "\"psi_dot\", \"energy_error\"]\n[figure]\nname = \"fig-s\"\nkind = "
               "\"series\"\ny = [\"theta_dot\", \"phi_dot\", \"psi_dot\", \"energy_error\"]\n");
  const plot::Figure figure = series_plot(in);
  const std::vector<std::string> names = {"theta_dot", "phi_dot", "psi_dot", "energy_error"};
  ASSERT_EQ(figure.panels.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const physics::ObservableSpec& spec = physics::observable(names[i]);
    EXPECT_EQ(figure.panels[i].y.label,
              physics::axis_label(spec, physics::plotted_unit(spec.kind)));
  }
  EXPECT_EQ(figure.panels[0].y.label, "\\dot{θ} (rad/s)");
  EXPECT_EQ(figure.panels[3].y.label, "|E − E_{0}|/|E_{0}|");

  const scene::Scene& s = in.variants.front();
  const physics::Trajectory trajectory(physics::make_model(s.body, s.gravity), s.initial,
                                       s.simulation.integrator, 0.5);
  viz::AnimationFrames frames(trajectory, s.rendering.view, s.rendering.animation, 0.5, 640, 360);
  const viz::FrameScene f = frames.frame(3);
  std::string hud;
  for (const viz::ScreenText& t : f.screen_texts)
    if (t.text.starts_with("t ")) hud = t.text;
  ASSERT_EQ(f.charts.size(), 1u);
  const viz::StripChartData& chart = *f.charts[0].data;
  ASSERT_EQ(chart.strips.size(), 4u);
  for (std::size_t i = 1; i < names.size(); ++i) {  // the HUD and the inset show φ̇, ψ̇, error
    const physics::ObservableSpec& spec = physics::observable(names[i]);
    EXPECT_NE(hud.find("\n" + physics::plain_symbol(spec.symbol) + " "), std::string::npos)
        << names[i] << " in\n"
        << hud;
    EXPECT_EQ(chart.strips[i].label,
              physics::axis_label(spec, physics::shown_unit(spec.kind, "rev/s")));
  }
  EXPECT_EQ(chart.strips[3].label, figure.panels[3].y.label);  // one symbol, no "|ΔE|/E"
  EXPECT_EQ(hud.find("ΔE"), std::string::npos) << hud;
}

}  // namespace
}  // namespace toptrace::figures
