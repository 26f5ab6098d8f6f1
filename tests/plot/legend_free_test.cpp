// LegendPlace::Free on generated worst cases: the legend never meets a curve (every segment
// between samples, not only the samples), a marker or a reference line; with no free place
// inside it goes outside, beside the plot (below it on a wide figure). Checked on the geometry
// drawn_panels reports, in pixels of the PNG.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plot/output.hpp"
#include "segment_box.hpp"

namespace toptrace::plot {
namespace {

using toptrace::testing::segment_meets_box;

// The number of curve segments of panel 0 that pass under its legend (linear axes).
int segments_under_legend(const Figure& f) {
  const DrawnPanel d = drawn_panels(f).at(0);
  if (!d.legend_shown) return 0;
  const auto px = [&](double x) {
    return d.left_px + (x - d.x_min) / (d.x_max - d.x_min) * (d.right_px - d.left_px);
  };
  const auto py = [&](double y) {
    return d.bottom_px - (y - d.y_min) / (d.y_max - d.y_min) * (d.bottom_px - d.top_px);
  };
  int under = 0;
  for (const Curve& c : f.panels[0].curves)
    for (std::size_t i = 0; i + 1 < c.x.size(); ++i) {
      double ax = px(c.x[i]), ay = py(c.y[i]), bx = px(c.x[i + 1]), by = py(c.y[i + 1]);
      // Only what is drawn: the part inside the plot area.
      double t0 = 0, t1 = 1;
      const double dx = bx - ax, dy = by - ay;
      const double p[4] = {-dx, dx, -dy, dy};
      const double q[4] = {ax - d.left_px, d.right_px - ax, ay - d.top_px, d.bottom_px - ay};
      bool inside = true;
      for (int k = 0; k < 4 && inside; ++k) {
        if (p[k] == 0) {
          inside = q[k] >= 0;
          continue;
        }
        const double t = q[k] / p[k];
        if (p[k] < 0)
          t0 = std::max(t0, t);
        else
          t1 = std::min(t1, t);
      }
      if (!inside || t0 > t1) continue;
      const double cx = ax + t0 * dx, cy = ay + t0 * dy;
      bx = ax + t1 * dx, by = ay + t1 * dy;
      under += segment_meets_box(d.legend_left_px, d.legend_top_px, d.legend_right_px,
                                 d.legend_bottom_px, cx, cy, bx, by);
    }
  return under;
}

// `n` sine curves shifted across the whole panel: no corner or edge is free.
Figure many_curves(int n, double width_pt, double height_pt) {
  Panel p;
  for (int k = 0; k < n; ++k) {
    Curve c;
    for (int i = 0; i <= 200; ++i) {
      const double x = i / 200.0;
      c.x.push_back(x);
      c.y.push_back(std::sin(2 * M_PI * (3 * x + k / static_cast<double>(n))));
    }
    c.legend = "curve " + std::to_string(k + 1);
    p.curves.push_back(std::move(c));
  }
  p.legend.place = LegendPlace::Free;
  return Figure{.width_pt = width_pt, .height_pt = height_pt, .panels = {std::move(p)}};
}

TEST(FreeLegend, ManyCurvesFillingThePlotPutItBesideIt) {
  const Figure f = many_curves(12, 430, 280);
  const DrawnPanel d = drawn_panels(f).at(0);
  ASSERT_TRUE(d.legend_shown);
  EXPECT_GE(d.legend_left_px, d.right_px);             // beside the plot, right of its frame
  EXPECT_LE(d.legend_right_px, 430 * 300 / 72.0 + 1);  // inside the page
  EXPECT_EQ(segments_under_legend(f), 0);
  // The plot narrowed to make room: narrower than the same figure with its legend inside.
  Figure inside = f;
  inside.panels[0].legend.place = LegendPlace::TopRight;
  EXPECT_LT(d.right_px, drawn_panels(inside).at(0).right_px);
  EXPECT_GT(segments_under_legend(inside), 0);  // a corner is not free: the test can fail
}

TEST(FreeLegend, OnAWideFigureItGoesBelow) {
  const Figure f = many_curves(12, 600, 200);
  const DrawnPanel d = drawn_panels(f).at(0);
  ASSERT_TRUE(d.legend_shown);
  EXPECT_GE(d.legend_top_px, d.bottom_px);  // under the plot (and its tick labels)
  EXPECT_LE(d.legend_bottom_px, 200 * 300 / 72.0 + 1);
  EXPECT_EQ(segments_under_legend(f), 0);
}

// Curves filling the plot but for its lower right: the legend goes there, inside.
TEST(FreeLegend, TakesTheOneFreeCornerInside) {
  Panel p;
  for (int k = 0; k < 14; ++k) {
    Curve c;
    for (int i = 0; i <= 100; ++i) {
      c.x.push_back(i / 100.0);
      c.y.push_back(i / 100.0 + k * 0.1);  // parallel lines from the diagonal up
    }
    if (k < 3) c.legend = "line " + std::to_string(k);
    p.curves.push_back(std::move(c));
  }
  p.y.min = 0.0;
  p.y.max = 1.0;
  p.legend.place = LegendPlace::Free;
  const Figure f{.width_pt = 430, .height_pt = 280, .panels = {p}};
  const DrawnPanel d = drawn_panels(f).at(0);
  ASSERT_TRUE(d.legend_shown);
  EXPECT_GT(d.legend_left_px, 0.5 * (d.left_px + d.right_px));  // right half
  EXPECT_GT(d.legend_top_px, 0.5 * (d.top_px + d.bottom_px));   // lower half
  EXPECT_LT(d.legend_right_px, d.right_px);                     // inside
  EXPECT_EQ(segments_under_legend(f), 0);
}

// Samples far apart: a curve of two samples outside the plot whose one segment crosses the
// top of the panel. No sample lies in the upper corners, the segment does: the legend goes
// lower.
TEST(FreeLegend, ASegmentBetweenSamplesCountsNotOnlyTheSamples) {
  Panel p;
  p.curves.push_back({.x = {-1.0, 2.0}, .y = {0.93, 0.93}, .style = {}, .legend = "a"});
  p.curves.push_back({.x = {0.0, 1.0}, .y = {0.5, 0.5}, .style = {}, .legend = "b"});
  p.x.min = 0.0, p.x.max = 1.0, p.y.min = 0.0, p.y.max = 1.0;
  p.legend.place = LegendPlace::Free;
  const Figure f{.width_pt = 300, .height_pt = 220, .panels = {p}};
  const DrawnPanel d = drawn_panels(f).at(0);
  ASSERT_TRUE(d.legend_shown);
  EXPECT_GT(d.legend_top_px, 0.5 * (d.top_px + d.bottom_px));
  EXPECT_EQ(segments_under_legend(f), 0);
}

// A marker is data too: a free corner holds none.
TEST(FreeLegend, AvoidsMarkers) {
  Panel p;
  p.curves.push_back({.x = {0.0, 1.0}, .y = {0.5, 0.5}, .style = {}, .legend = "level"});
  p.markers.push_back({.x = 0.97, .y = 0.97, .legend = "top right"});
  p.x.min = 0.0, p.x.max = 1.0, p.y.min = 0.0, p.y.max = 1.0;
  p.legend.place = LegendPlace::Free;
  const DrawnPanel d = drawn_panels(Figure{.panels = {p}}).at(0);
  ASSERT_TRUE(d.legend_shown);
  EXPECT_LT(d.legend_right_px, 0.5 * (d.left_px + d.right_px));  // upper left, not upper right
}

}  // namespace
}  // namespace toptrace::plot
