// Pixels where the data → pixel mapping says, and nowhere else.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "plot/mapping.hpp"
#include "plot/output.hpp"
#include "plot_test_util.hpp"

namespace toptrace::plot {
namespace {

using testing::is_dark;
using testing::is_white;

// One panel over [0, 1] × [0, 1] with no labels, at one pixel per point.
Figure unit_square() {
  Figure f;
  f.width_pt = 400;
  f.height_pt = 300;
  Panel p;
  p.x.min = 0, p.x.max = 1;
  p.y.min = 0, p.y.max = 1;
  f.panels.push_back(p);
  return f;
}

TEST(RenderPixels, CurveYEqualsXIsDarkOnTheDiagonalAndNowhereElse) {
  Figure f = unit_square();
  f.panels[0].curves.push_back({{0.0, 1.0}, {0.0, 1.0}, {kBlack, 1.5, Dash::Solid}, ""});
  const Image image = render_rgba(f, 400, 300);
  const PanelMapping m = pixel_mappings(f, 400, 300).at(0);
  ASSERT_EQ(image.width, 400);
  ASSERT_GT(m.right_px - m.left_px, 200);

  for (int k = 1; k < 20; ++k) {
    const double v = k / 20.0;
    EXPECT_TRUE(is_dark(image, m.column(v), m.row(v))) << "on the line at " << v;
  }
  // Inside the frame, away from the inward ticks (3.5 pt) and the line, all white.
  const double slope = (m.top_px - m.bottom_px) / (m.right_px - m.left_px);
  int stray = 0, checked = 0;
  for (int y = static_cast<int>(m.top_px) + 6; y < static_cast<int>(m.bottom_px) - 6; ++y)
    for (int x = static_cast<int>(m.left_px) + 6; x < static_cast<int>(m.right_px) - 6; ++x) {
      const double line_y = m.bottom_px + slope * (x + 0.5 - m.left_px);
      // Distance of the pixel centre from the line, in pixels.
      const double d = std::fabs(y + 0.5 - line_y) / std::sqrt(1 + slope * slope);
      if (d < 3.0) continue;
      ++checked;
      if (!is_white(image, x, y)) ++stray;
    }
  EXPECT_GT(checked, 50000);
  EXPECT_EQ(stray, 0);
}

TEST(RenderPixels, NanBreaksTheCurve) {
  Figure f = unit_square();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  f.panels[0].curves.push_back(
      {{0.0, 0.4, nan, 0.6, 1.0}, {0.5, 0.5, nan, 0.5, 0.5}, {kBlack, 1.5, Dash::Solid}, ""});
  const Image image = render_rgba(f, 400, 300);
  const PanelMapping m = pixel_mappings(f, 400, 300).at(0);
  const int row = m.row(0.5);
  EXPECT_TRUE(is_dark(image, m.column(0.2), row));
  EXPECT_TRUE(is_dark(image, m.column(0.8), row));
  for (double x = 0.42; x < 0.58; x += 0.01) EXPECT_TRUE(is_white(image, m.column(x), row)) << x;
}

TEST(RenderPixels, LogAxisPutsDecadesAtTheirRows) {
  Figure f = unit_square();
  Panel& p = f.panels[0];
  p.y.log = true;
  p.y.min = 1e-8, p.y.max = 1e-1;
  for (double v : {1e-6, 1e-3})
    p.lines.push_back(
        {RefLine::Orientation::Horizontal, v, {kBlack, 1.0, Dash::Solid}, "", 1.0, ""});
  const Image image = render_rgba(f, 400, 300);
  const PanelMapping m = pixel_mappings(f, 400, 300).at(0);
  // Where the decades must be, from the plot frame alone: 7 decades over its height.
  auto expected_row = [&](double exponent) {
    return m.bottom_px - (exponent + 8.0) / 7.0 * (m.bottom_px - m.top_px);
  };
  EXPECT_NEAR(m.y_to_px(1e-6), expected_row(-6), 1e-9);
  const int x = static_cast<int>(0.5 * (m.left_px + m.right_px));
  for (double e : {-6.0, -3.0}) {
    const int row = static_cast<int>(std::floor(expected_row(e)));
    EXPECT_TRUE(is_dark(image, x, row)) << "10^" << e;
    EXPECT_TRUE(is_white(image, x, row - 3)) << "10^" << e;
    EXPECT_TRUE(is_white(image, x, row + 3)) << "10^" << e;
  }
  // 10^-4.5 lies between the lines: white.
  EXPECT_TRUE(is_white(image, x, static_cast<int>(expected_row(-4.5))));
}

TEST(RenderPixels, MarkerIsCentredOnItsPoint) {
  Figure f = unit_square();
  f.panels[0].markers.push_back({.x = 0.3,
                                 .y = 0.7,
                                 .shape = MarkerShape::Square,
                                 .filled = true,
                                 .color = kBlack,
                                 .size_pt = 10});
  const Image image = render_rgba(f, 400, 300);
  const PanelMapping m = pixel_mappings(f, 400, 300).at(0);
  const double cx = m.x_to_px(0.3), cy = m.y_to_px(0.7);
  // The square is 0.9 × 10 pt wide: dark within 3.5 px of the centre, white 6 px away.
  for (int dx = -3; dx <= 3; ++dx)
    for (int dy = -3; dy <= 3; ++dy)
      EXPECT_TRUE(is_dark(image, static_cast<int>(cx) + dx, static_cast<int>(cy) + dy));
  for (int d : {-7, 7}) {
    EXPECT_TRUE(is_white(image, static_cast<int>(cx) + d, static_cast<int>(cy)));
    EXPECT_TRUE(is_white(image, static_cast<int>(cx), static_cast<int>(cy) + d));
  }
}

TEST(RenderPixels, RenderRgbaKeepsAspectAndFillsTheImage) {
  const Figure f = unit_square();
  // 800 px wide for a 400 pt figure: 2 px per point; the layout takes the height 150 pt.
  const Image image = render_rgba(f, 800, 300);
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 300);
  const PanelMapping m = pixel_mappings(f, 800, 300).at(0);
  EXPECT_GT(m.right_px, 700);
  EXPECT_LT(m.bottom_px, 300);
  // The frame line (0.6 pt = 1.2 px) is dark at mid-height on the left edge.
  EXPECT_TRUE(is_dark(image, static_cast<int>(m.left_px),
                      static_cast<int>(0.5 * (m.top_px + m.bottom_px))));
}

TEST(RenderPixels, TransparentBackgroundLeavesTheMarginTransparent) {
  const Image image = render_rgba(unit_square(), 400, 300, kTransparent);
  EXPECT_EQ(image.pixel(1, 1)[3], 0);
  EXPECT_EQ(image.pixel(399, 299)[3], 0);
  const PanelMapping m = pixel_mappings(unit_square(), 400, 300).at(0);
  // Inside the plot area too (the frame's fill is the background).
  EXPECT_EQ(image.pixel(static_cast<int>(m.left_px) + 50, static_cast<int>(m.top_px) + 50)[3], 0);
}

}  // namespace
}  // namespace toptrace::plot

namespace toptrace::plot {
namespace {

TEST(RenderPixels, NoteIsWrittenAtItsDataPoint) {
  Figure f;
  f.width_pt = 400, f.height_pt = 300;
  Panel p;
  p.x.min = 0, p.x.max = 1, p.y.min = 0, p.y.max = 1;
  Note n;
  n.x = 0.25, n.y = 0.6;
  n.text = "HH";  // flat top and bottom, no side bearing to speak of
  n.size_scale = 2.0;
  p.notes.push_back(n);
  f.panels.push_back(p);
  const Image image = render_rgba(f, 400, 300);
  const PanelMapping m = pixel_mappings(f, 400, 300).at(0);
  // The ink's bounding box inside the plot area.
  int x0 = 400, x1 = -1, y0 = 300, y1 = -1;
  for (int y = static_cast<int>(m.top_px) + 8; y < static_cast<int>(m.bottom_px) - 8; ++y)
    for (int x = static_cast<int>(m.left_px) + 8; x < static_cast<int>(m.right_px) - 8; ++x)
      if (testing::is_dark(image, x, y))
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  ASSERT_GE(x1, x0) << "no ink";
  // Left-aligned at x (within the glyph's side bearing), vertically centred on y; 18 pt type
  // has capitals about 13 px high.
  EXPECT_NEAR(x0, m.x_to_px(0.25), 3.0);
  EXPECT_NEAR(0.5 * (y0 + y1 + 1), m.y_to_px(0.6), 2.0);
  EXPECT_NEAR(y1 + 1 - y0, 0.73 * 18, 2.0);
}

}  // namespace
}  // namespace toptrace::plot
