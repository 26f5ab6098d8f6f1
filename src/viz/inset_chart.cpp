#include "viz/inset_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/observables.hpp"
#include "physics/sampling.hpp"
#include "util/angles.hpp"
#include "util/palette.hpp"

namespace toptrace::viz {
namespace {

constexpr double kWidthPt = 420;               // the chart at 720 px of image height
constexpr double kAxesPt = 40, kStripPt = 55;  // x axis with its labels; one strip
constexpr double kFontPt = 10.5;               // 14 px text at 720 px: legible in a video
constexpr double kAxisWidthPt = 1.0;           // one crisp pixel at 720 px
constexpr double kCurveWidthPt = 1.4;
constexpr std::size_t kMaxPoints = 1500;  // per curve: ~3 per pixel column
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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
void set_limits(ChartStrip& strip) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double x : strip.y)
    if (std::isfinite(x) && (!strip.log || x > 0)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  if (strip.log) {
    if (!(lo <= hi)) lo = hi = 1e-16;  // no error at all: an empty decade
    double a = std::floor(std::log10(lo)), b = std::ceil(std::log10(hi));
    if (b <= a) b = a + 1;
    strip.y_min = std::pow(10.0, a);
    strip.y_max = std::pow(10.0, b);
    return;
  }
  if (!(lo <= hi)) lo = hi = 0;  // undefined everywhere (φ̇ of a sleeping top)
  const double mid = 0.5 * (lo + hi), span = hi - lo;
  const double pad = span < 1e-9 * std::max(1.0, std::abs(mid))
                         ? std::max(0.05 * std::abs(mid), 0.5)
                         : 0.08 * span;
  strip.y_min = lo - pad;
  strip.y_max = hi + pad;
}

// The strip's quantity at the chart's times.
std::vector<double> values_of(options::PlotQuantity q, const physics::Trajectory& trajectory,
                              const Eigen::Vector3d& axis, const std::vector<double>& t,
                              const std::vector<double>& energy_error, double duration) {
  const physics::Model& model = trajectory.model();
  const std::vector<double>& times = trajectory.times();
  std::vector<double> y(t.size());
  std::size_t j = 0;  // first trajectory sample not yet in a bin
  for (std::size_t i = 0; i < t.size(); ++i) {
    const physics::State s = trajectory.at(t[i]);
    switch (q) {
      case options::PlotQuantity::Theta:
        y[i] = physics::nutation_angle(model, s, axis) * kDegPerRad;
        break;
      case options::PlotQuantity::PhiDot:
        y[i] = physics::azimuth_rate(model, s, axis) * kRevPerRad;
        break;
      case options::PlotQuantity::PsiDot:
        y[i] = physics::spin_rate(model, s, axis) * kRevPerRad;
        break;
      case options::PlotQuantity::EnergyError: {
        // The largest error of the integrator's states in this point's bin: the envelope, so a
        // spike between two points is not lost.
        const double end = i + 1 < t.size() ? 0.5 * (t[i] + t[i + 1]) : duration;
        double worst = kNaN;
        for (; j < times.size() && times[j] <= end; ++j)
          worst = std::isnan(worst) ? energy_error[j] : std::max(worst, energy_error[j]);
        y[i] = worst;
        break;
      }
    }
  }
  return y;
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
                       int image_width, int image_height, const options::StyleOptions& style)
    : margin_px_(style.hud_margin_px) {
  const Eigen::Vector3d a(axis.body.x, axis.body.y, axis.body.z);
  const std::size_t n = std::clamp<std::size_t>(trajectory.times().size(), 2, kMaxPoints);
  auto chart = std::make_shared<StripChartData>();
  StripChartData& c = *chart;
  c.times.resize(n);
  for (std::size_t i = 0; i < n; ++i) c.times[i] = duration * static_cast<double>(i) / (n - 1);
  c.duration = duration;
  c.time_label = "t (s)";
  for (const options::PlotQuantity q : strips) {
    ChartStrip strip;
    strip.label = label_of(q);
    strip.log = q == options::PlotQuantity::EnergyError;
    strip.y = values_of(q, trajectory, a, c.times, energy_error, duration);
    set_limits(strip);
    strip.color = rgb(palette_rgb(static_cast<std::size_t>(q)));  // one colour each
    c.strips.push_back(std::move(strip));
  }
  const InsetSize size = inset_size(strips.size(), image_width, image_height);
  c.width_px = size.width;
  c.height_px = size.height;
  c.width_pt = kWidthPt;
  c.height_pt = kAxesPt + kStripPt * static_cast<double>(strips.size());
  c.font_pt = kFontPt;
  c.axis_width_pt = kAxisWidthPt;
  c.line_width_pt = kCurveWidthPt;
  c.foreground = Color(style.hud_text.r, style.hud_text.g, style.hud_text.b, 1.0f);
  c.background = style.hud_box;
  data_ = std::move(chart);
}

StripChart InsetChart::at(double t) const {
  return {data_, t, ScreenText::Anchor::BottomRight, {margin_px_, margin_px_}};
}

}  // namespace toptrace::viz
