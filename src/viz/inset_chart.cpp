#include "viz/inset_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "options/names.hpp"
#include "physics/observable_registry.hpp"
#include "physics/sampling.hpp"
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

// The strip's observable at the chart's times, SI, read by the registry's ObservableReader
// (of the traced axis where the observable is one of an axis). The energy error is an error of
// the integration: it is read at the integrator's own states (`energy_error`, the reader's values
// there) and each point shows the largest of its bin, so that a spike between two points is not
// lost and the interpolation's own error in E does not hide the drift.
std::vector<double> inset_values(std::string_view name, const physics::Trajectory& trajectory,
                                 const Eigen::Vector3d& axis, const std::vector<double>& t,
                                 const std::vector<double>& energy_error, double duration) {
  std::vector<double> y(t.size());
  if (name == "energy_error") {
    const std::vector<double>& times = trajectory.times();
    std::size_t j = 0;  // first trajectory sample not yet in a bin
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double end = i + 1 < t.size() ? 0.5 * (t[i] + t[i + 1]) : duration;
      double worst = kNaN;
      for (; j < times.size() && times[j] <= end; ++j)
        worst = std::isnan(worst) ? energy_error[j] : std::max(worst, energy_error[j]);
      y[i] = worst;
    }
    return y;
  }
  physics::ObservableReader reader(trajectory.model(), trajectory.states().front(),
                                   {*physics::find_observable(name)}, axis);
  std::vector<double> row;
  for (std::size_t i = 0; i < t.size(); ++i) {
    reader.read(t[i], trajectory.at(t[i]), row);
    y[i] = row[0];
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
                       const std::vector<std::string>& strips, double duration, int image_width,
                       int image_height, const options::StyleOptions& style,
                       std::string_view rate_unit)
    : margin_px_(style.hud_margin_px) {
  const Eigen::Vector3d a(axis.body.x, axis.body.y, axis.body.z);
  const std::size_t n = std::clamp<std::size_t>(trajectory.times().size(), 2, kMaxPoints);
  auto chart = std::make_shared<StripChartData>();
  StripChartData& c = *chart;
  c.times.resize(n);
  for (std::size_t i = 0; i < n; ++i) c.times[i] = duration * static_cast<double>(i) / (n - 1);
  c.duration = duration;
  c.time_label = "t (s)";
  for (const std::string& name : strips) {
    const physics::ObservableSpec& spec = physics::observable(name);
    const physics::UnitChoice unit = physics::shown_unit(spec.kind, rate_unit);
    ChartStrip strip;
    strip.label = physics::axis_label(spec, unit);
    strip.log = spec.kind == physics::ObservableKind::Dimensionless;  // a ratio spans decades
    strip.y = inset_values(name, trajectory, a, c.times, energy_error, duration);
    for (double& v : strip.y) v *= unit.per_si;
    set_limits(strip);
    // One colour each: the palette's at the name's place in [animation].plot's list.
    strip.color = rgb(palette_rgb(options::plot_index(name).value_or(0)));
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
