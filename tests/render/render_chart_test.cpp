// A strip chart (viz::StripChart: an animation's inset) drawn by the renderer from its data: in
// the corner its anchor names at its margin, the curves up to the cursor only, the cursor on the
// column of its time (the plot layer's own mapping of the figure the data describes), with
// labels off too, and a cached draw never shown for other data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "pixel_checks.hpp"
#include "plot/mapping.hpp"
#include "render/chart_overlay.hpp"
#include "render/renderer.hpp"

namespace toptrace::render {
namespace {

constexpr int kW = 640, kH = 360, kMargin = 12, kChartW = 300, kChartH = 150;

std::shared_ptr<viz::StripChartData> sine_chart(const Color& curve = rgb(0x0072B2)) {
  auto d = std::make_shared<viz::StripChartData>();
  for (int i = 0; i < 400; ++i) d->times.push_back(2.0 * i / 399);
  d->duration = 2.0;
  d->time_label = "t (s)";
  viz::ChartStrip wave{"y", {}, -1.2, 1.2, false, curve};
  viz::ChartStrip error{"|ΔE|/E", {}, 1e-12, 1e-6, true, rgb(0xCC79A7)};
  for (double t : d->times) {
    wave.y.push_back(std::sin(2 * std::numbers::pi * t));
    error.y.push_back(1e-9 * (1 + t));
  }
  d->strips = {wave, error};
  d->width_px = kChartW;
  d->height_px = kChartH;
  d->width_pt = kChartW;  // one pixel a point
  d->height_pt = kChartH;
  d->font_pt = 10.5;
  d->axis_width_pt = 1;
  d->line_width_pt = 1.4;
  d->foreground = rgb(0x111111);
  d->background = rgb(0xf7f7f7, 0.82f);
  return d;
}

viz::FrameScene with_chart(std::shared_ptr<const viz::StripChartData> data, double t) {
  viz::FrameScene f;
  f.background = rgb(0xffffff);
  f.charts.push_back(
      {std::move(data), t, viz::ScreenText::Anchor::BottomRight, glm::dvec2(kMargin, kMargin)});
  return f;
}

options::RenderOptions chart_options(bool labels = true) {
  return testing::sized_options(kW, kH, labels);
}

bool same(const Image& a, const Image& b, int x, int y) {
  return std::equal(a.pixel(x, y), a.pixel(x, y) + 4, b.pixel(x, y));
}

constexpr int kLeft = kW - kMargin - kChartW, kTop = kH - kMargin - kChartH;  // chart origin

TEST(RenderChart, FillsItsRectangleInTheBottomRightCornerAtItsMargin) {
  Renderer renderer(chart_options());
  viz::FrameScene plain;
  plain.background = rgb(0xffffff);
  const Image without = renderer.render(plain);
  const Image with = renderer.render(with_chart(sine_chart(), 2.0));
  int x0 = kW, y0 = kH, x1 = -1, y1 = -1;
  long changed = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (!same(without, with, x, y)) {
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
        ++changed;
      }
  EXPECT_EQ(x0, kLeft);
  EXPECT_EQ(y0, kTop);
  EXPECT_EQ(x1, kW - kMargin - 1);
  EXPECT_EQ(y1, kH - kMargin - 1);
  // The panel covers every pixel of it: 0xf7 at 82 % over white is 248.4, within a level and a
  // half (Cairo's premultiplied 8 bits, then the 8-bit "over").
  EXPECT_EQ(changed, long{kChartW} * kChartH);
  EXPECT_NEAR(with.pixel(kLeft, kTop)[0], 0.82 * 0xf7 + 0.18 * 0xff, 1.5);
}

TEST(RenderChart, ShowsTheCurvesUpToTheCursorOnly) {
  const auto data = sine_chart();
  const std::vector<plot::PanelMapping> maps =
      plot::pixel_mappings(chart_figure(*data), kChartW, kChartH);
  ASSERT_EQ(maps.size(), 2u);
  Renderer renderer(chart_options());
  const Image early = renderer.render(with_chart(data, 0.5));
  const Image late = renderer.render(with_chart(data, 1.5));
  for (const plot::PanelMapping& m : maps) {
    const int cursor = kLeft + m.column(0.5), later = kLeft + m.column(1.5);
    const int top = kTop + static_cast<int>(std::ceil(m.top_px)),
              bottom = kTop + static_cast<int>(std::floor(m.bottom_px));
    int red_early = 0, red_late = 0;
    for (int y = top; y < bottom; ++y) {
      const std::uint8_t* e = early.pixel(cursor, y);
      const std::uint8_t* l = late.pixel(later, y);
      red_early += e[0] == 208 && e[1] == 0 && e[2] == 0;  // the cursor, rgb(0xD00000), opaque
      red_late += l[0] == 208 && l[1] == 0 && l[2] == 0;
    }
    EXPECT_EQ(red_early, bottom - top);
    EXPECT_EQ(red_late, bottom - top);
    // Left of the early cursor both frames show the same; between the cursors the later one has
    // drawn the curve.
    long left_differs = 0, between_differs = 0;
    for (int y = top; y < bottom; ++y) {
      for (int x = kLeft + static_cast<int>(std::ceil(m.left_px)); x < cursor; ++x)
        left_differs += !same(early, late, x, y);
      for (int x = cursor + 1; x < later; ++x) between_differs += !same(early, late, x, y);
    }
    EXPECT_EQ(left_differs, 0);
    EXPECT_GT(between_differs, 50);
  }
}

TEST(RenderChart, IsDrawnWithLabelsOffToo) {
  const auto data = sine_chart();
  Renderer labelled(chart_options(true)), bare(chart_options(false));
  EXPECT_EQ(labelled.render(with_chart(data, 1.0)).rgba, bare.render(with_chart(data, 1.0)).rgba);
}

// The renderer draws a chart's page once and reveals it per frame; other data — even at the
// same place, with equal sizes — is drawn afresh, and the first data again gives its own pixels.
TEST(RenderChart, OtherDataIsNeverShownFromTheLastDraw) {
  const auto blue = sine_chart(), green = sine_chart(rgb(0x009E73));
  Renderer renderer(chart_options());
  const Image a = renderer.render(with_chart(blue, 1.0));
  const Image b = renderer.render(with_chart(green, 1.0));
  const Image c = renderer.render(with_chart(blue, 1.0));
  const Image fresh = Renderer(chart_options()).render(with_chart(sine_chart(), 1.0));
  EXPECT_NE(a.rgba, b.rgba);
  EXPECT_EQ(a.rgba, c.rgba);
  EXPECT_EQ(a.rgba, fresh.rgba);  // equal data drawn by another renderer: the same pixels
}

}  // namespace
}  // namespace toptrace::render
