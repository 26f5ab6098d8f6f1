// Fig. "PotE": U_eff(θ) of (an18) for awakened tops.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "figures/plots_2d.hpp"
#include "physics/closed_forms.hpp"
#include "plot/output.hpp"
#include "util/angles.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::figures {
namespace {

constexpr double kStepDeg = 0.25;  // θ grid of the curves and the CSV

// The curves in order of spin, dark blue to orange (matplotlib's "plasma", 0 … 0.85): the
// order of n reads off the colour, and no two of Table 1's eight share one.
constexpr std::uint32_t kSpinColors[] = {0x0d0887, 0x46039f, 0x7201a8, 0x9c179e,
                                         0xbd3786, 0xd8576b, 0xed7953, 0xfb9f3a};

plot::Color spin_color(std::size_t i, std::size_t n) {
  const std::size_t last = std::size(kSpinColors) - 1;
  const std::size_t j = n <= 1 ? 0 : (i * last + (n - 1) / 2) / (n - 1);
  return plot::Color::rgb(kSpinColors[std::min(j, last)]);
}

const physics::AwakenedTop& awakened_of(const FigureInput& in, std::size_t i) {
  const auto* top = std::get_if<physics::AwakenedTop>(&in.variants[i].closed_form);
  if (!top)
    throw InputError(in.scene.source.string() + ": figure \"" + in.def().name +
                     "\" (kind = \"potential\") needs motion = \"awakened\" in every variant; "
                     "variant " +
                     std::to_string(i) + " is \"" +
                     std::string(scene::motion_name(in.variants[i].motion)) + "\"");
  return *top;
}

std::vector<double> theta_grid_deg() {
  std::vector<double> grid;
  for (int i = 0; i <= static_cast<int>(180 / kStepDeg); ++i) grid.push_back(i * kStepDeg);
  return grid;
}

std::string spin_label(const physics::AwakenedTop& top) {
  return fmt::format("n = {:g}", top.psi_dot0 * kRevPerRad);
}

}  // namespace

plot::Figure potential_plot(const FigureInput& in) {
  plot::Panel panel;
  panel.x = {.label = "θ (deg)", .min = 0.0, .max = 180.0, .margin = 0.0, .tick_step = 30.0};
  panel.y.label = "U_{eff}(θ) (J)";
  panel.legend.place = plot::LegendPlace::OutsideRight;
  const std::vector<double> grid = theta_grid_deg();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < in.variants.size(); ++i) {
    const physics::AwakenedTop& top = awakened_of(in, i);
    const plot::Color color = spin_color(i, in.variants.size());
    plot::Curve curve{.style = {color, 1.2}, .legend = spin_label(top)};
    for (double th : grid) {
      curve.x.push_back(th);
      curve.y.push_back(th < 180 ? top.U_eff(th / kDegPerRad) : std::nan(""));  // U_eff(π) = ∞
    }
    panel.curves.push_back(std::move(curve));
    // The energy level (an14) from θ = 0 out to θmax (an19), where the motion turns back.
    const double E = top.energy(), th_max = top.theta_max() * kDegPerRad;
    panel.curves.push_back(
        {.x = {0.0, th_max}, .y = {E, E}, .style = {color, 0.8, plot::Dash::Dashed}});
    // The marks in black, the same for every curve; the first pair carries the legend.
    const double th_min = top.theta_of_least_U_eff();
    panel.markers.push_back({.x = th_min * kDegPerRad,
                             .y = top.U_eff(th_min),
                             .color = plot::kBlack,
                             .size_pt = 4.0,
                             .legend = i == 0 ? "least U_{eff}" : ""});
    panel.markers.push_back({.x = th_max,
                             .y = E,
                             .shape = plot::MarkerShape::Diamond,
                             .filled = false,
                             .color = plot::kBlack,
                             .size_pt = 5.0,
                             .legend = i == 0 ? "θ_{max} at E" : ""});
    lo = std::min(lo, top.U_eff(th_min));
    hi = std::max(hi, E);
  }
  const double pad = 0.1 * (hi - lo);
  panel.y.min = lo - pad;
  panel.y.max = hi + pad;
  plot::Figure figure{.width_pt = 430, .height_pt = 260, .panels = {std::move(panel)}};
  apply_plot_keys(in.def(), figure);
  return figure;
}

FigureRecord make_potential(const FigureInput& in, const std::filesystem::path& dir) {
  FigureRecord r;
  r.name = in.def().name;
  const plot::Figure figure = potential_plot(in);
  const plot::WriteOptions options = plot_write_options(in.def(), dir);
  for (const auto& path : plot::write_figure(figure, dir / r.name, kPlotFormats, options))
    r.files.push_back(path.filename().string());
  r.axes.push_back({"U_eff(theta)", "theta", "deg", "U_eff", "J"});
  record_drawn(figure, options, r.axes);
  const std::string csv = r.name + ".csv";
  write_file_atomically(dir / csv, dir, [&](std::ostream& out) {
    out << "n,theta_deg,U_eff_J\n";
    for (std::size_t i = 0; i < in.variants.size(); ++i) {
      const physics::AwakenedTop& top = awakened_of(in, i);
      for (double th : theta_grid_deg())
        out << fmt::format(
            "{:g},{:g},{:.17g}\n", top.psi_dot0 * kRevPerRad, th,
            th < 180 ? top.U_eff(th / kDegPerRad) : std::numeric_limits<double>::infinity());
    }
  });
  r.files.push_back(csv);
  for (std::size_t i = 0; i < in.variants.size(); ++i) {
    const physics::AwakenedTop& top = awakened_of(in, i);
    const std::string n = spin_label(top);
    r.marks.push_back({n, "theta_least_U_eff_deg", top.theta_of_least_U_eff() * kDegPerRad});
    r.marks.push_back({n, "gamma_J (an18)", top.gamma()});
    r.marks.push_back({n, "energy_J (an14)", top.energy()});
    r.marks.push_back({n, "theta_max_deg (an19)", top.theta_max() * kDegPerRad});
  }
  const physics::AwakenedTop& first = awakened_of(in, 0);
  const double n_star = physics::awakened_least_at_vertical_spin(first.p) * kRevPerRad;
  r.marks.push_back({"", "least_at_vertical_from_n_rev_s", n_star});
  r.notes.push_back(fmt::format(
      "U_eff is least at cos θ = −1 + √(γ/b) while γ < 4b, that is below ψ̇0 = {:.2f} rev/s; "
      "faster tops have their least U_eff at θ = 0 (the paper: \"greater than 24 revolutions "
      "per second\").",
      n_star));
  return r;
}

}  // namespace toptrace::figures
