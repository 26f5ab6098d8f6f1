#include "viz/inset_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "physics/observables.hpp"
#include "physics/sampling.hpp"
#include "plot/figure.hpp"
#include "plot/reveal.hpp"

namespace toptrace::viz {
namespace {

constexpr double kWidthPt = 420;               // the chart at 720 px of image height
constexpr double kAxesPt = 40, kStripPt = 55;  // x axis with its labels; one strip
constexpr double kFontPt = 10.5;               // 14 px text at 720 px: legible in a video
constexpr std::size_t kMaxPoints = 1500;       // per curve: ~3 per pixel column
constexpr double kRevPerRad = 1 / (2 * std::numbers::pi);
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

plot::Color plot_color(const Color& c, double alpha) {
  return {c.r, c.g, c.b, alpha};
}

const char* label_of(options::PlotQuantity q) {
  switch (q) {
    case options::PlotQuantity::Theta:
      return "θ (deg)";
    case options::PlotQuantity::PhiDot:
      return "\\dot{φ} (rev/s)";
    case options::PlotQuantity::PsiDot:
      return "\\dot{ψ} (rev/s)";
    case options::PlotQuantity::EnergyError:
      return "|ΔE|/E";
  }
  return "";
}

// Fixed limits from all the data, so the axes stay put while the curve grows.
void set_limits(plot::Axis& y, const std::vector<double>& v) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double x : v)
    if (std::isfinite(x) && (!y.log || x > 0)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  if (y.log) {
    if (!(lo <= hi)) lo = hi = 1e-16;  // no error at all: an empty decade
    double a = std::floor(std::log10(lo)), b = std::ceil(std::log10(hi));
    if (b <= a) b = a + 1;
    y.min = std::pow(10.0, a);
    y.max = std::pow(10.0, b);
    return;
  }
  if (!(lo <= hi)) lo = hi = 0;  // undefined everywhere (φ̇ of a sleeping top)
  const double mid = 0.5 * (lo + hi), span = hi - lo;
  const double pad = span < 1e-9 * std::max(1.0, std::abs(mid))
                         ? std::max(0.05 * std::abs(mid), 0.5)
                         : 0.08 * span;
  y.min = lo - pad;
  y.max = hi + pad;
}

}  // namespace

InsetSize inset_size(std::size_t strips, int image_width, int image_height) {
  const double height_pt = kAxesPt + kStripPt * static_cast<double>(strips);
  const double scale =
      std::min(static_cast<double>(image_height) / 720.0, 0.5 * image_width / kWidthPt);
  return {std::max(2, static_cast<int>(std::lround(kWidthPt * scale))),
          std::max(2, static_cast<int>(std::lround(height_pt * scale))), scale};
}

InsetChart::InsetChart(const physics::Trajectory& trajectory, const TracedAxis& axis,
                       const std::vector<double>& energy_error,
                       const std::vector<options::PlotQuantity>& strips, double duration,
                       int image_width, int image_height, const options::StyleOptions& style) {
  const physics::Model& model = trajectory.model();
  const Eigen::Vector3d a(axis.body.x, axis.body.y, axis.body.z);
  const std::vector<double>& times = trajectory.times();
  const std::size_t n = std::clamp<std::size_t>(times.size(), 2, kMaxPoints);
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = duration * static_cast<double>(i) / (n - 1);

  plot::Figure f;
  f.width_pt = kWidthPt;
  f.height_pt = kAxesPt + kStripPt * static_cast<double>(strips.size());
  f.rows = static_cast<int>(strips.size());
  f.font_pt = kFontPt;
  f.axis_width_pt = 1.0;  // one crisp pixel at 720 px
  f.foreground = plot_color(style.hud_text, 1.0);
  for (std::size_t k = 0; k < strips.size(); ++k) {
    plot::Panel p;
    p.x.min = 0;
    p.x.max = duration;
    p.x.tick_labels = k + 1 == strips.size();
    if (k + 1 == strips.size()) p.x.label = "t (s)";
    p.y.label = label_of(strips[k]);
    p.y.log = strips[k] == options::PlotQuantity::EnergyError;
    p.legend.place = plot::LegendPlace::None;
    plot::Curve c;
    c.x = t;
    c.y.resize(n);
    std::size_t j = 0;  // first trajectory sample not yet in a bin
    for (std::size_t i = 0; i < n; ++i) {
      const physics::State s = trajectory.at(t[i]);
      switch (strips[k]) {
        case options::PlotQuantity::Theta:
          c.y[i] = physics::nutation_angle(model, s, a) * 180 / std::numbers::pi;
          break;
        case options::PlotQuantity::PhiDot:
          c.y[i] = physics::azimuth_rate(model, s, a) * kRevPerRad;
          break;
        case options::PlotQuantity::PsiDot:
          c.y[i] = physics::spin_rate(model, s, a) * kRevPerRad;
          break;
        case options::PlotQuantity::EnergyError: {
          // The largest error of the integrator's states in this point's bin: the envelope,
          // so a spike between two points is not lost.
          const double end = i + 1 < n ? 0.5 * (t[i] + t[i + 1]) : duration;
          double worst = kNaN;
          for (; j < times.size() && times[j] <= end; ++j)
            worst = std::isnan(worst) ? energy_error[j] : std::max(worst, energy_error[j]);
          c.y[i] = worst > 0 ? worst : kNaN;  // the log axis shows values > 0 only
          break;
        }
      }
    }
    set_limits(p.y, c.y);
    c.style.width_pt = 1.4;
    c.style.color = plot::palette(static_cast<std::size_t>(strips[k]));  // one colour each
    p.curves.push_back(std::move(c));
    f.panels.push_back(std::move(p));
  }
  f.background = plot_color(style.hud_box, style.hud_box.a);
  const InsetSize size = inset_size(strips.size(), image_width, image_height);
  chart_ = std::make_unique<plot::RevealChart>(f, size.width, size.height, f.background);
  image_ = std::make_shared<Image>();
  margin_px_ = style.hud_margin_px;
}

InsetChart::~InsetChart() = default;

ImageOverlay InsetChart::overlay(double t) {
  if (image_.use_count() > 1) image_ = std::make_shared<Image>();  // a frame still holds it
  chart_->frame(t, *image_);
  return {image_, ScreenText::Anchor::BottomRight, {margin_px_, margin_px_}};
}

}  // namespace toptrace::viz
