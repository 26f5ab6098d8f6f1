// Layout outcomes a reader sees: nothing at the image edges, labels apart from tick labels and
// from markers, legends off the curves, crowded tick labels thinned.
#include "plot/layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "plot/figure_draw.hpp"
#include "plot/mapping.hpp"
#include "plot/output.hpp"
#include "plot/placement.hpp"
#include "plot/validate.hpp"
#include "plot_test_util.hpp"
#include "sample_figures.hpp"
#include "util/error.hpp"

namespace toptrace::plot {
namespace {

// The outermost pixel ring is background: no text or line reaches the edge (is clipped).
bool clear_border(const Image& image) {
  for (int x = 0; x < image.width; ++x)
    if (!testing::is_white(image, x, 0) || !testing::is_white(image, x, image.height - 1))
      return false;
  for (int y = 0; y < image.height; ++y)
    if (!testing::is_white(image, 0, y) || !testing::is_white(image, image.width - 1, y))
      return false;
  return true;
}

TEST(Layout, NothingTouchesTheImageEdges) {
  for (const Figure& f : {samples::effective_potential(), samples::frequency(),
                          samples::frequency_cases(), samples::strip_chart()}) {
    const Image image = testing::decode_png(render_bytes(f, Format::Png, {.dpi = 150}));
    EXPECT_TRUE(clear_border(image)) << f.width_pt << " × " << f.height_pt;
  }
}

TEST(Layout, YLabelIsSeparatedFromTheTickLabelsByBlankColumns) {
  const Figure f = samples::effective_potential();
  const Image image = render_rgba(f, 510, 360);  // 2 px per point
  const PanelMapping m = pixel_mappings(f, 510, 360).at(0);
  // Columns left of the frame (and its outward-free ticks) that hold any ink, from the left.
  std::vector<bool> ink;
  for (int x = 0; x < static_cast<int>(m.left_px) - 1; ++x) {
    bool any = false;
    for (int y = static_cast<int>(m.top_px); y < static_cast<int>(m.bottom_px) && !any; ++y)
      any = !testing::is_white(image, x, y);
    ink.push_back(any);
  }
  // The first run of ink is the rotated label; then blank columns; then the tick labels (and
  // the frame). Ink: "........####....###.###..." from the left.
  std::size_t x = 0;
  while (x < ink.size() && !ink[x]) ++x;
  ASSERT_GT(x, 0u) << "the label touches the image edge";
  const std::size_t label_start = x;
  while (x < ink.size() && ink[x]) ++x;
  const std::size_t label_end = x;
  while (x < ink.size() && !ink[x]) ++x;
  EXPECT_GT(label_end - label_start, 10u) << "the label's height";
  EXPECT_GE(x - label_end, 3u) << "blank columns between the label and the tick labels";
  EXPECT_LT(x, ink.size()) << "tick labels right of the gap";
}

Layout layout_of(const Figure& f) {
  return layout_figure(f);
}

TEST(Layout, MarkerLabelsSitBesideTheirMarkersInsideThePlot) {
  const Figure f = samples::frequency();
  const Layout layout = layout_of(f);
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    const PanelLayout& pl = layout.panels[i];
    const Rect marker = marker_box(f.panels[i].markers.at(0), pl.map, false, false);
    int labels = 0;
    for (const PlacedText& t : pl.texts) {
      EXPECT_FALSE(t.box.overlaps(marker)) << "panel " << i << ": " << t.text;
      EXPECT_TRUE(t.box.inside(pl.map.plot)) << "panel " << i << ": " << t.text;
      if (t.text.find("crit") != std::string::npos || t.text.find("α") != std::string::npos)
        ++labels;
    }
    EXPECT_EQ(labels, 2) << "the γ_crit line label and the marker label";
  }
}

TEST(Layout, BestLegendCoversNoCurve) {
  Figure f;
  f.width_pt = 300, f.height_pt = 200;
  Panel p;
  // A rising line through the top right and a falling one through the bottom right corner.
  p.curves.push_back({{0, 1}, {0, 1}, {}, "rising"});
  p.curves.push_back({{0.5, 1}, {0.5, 0}, {}, "falling"});
  f.panels.push_back(p);
  const Layout layout = layout_of(f);
  const PanelLayout& pl = layout.panels[0];
  ASSERT_TRUE(pl.legend.shown);
  EXPECT_TRUE(pl.legend.rect.inside(pl.map.plot));
  EXPECT_EQ(coverage_cost(pl.legend.rect, data_obstacles(f.panels[0], pl.map, 1.0)), 0.0);
  EXPECT_LT(pl.legend.rect.x1, 0.5 * (pl.map.plot.x0 + pl.map.plot.x1)) << "left half";
  EXPECT_GT(pl.legend.rect.width(), 20.0);
}

TEST(Layout, OutsideLegendNarrowsThePlotAndStaysOnThePage) {
  Figure f = samples::effective_potential();
  f.panels[0].legend.place = LegendPlace::OutsideRight;
  const Layout layout = layout_of(f);
  const PanelLayout& pl = layout.panels[0];
  EXPECT_GT(pl.legend.rect.x0, pl.map.plot.x1);
  EXPECT_LE(pl.legend.rect.x1, layout.width_pt);
  EXPECT_LT(pl.map.plot.width(),
            layout_of(samples::effective_potential()).panels[0].map.plot.width());
}

TEST(Layout, CrowdedTickLabelsAreThinned) {
  Figure f;
  f.width_pt = 90, f.height_pt = 60;  // a small panel
  Panel p;
  p.x.min = 0, p.x.max = 1000, p.x.tick_step = 50;  // 21 labels would overlap
  p.y.min = 0, p.y.max = 1;
  f.panels.push_back(p);
  const Layout layout = layout_of(f);  // kept: x refers into it
  const AxisLayout& x = layout.panels[0].x;
  ASSERT_GE(x.ticks.size(), 2u);
  EXPECT_LE(x.ticks.size(), 6u);
  EXPECT_GT(x.step, 50.0);
}

TEST(Layout, PanelsOfAColumnShareTheirLeftEdge) {
  const Layout layout = layout_of(samples::frequency_cases());
  // Column 0: panels 0, 2, 4; their y tick labels differ in width ("40" vs "400").
  EXPECT_DOUBLE_EQ(layout.panels[0].map.plot.x0, layout.panels[2].map.plot.x0);
  EXPECT_DOUBLE_EQ(layout.panels[0].map.plot.x0, layout.panels[4].map.plot.x0);
  EXPECT_DOUBLE_EQ(layout.panels[0].map.plot.y0, layout.panels[1].map.plot.y0);
}

}  // namespace
}  // namespace toptrace::plot

namespace toptrace::plot {
namespace {

// Titles never overlap the panel's tag, each other or leave their cells: too wide ones are
// shrunk. Checked from the widest figure down to the smallest one the layout accepts.
TEST(Layout, TitlesNeverOverlapTagsOrEachOtherAtAnySize) {
  Figure f;
  f.rows = 2;
  f.cols = 2;
  f.height_pt = 300;
  for (int i = 0; i < 4; ++i) {
    Panel p;
    p.x.min = 0, p.x.max = 1, p.y.min = 0, p.y.max = 1;
    p.title = i == 3 ? "short" : "a title far too long for a narrow panel of a two-column figure";
    p.tag = std::string("(") + static_cast<char>('a' + i) + ")";
    p.curves.push_back({.x = {0.0, 1.0}, .y = {0.0, 1.0}, .style = {}, .legend = ""});
    f.panels.push_back(p);
  }
  int smallest = 0;
  for (int width = 720; width >= 36; width -= 12) {
    f.width_pt = width;
    Layout layout;
    try {
      layout = layout_figure(f);
    } catch (const InputError&) {
      break;  // too small for its labels: refused, not drawn
    }
    smallest = width;
    for (std::size_t i = 0; i < layout.panels.size(); ++i) {
      const PanelLayout& pl = layout.panels[i];
      SCOPED_TRACE("width " + std::to_string(width) + " pt, panel " + std::to_string(i));
      EXPECT_FALSE(pl.title_box.overlaps(pl.tag_box));
      EXPECT_TRUE(pl.title_box.inside(pl.cell));
      EXPECT_GT(pl.title_box.width(), 0.0);
      for (std::size_t j = i + 1; j < layout.panels.size(); ++j) {
        EXPECT_FALSE(pl.title_box.overlaps(layout.panels[j].title_box)) << j;
        EXPECT_FALSE(pl.title_box.overlaps(layout.panels[j].tag_box)) << j;
      }
    }
    if (width == 720) {
      EXPECT_DOUBLE_EQ(layout.panels[3].title_scale, 1.0);  // "short" fits
    }
  }
  EXPECT_GT(smallest, 0);
  EXPECT_LT(smallest, 400) << "the layout should accept a narrow figure";
}

// A log axis refuses data ≤ 0 with a message saying so (a NaN breaks the curve and passes).
TEST(Validate, LogAxesRefuseNonPositiveDataWithAMessageSayingSo) {
  Figure f;
  Panel p;
  p.y.log = true;
  p.curves.push_back(
      {.x = {0.0, 1.0, 2.0}, .y = {std::nan(""), 1e-9, 2e-9}, .style = {}, .legend = ""});
  f.panels.push_back(p);
  EXPECT_NO_THROW(validate_figure(f));
  f.panels[0].curves[0].y[2] = 0.0;
  try {
    validate_figure(f);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "figure.panels[0].curves[0].y[2]: 0 on a log axis, which shows values > 0 only "
                 "(leave it out, or NaN to break the curve there)");
  }
  f.panels[0].curves[0].y[2] = 3e-9;
  f.panels[0].markers.push_back({.x = 1.0, .y = -1.0});
  EXPECT_THROW(validate_figure(f), InputError);
}

// PLplot's tick placement read back on degenerate data ends with a few ticks, each finite,
// strictly increasing, inside the range, labelled with a finite number (it used to loop for
// ever on a quantity constant to a few ulps, 16.8 GB after 10 minutes).
struct DegenerateData {
  const char* name;
  std::vector<double> y;
  double tick_step = 0;
};

class DegenerateTicks : public ::testing::TestWithParam<DegenerateData> {};

TEST_P(DegenerateTicks, EndWithFewFiniteIncreasingTicksInsideTheRange) {
  Figure f;
  f.width_pt = 300;
  f.height_pt = 220;
  Panel p;
  Curve c;
  for (std::size_t i = 0; i < GetParam().y.size(); ++i) {
    c.x.push_back(static_cast<double>(i));
    c.y.push_back(GetParam().y[i]);
  }
  p.curves.push_back(c);
  p.y.tick_step = GetParam().tick_step;
  f.panels.push_back(p);
  const Layout layout = layout_figure(f);
  const AxisLayout& y = layout.panels.at(0).y;
  ASSERT_TRUE(std::isfinite(y.range.min) && std::isfinite(y.range.max));
  ASSERT_LT(y.range.min, y.range.max);
  ASSERT_GE(y.ticks.size(), 2u);
  EXPECT_LE(y.ticks.size(), static_cast<std::size_t>(kMaxTicks));
  for (std::size_t i = 0; i < y.ticks.size(); ++i) {
    EXPECT_TRUE(std::isfinite(y.ticks[i]));
    if (i > 0) {
      EXPECT_GT(y.ticks[i], y.ticks[i - 1]);
    }
    // plwind makes the window 1e-5 of its span larger on each side, so that a tick at an end
    // is drawn: such a tick is inside.
    EXPECT_GE(y.ticks[i], y.range.min - 1.01e-5 * y.range.span());
    EXPECT_LE(y.ticks[i], y.range.max + 1.01e-5 * y.range.span());
  }
  for (const std::string& label : y.labels) {
    EXPECT_EQ(label.find("inf"), std::string::npos) << label;
    EXPECT_EQ(label.find("nan"), std::string::npos) << label;
  }
}

std::vector<double> four_ulp_from(double v) {
  std::vector<double> out{v};
  for (int i = 0; i < 4; ++i) out.push_back(std::nextafter(out.back(), HUGE_VAL));
  return out;
}

INSTANTIATE_TEST_SUITE_P(
    Data, DegenerateTicks,
    ::testing::Values(DegenerateData{"Constant", {2.5, 2.5, 2.5}},
                      DegenerateData{"FourUlpOfOne", four_ulp_from(1.0)},
                      DegenerateData{"FourUlpOf1e300", four_ulp_from(1e300)},
                      DegenerateData{"FourUlpOfDenormMin", four_ulp_from(5e-324)},
                      DegenerateData{"NegativeFourUlp", four_ulp_from(-3.0)},
                      DegenerateData{"HugeBothSigns", {-1e308, 1e308}},
                      DegenerateData{"DblMax", {1.7976931348623157e308, 1.7976931348623157e308}},
                      DegenerateData{"TinyStepWideRange", {0.0, 1e300}, 1e-300},
                      DegenerateData{"TinyStepUnitRange", {0.0, 1.0}, 1e-12}),
    [](const ::testing::TestParamInfo<DegenerateData>& info) { return info.param.name; });

}  // namespace
}  // namespace toptrace::plot
