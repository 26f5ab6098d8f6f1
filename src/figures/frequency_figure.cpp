// Fig. "frequency": α(γ) of (an33) for inclined tops precessing without nutation.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "figures/plots_2d.hpp"
#include "physics/closed_forms.hpp"
#include "plot/output.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::figures {
namespace {

constexpr int kSamples = 600;  // γ grid of each curve and the CSV

const physics::InclinedTop& inclined_of(const FigureInput& in, std::size_t i) {
  const auto* top = std::get_if<physics::InclinedTop>(&in.variants[i].closed_form);
  if (!top)
    throw InputError(in.scene.source.string() + ": figure \"" + in.def().name +
                     "\" (kind = \"frequency\") needs motion = \"inclined\" in every variant; "
                     "variant " +
                     std::to_string(i) + " is \"" +
                     std::string(scene::motion_name(in.variants[i].motion)) + "\"");
  return *top;
}

// α(γ) = A/γ + C k3 γ (an33).
double alpha_of(const physics::InclinedTop& top, double gamma) {
  return top.A() / gamma + top.C() * top.k3 * gamma;
}

struct Case {
  physics::InclinedTop top;
  physics::InclinedAnalysis analysis;
  double gamma_hi = 0;               // the γ range drawn: (0, gamma_hi]
  std::vector<double> gamma, alpha;  // the curve
};

Case case_of(const FigureInput& in, std::size_t i) {
  Case c{inclined_of(in, i), {}, 0, {}, {}};
  c.analysis = physics::analyse_inclined(c.top.p, c.top.k3);
  const double scale = c.analysis.gamma_crit.value_or(std::abs(c.top.gamma));
  c.gamma_hi = 3 * scale;
  for (int j = 1; j <= kSamples; ++j) {
    const double g = c.gamma_hi * j / kSamples;
    c.gamma.push_back(g);
    c.alpha.push_back(alpha_of(c.top, g));
  }
  return c;
}

plot::Panel panel_of(const Case& c, const std::string& title) {
  plot::Panel p;
  p.title = title;
  p.x = {.label = "γ (rad/s)", .min = 0.0, .max = c.gamma_hi, .margin = 0.0};
  p.y.label = "α (rad/s)";
  p.legend.place = plot::LegendPlace::Free;
  const std::optional<double>& gc = c.analysis.gamma_crit;
  // The y range shows the curve from γ_hi / 6 on (nearer 0, α runs off as A/γ) and α = 0.
  double lo = 0, hi = 0;
  for (std::size_t j = 0; j < c.gamma.size(); ++j)
    if (c.gamma[j] >= c.gamma_hi / 6) {
      lo = std::min(lo, c.alpha[j]);
      hi = std::max(hi, c.alpha[j]);
    }
  const double pad = 0.08 * (hi - lo);
  p.y.min = lo - pad;
  p.y.max = hi + pad;
  p.lines.push_back({.orientation = plot::RefLine::Orientation::Horizontal,
                     .value = 0.0,
                     .style = {plot::Color::rgb(0x999999), 0.5, plot::Dash::Solid}});
  const plot::Color blue = plot::palette(0), orange = plot::palette(1);
  const bool two_roots = gc && c.analysis.alpha_crit;  // cases C, D: (an37) has two branches
  if (two_roots) {
    plot::Curve minus{.style = {blue, 1.3}, .legend = "γ_− of (an37)"};
    plot::Curve plus{.style = {orange, 1.3}, .legend = "γ_+ of (an37)"};
    for (std::size_t j = 0; j < c.gamma.size(); ++j) {
      plot::Curve& into = c.gamma[j] <= *gc ? minus : plus;
      into.x.push_back(c.gamma[j]);
      into.y.push_back(c.alpha[j]);
    }
    plus.x.insert(plus.x.begin(), *gc);  // the branches meet at γ_crit
    plus.y.insert(plus.y.begin(), alpha_of(c.top, *gc));
    p.curves = {std::move(minus), std::move(plus)};
  } else {
    p.curves.push_back({.x = c.gamma, .y = c.alpha, .style = {blue, 1.3}, .legend = "α(γ) (an33)"});
  }
  if (gc) {
    p.lines.push_back({.orientation = plot::RefLine::Orientation::Vertical,
                       .value = *gc,
                       .style = {plot::Color::rgb(0x555555), 0.7, plot::Dash::Dashed},
                       .label = "γ_{crit}"});
    const double a = alpha_of(c.top, *gc);
    p.markers.push_back(
        {.x = *gc, .y = a, .size_pt = 5.0, .label = two_roots ? "α(γ_{crit})" : "α = 0"});
  }
  if (two_roots) {
    // C3: a rotation rate above α(γ_crit) has two precession rates (an37).
    const double alpha = 1.6 * *c.analysis.alpha_crit;
    const physics::GammaRoots roots = physics::gammas_for_alpha(c.top.p, c.top.k3, alpha);
    p.lines.push_back({.orientation = plot::RefLine::Orientation::Horizontal,
                       .value = alpha,
                       .style = {plot::Color::rgb(0x777777), 0.6, plot::Dash::Dashed}});
    for (const auto& [g, name, color] :
         {std::tuple{roots.minus, "γ_−", blue}, std::tuple{roots.plus, "γ_+", orange}})
      if (roots.count == 2 && g > 0 && g <= c.gamma_hi)
        p.markers.push_back(
            {.x = g, .y = alpha, .filled = false, .color = color, .size_pt = 5.5, .label = name});
  }
  return p;
}

std::string case_title(const FigureInput& in, std::size_t i, const Case& c) {
  return in.title(i, c.analysis.description);
}

}  // namespace

plot::Figure frequency_plot(const FigureInput& in) {
  plot::Figure f;
  f.cols = static_cast<int>(in.variants.size());
  f.width_pt = in.variants.size() == 1 ? 300 : 180 * static_cast<double>(in.variants.size());
  f.height_pt = in.variants.size() == 1 ? 230 : 210;
  for (std::size_t i = 0; i < in.variants.size(); ++i) {
    const Case c = case_of(in, i);
    plot::Panel p = panel_of(c, case_title(in, i, c));
    if (in.variants.size() > 1) {
      p.tag = fmt::format("({})", static_cast<char>('a' + i));
      p.legend.place = plot::LegendPlace::None;  // the page says which colour is which root
    }
    f.panels.push_back(std::move(p));
  }
  apply_plot_keys(in.def(), f);
  return f;
}

FigureRecord make_frequency(const FigureInput& in, const std::filesystem::path& dir) {
  FigureRecord r;
  r.name = in.def().name;
  const plot::Figure figure = frequency_plot(in);
  const plot::WriteOptions options = plot_write_options(in.def(), dir);
  for (const auto& path : plot::write_figure(figure, dir / r.name, kPlotFormats, options))
    r.files.push_back(path.filename().string());
  const bool one = in.variants.size() == 1;
  const std::string csv = r.name + ".csv";
  write_file_atomically(dir / csv, dir, [&](std::ostream& out) {
    out << (one ? "gamma_rad_s,alpha_rad_s\n" : "case,gamma_rad_s,alpha_rad_s\n");
    for (std::size_t i = 0; i < in.variants.size(); ++i) {
      const Case c = case_of(in, i);
      for (std::size_t j = 0; j < c.gamma.size(); ++j)
        out << (one ? "" : std::string(1, c.analysis.case_letter) + ",")
            << fmt::format("{:.17g},{:.17g}\n", c.gamma[j], c.alpha[j]);
    }
  });
  r.files.push_back(csv);
  for (std::size_t i = 0; i < in.variants.size(); ++i) {
    const Case c = case_of(in, i);
    const std::string panel(1, c.analysis.case_letter);
    r.axes.push_back({panel, "gamma", "rad/s", "alpha", "rad/s"});
    r.marks.push_back({panel, "k3", c.top.k3});
    r.marks.push_back({panel, "C (an33)", c.top.C()});
    if (c.analysis.gamma_crit) {
      r.marks.push_back({panel, "gamma_crit_rad_s", *c.analysis.gamma_crit});
      r.marks.push_back(
          {panel, "alpha_at_gamma_crit_rad_s", alpha_of(c.top, *c.analysis.gamma_crit)});
    }
    if (c.analysis.alpha_crit)
      r.marks.push_back({panel, "alpha_crit_rad_s (C1-C3)", *c.analysis.alpha_crit});
    r.notes.push_back(case_title(in, i, c) + ".");
  }
  record_drawn(figure, options, r.axes);
  return r;
}

}  // namespace toptrace::figures
