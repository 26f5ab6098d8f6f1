// The revealed strip chart: full image left of the cursor, base image right of it, the cursor
// on the column the mapping gives.
#include "plot/reveal.hpp"

#include <gtest/gtest.h>

#include "plot/output.hpp"
#include "plot_test_util.hpp"
#include "sample_figures.hpp"

namespace toptrace::plot {
namespace {

bool same_pixel(const Image& a, const Image& b, int x, int y) {
  return std::equal(a.pixel(x, y), a.pixel(x, y) + 4, b.pixel(x, y));
}

class RevealTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { chart_ = new RevealChart(samples::strip_chart(), 420, 200); }
  static void TearDownTestSuite() { delete chart_; }
  static RevealChart* chart_;
};
RevealChart* RevealTest::chart_ = nullptr;

TEST_F(RevealTest, FullImageIsRenderRgbaAndBaseLacksTheCurves) {
  const RevealChart& c = *chart_;
  EXPECT_EQ(c.full().rgba, render_rgba(samples::strip_chart(), 420, 200).rgba);
  ASSERT_EQ(c.panel_count(), 4u);
  // Where the θ curve is at t = 5 s, full() is coloured and base() is not.
  const PanelMapping& m = c.mapping(0);
  const double theta = 20.0 + 15.0 * std::sin(2.1 * 5) * std::sin(2.1 * 5);
  const int x = m.column(5.0), y = m.row(theta);
  EXPECT_FALSE(testing::is_white(c.full(), x, y));
  EXPECT_TRUE(testing::is_white(c.base(), x, y));
}

TEST_F(RevealTest, FrameCopiesFullLeftOfTheCursorAndBaseRightOfIt) {
  const RevealChart& c = *chart_;
  const double t = 6.0;
  const Image frame = c.frame(t);
  for (std::size_t i = 0; i < c.panel_count(); ++i) {
    const PanelMapping& m = c.mapping(i);
    const int cursor = m.column(t);
    for (int y = static_cast<int>(m.top_px) + 1; y < static_cast<int>(m.bottom_px); ++y) {
      for (int x = static_cast<int>(m.left_px); x < cursor; ++x)
        ASSERT_TRUE(same_pixel(frame, c.full(), x, y)) << i << " " << x << "," << y;
      for (int x = cursor + 1; x < static_cast<int>(m.right_px); ++x)
        ASSERT_TRUE(same_pixel(frame, c.base(), x, y)) << i << " " << x << "," << y;
      // The cursor: opaque red (#D00000) on its column.
      const std::uint8_t* p = frame.pixel(cursor, y);
      EXPECT_EQ(p[0], 0xD0);
      EXPECT_EQ(p[1], 0);
      EXPECT_EQ(p[2], 0);
    }
  }
}

TEST_F(RevealTest, BeforeTheStartNothingIsRevealedAndAfterTheEndEverything) {
  const RevealChart& c = *chart_;
  EXPECT_EQ(c.frame(-1.0).rgba, c.base().rgba);  // no data, no cursor
  EXPECT_EQ(c.frame(11.0).rgba, c.full().rgba);
}

TEST_F(RevealTest, ReusedOutputImageGivesTheSameFrame) {
  Image out;
  chart_->frame(3.0, out);
  chart_->frame(7.5, out);
  EXPECT_EQ(out.rgba, chart_->frame(7.5).rgba);
}

TEST(Reveal, CursorLandsOnTheColumnOfItsTime) {
  // A vertical line drawn by PLplot at x = t and the cursor at t share their column.
  Figure f;
  f.width_pt = 300, f.height_pt = 120;
  Panel p;
  p.x.min = 0, p.x.max = 10;
  p.y.min = 0, p.y.max = 1;
  for (double t : {2.5, 7.3})
    p.lines.push_back({RefLine::Orientation::Vertical, t, {kBlack, 1.0, Dash::Solid}, "", 1.0, ""});
  f.panels.push_back(p);
  const RevealChart chart(f, 300, 120, kWhite, {Color::rgb(0x00FF00), 1});
  for (double t : {2.5, 7.3}) {
    const Image frame = chart.frame(t);
    const PanelMapping& m = chart.mapping(0);
    const int y = static_cast<int>(0.5 * (m.top_px + m.bottom_px));
    const int cursor = m.column(t);
    EXPECT_EQ(frame.pixel(cursor, y)[1], 0xFF);  // green cursor
    // The PLplot line's darkest column in the base image is the cursor's.
    int darkest = -1;
    double lowest = 256;
    for (int x = cursor - 3; x <= cursor + 3; ++x)
      if (testing::luma(chart.base(), x, y) < lowest)
        lowest = testing::luma(chart.base(), x, y), darkest = x;
    EXPECT_EQ(darkest, cursor) << t;
  }
}

}  // namespace
}  // namespace toptrace::plot
