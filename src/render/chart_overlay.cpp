#include "render/chart_overlay.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "plot/reveal.hpp"
#include "render/text_panel.hpp"

namespace toptrace::render {
namespace {

plot::Color plot_color(const Color& c) {
  return {c.r, c.g, c.b, c.a};
}

// Straight-alpha "over" of `src` onto `dst`, 8-bit; an opaque destination stays opaque.
void over(std::uint8_t* dst, const std::uint8_t* src) {
  const std::uint32_t a = src[3];
  if (a == 0) return;
  if (a == 255 || dst[3] == 0) {
    std::copy(src, src + 4, dst);
    return;
  }
  if (dst[3] == 255) {
    for (int i = 0; i < 3; ++i)
      dst[i] = static_cast<std::uint8_t>((src[i] * a + dst[i] * (255 - a) + 127) / 255);
    return;
  }
  const std::uint32_t da = dst[3] * (255 - a);  // × 255
  const std::uint32_t out = a * 255 + da;       // × 255
  for (int i = 0; i < 3; ++i)
    dst[i] = static_cast<std::uint8_t>((src[i] * a * 255 + dst[i] * da + out / 2) / out);
  dst[3] = static_cast<std::uint8_t>((out + 127) / 255);
}

// `src` laid over `image` at the corner place of `chart`, clipped to the image.
void composite(Image& image, const Image& src, const viz::StripChart& chart) {
  const glm::ivec2 at = panel_origin(chart.anchor, chart.position_px, src.width, src.height,
                                     image.width, image.height);
  for (int y = std::max(0, -at.y); y < src.height && at.y + y < image.height; ++y)
    for (int x = std::max(0, -at.x); x < src.width && at.x + x < image.width; ++x)
      over(image.pixel(at.x + x, at.y + y), src.pixel(x, y));
}

}  // namespace

plot::Figure chart_figure(const viz::StripChartData& chart) {
  plot::Figure f;
  f.width_pt = chart.width_pt;
  f.height_pt = chart.height_pt;
  f.rows = static_cast<int>(chart.strips.size());
  f.font_pt = chart.font_pt;
  f.axis_width_pt = chart.axis_width_pt;
  f.foreground = plot_color(chart.foreground);
  f.background = plot_color(chart.background);
  for (std::size_t k = 0; k < chart.strips.size(); ++k) {
    const viz::ChartStrip& strip = chart.strips[k];
    const bool bottom = k + 1 == chart.strips.size();
    plot::Panel p;
    p.x.min = 0;
    p.x.max = chart.duration;
    p.x.tick_labels = bottom;  // the strips share the time axis: numbers under the last only
    if (bottom) p.x.label = chart.time_label;
    p.y.label = strip.label;
    p.y.log = strip.log;
    p.y.min = strip.y_min;
    p.y.max = strip.y_max;
    p.legend.place = plot::LegendPlace::None;
    plot::Curve c;
    c.x = chart.times;
    c.y = strip.y;
    if (strip.log)  // a log axis refuses values ≤ 0: zeros (energy error at t = 0) are gaps
      for (double& y : c.y)
        if (!(y > 0)) y = std::numeric_limits<double>::quiet_NaN();
    c.style.width_pt = chart.line_width_pt;
    c.style.color = plot_color(strip.color);
    p.curves.push_back(std::move(c));
    f.panels.push_back(std::move(p));
  }
  return f;
}

ChartOverlay::ChartOverlay() = default;
ChartOverlay::~ChartOverlay() = default;
ChartOverlay::ChartOverlay(ChartOverlay&&) noexcept = default;
ChartOverlay& ChartOverlay::operator=(ChartOverlay&&) noexcept = default;

void ChartOverlay::draw(Image& image, const viz::FrameScene& scene) {
  drawn_.resize(scene.charts.size());
  for (std::size_t i = 0; i < scene.charts.size(); ++i) {
    const viz::StripChart& chart = scene.charts[i];
    if (!chart.data || chart.data->width_px <= 0 || chart.data->height_px <= 0) continue;
    Drawn& d = drawn_[i];
    if (d.data != chart.data) {
      const viz::StripChartData& data = *chart.data;
      const plot::Figure figure = chart_figure(data);
      d.chart = std::make_unique<plot::RevealChart>(
          figure, data.width_px, data.height_px, figure.background,
          plot::Cursor{plot_color(data.cursor), data.cursor_width_px});
      d.data = chart.data;
    }
    d.chart->frame(chart.cursor_s, revealed_);
    composite(image, revealed_, chart);
  }
}

}  // namespace toptrace::render
