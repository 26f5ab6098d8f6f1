#include "sample_figures.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace toptrace::plot::samples {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = kPi / 180.0;

// The cone of (an17): b = aμL, γ of (an18) for n = 1.
constexpr double kB = 0.0882;
constexpr double kGamma1 = 0.565694455e-3;
constexpr double kDelta = 0.3672e-4;  // I2 θ̇0² (an19)

double u_eff(double theta, double gamma) {  // (an18)
  return gamma / (1.0 + std::cos(theta)) + kB * std::cos(theta);
}

}  // namespace

Figure effective_potential() {
  Figure f;
  f.width_pt = 255;  // 9 cm
  f.height_pt = 180;
  Panel p;
  p.x.label = "θ (deg)";
  p.x.min = 0;
  p.x.max = 180;
  p.x.tick_step = 30;
  p.y.label = "U_{eff}(θ) (J)";
  p.y.min = -0.1;
  p.y.max = 0.3;
  p.legend.place = LegendPlace::Best;
  const int spins[] = {1, 10, 16, 23};
  for (std::size_t k = 0; k < 4; ++k) {
    const int n = spins[k];
    const double gamma = kGamma1 * n * n;
    Curve c;
    for (int i = 0; i <= 1790; ++i) {
      const double deg = 0.1 * i;
      c.x.push_back(deg);
      c.y.push_back(u_eff(deg * kDeg, gamma));
    }
    c.legend = "n = " + std::to_string(n);
    c.style.width_pt = 1.2;
    p.curves.push_back(c);
    // The minimum, cos θ = −1 + √(γ/b), while it lies inside (0°, 180°).
    const double cos_min = -1.0 + std::sqrt(gamma / kB);
    if (cos_min < 1.0) {
      const double theta = std::acos(cos_min);
      Marker m;
      m.x = theta / kDeg;
      m.y = u_eff(theta, gamma);
      m.color = palette(k);
      m.size_pt = 4.5;
      p.markers.push_back(m);
    }
    // The energy level E = U_eff(0) + δ/2 between θ = 0 and θ_max (an19).
    const double energy = u_eff(0.0, gamma) + 0.5 * kDelta;
    const double s = (gamma + kDelta) / (4 * kB);
    const double theta_max = std::acos(s - std::sqrt((1 + s) * (1 + s) - gamma / kB));
    Curve level;
    level.x = {0.0, theta_max / kDeg};
    level.y = {energy, energy};
    level.style = {palette(k), 0.8, Dash::Dashed};
    p.curves.push_back(level);
  }
  p.markers.front().label = "minimum";
  f.panels.push_back(p);
  return f;
}

namespace {

// α(γ) = A/γ + C k3 γ over γ ∈ [−γmax, γmax], broken at the asymptote γ = 0.
Curve alpha_curve(double a, double c, double k3, double gamma_max) {
  Curve curve;
  const int n = 800;
  for (int i = -n; i <= n; ++i) {
    const double g = gamma_max * i / n;
    curve.x.push_back(g);
    curve.y.push_back(i == 0 ? kNaN : a / g + c * k3 * g);  // (an33)
  }
  curve.style.width_pt = 1.2;
  return curve;
}

Panel alpha_panel(const std::string& tag, const std::string& title, double a, double c, double k3,
                  double gamma_max, double y_limit) {
  Panel p;
  p.tag = tag;
  p.title = title;
  p.x.label = "γ (rad/s)";
  p.x.min = -gamma_max;
  p.x.max = gamma_max;
  p.y.label = "α (rad/s)";
  p.y.min = -y_limit;
  p.y.max = y_limit;
  p.legend.place = LegendPlace::None;
  p.curves.push_back(alpha_curve(a, c, k3, gamma_max));
  RefLine asymptote;
  asymptote.orientation = RefLine::Orientation::Vertical;
  asymptote.value = 0.0;
  p.lines.push_back(asymptote);
  if (c * k3 != 0) {
    const double gc = std::sqrt(std::fabs(a / (c * k3)));
    RefLine crit;
    crit.value = gc;
    crit.label = "γ_{crit}";
    crit.style.dash = Dash::LongDashed;
    crit.style.width_pt = 0.6;
    p.lines.push_back(crit);
    Marker m;
    m.x = gc;
    m.y = a / gc + c * k3 * gc;
    m.label = c * k3 > 0 ? "α(γ_{crit})" : "α = 0";
    m.size_pt = 4.5;
    p.markers.push_back(m);
    if (c * k3 > 0) {
      RefLine level;
      level.orientation = RefLine::Orientation::Horizontal;
      level.value = m.y;
      level.style.width_pt = 0.6;
      p.lines.push_back(level);
    }
  }
  return p;
}

// Cones of height h, radius r, mass 0.1 kg, fixed point at the vertex (an17): A = b/I3 and
// C = (I2 − I3)/I3 (an33).
struct Cone {
  double a, c;
};
Cone cone(double h, double r) {
  const double mu = 0.1, g = 9.8;
  const double i3 = 0.3 * mu * r * r, i2_minus_i3 = 0.15 * mu * (4 * h * h - r * r);
  const double b = g * mu * 0.75 * h;
  return {b / i3, i2_minus_i3 / i3};
}

}  // namespace

Figure frequency() {
  Figure f;
  f.width_pt = 400;
  f.height_pt = 170;
  f.cols = 2;
  const Cone low = cone(0.02, 0.06), high = cone(0.12, 0.06);
  const double k3 = std::cos(30 * kDeg);
  f.panels.push_back(alpha_panel("(a)", "low top, k_3 > 0", low.a, low.c, k3, 60, 40));
  f.panels.push_back(alpha_panel("(b)", "high top, k_3 > 0", high.a, high.c, k3, 40, 400));
  return f;
}

Figure frequency_cases() {
  Figure f;
  f.width_pt = 400;
  f.height_pt = 420;
  f.cols = 2;
  f.rows = 3;
  const Cone low = cone(0.02, 0.06), high = cone(0.12, 0.06), sym = cone(0.03, 0.06);
  const double up = std::cos(30 * kDeg), down = std::cos(120 * kDeg);
  f.panels.push_back(alpha_panel("A", "low top above the horizon", low.a, low.c, up, 60, 40));
  f.panels.push_back(alpha_panel("B", "low top below the horizon", low.a, low.c, down, 60, 40));
  f.panels.push_back(alpha_panel("C", "high top above the horizon", high.a, high.c, up, 40, 400));
  f.panels.push_back(alpha_panel("D", "high top below the horizon", high.a, high.c, down, 40, 400));
  f.panels.push_back(alpha_panel("E", "symmetric top, C = 0", sym.a, sym.c, up, 40, 400));
  return f;
}

Figure strip_chart() {
  Figure f;
  f.width_pt = 420;
  f.height_pt = 200;
  f.rows = 4;
  f.font_pt = 8;
  f.axis_width_pt = 1.0;  // one crisp pixel at one pixel per point
  const char* labels[] = {"θ (deg)", "\\dot{φ} (rad/s)", "\\dot{ψ} (rad/s)", "|ΔE|/E"};
  for (int k = 0; k < 4; ++k) {
    Panel p;
    p.x.min = 0;
    p.x.max = 10;
    p.x.tick_labels = k == 3;
    if (k == 3) p.x.label = "t (s)";
    p.y.label = labels[k];
    p.y.log = k == 3;
    // Fixed limits, so that the axes do not move while the chart grows.
    static constexpr double kLimits[4][2] = {{15, 40}, {0, 2.5}, {62.2, 63.4}, {1e-14, 1e-9}};
    p.y.min = kLimits[k][0];
    p.y.max = kLimits[k][1];
    p.legend.place = LegendPlace::None;
    Curve c;
    for (int i = 0; i <= 2000; ++i) {
      const double t = 0.005 * i;
      c.x.push_back(t);
      switch (k) {
        case 0:
          c.y.push_back(20.0 + 15.0 * std::sin(2.1 * t) * std::sin(2.1 * t));
          break;
        case 1:
          c.y.push_back(1.4 + 0.9 * std::cos(4.2 * t));
          break;
        case 2:
          c.y.push_back(62.8 - 0.5 * std::cos(4.2 * t));
          break;
        default:
          c.y.push_back(i == 0 ? std::nan("") : 1e-13 * (1 + 40 * t) * (1.3 + std::sin(7 * t)));
          break;
      }
    }
    c.style.width_pt = 1.0;
    c.style.color = palette(static_cast<std::size_t>(k));
    p.curves.push_back(c);
    f.panels.push_back(p);
  }
  return f;
}

}  // namespace toptrace::plot::samples
