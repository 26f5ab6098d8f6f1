// A 3D panel's title never overlaps its tag, never leaves the panel (so never reaches its
// neighbours' titles), at any width down to the smallest image allowed (2 px): wrapped into two
// lines, then shrunk. Boxes from the plot layer's text extents (DejaVu Sans).
#include "figures/title_band.hpp"

#include <gtest/gtest.h>

#include <string>

namespace toptrace::figures {
namespace {

bool band_boxes_disjoint(const BandBox& a, const BandBox& b) {
  return a.empty() || b.empty() || a.x1 <= b.x0 || b.x1 <= a.x0 || a.y1 <= b.y0 || b.y1 <= a.y0;
}

constexpr double kBandLabel = 22;  // [view.style].label_size's default, px

TEST(TitleBand, TitleTagAndSidesNeverOverlapAtAnyWidth) {
  const std::string title = "n = 10 rev/s,  θₘₐₓ = 132.77°, integrated by the adaptive method";
  for (const int width : {2, 8, 40, 64, 120, 200, 320, 480, 800, 1600}) {
    for (const std::string tag : {"", "(b)"}) {
      const TitleBandLayout b = layout_title_band(title, tag, width, kBandLabel);
      SCOPED_TRACE("width " + std::to_string(width) + " tag '" + tag + "'");
      ASSERT_EQ(b.lines.size(), b.line_boxes.size());
      EXPECT_LE(b.lines.size(), 2u);
      for (std::size_t k = 0; k < b.line_boxes.size(); ++k) {
        const BandBox& line = b.line_boxes[k];
        EXPECT_TRUE(band_boxes_disjoint(line, b.tag_box)) << b.lines[k];
        EXPECT_GE(line.x0, 0.0);
        EXPECT_LE(line.x1, width);
        EXPECT_LE(line.y1, b.height_px);
        for (std::size_t j = k + 1; j < b.line_boxes.size(); ++j)
          EXPECT_TRUE(band_boxes_disjoint(line, b.line_boxes[j]));
      }
      if (!tag.empty()) {
        EXPECT_GE(b.tag_box.x0, 0.0);
        EXPECT_LE(b.tag_box.x1, width);
      }
      EXPECT_EQ(b.height_px % 2, 0);
    }
  }
}

// What fits stays as it was drawn before: one line at 1.05 label sizes, in a band 2.2 label
// sizes high; what does not, wraps at a space before it shrinks.
TEST(TitleBand, FitsOnOneLineThenWrapsThenShrinks) {
  const TitleBandLayout wide = layout_title_band("n = 10 rev/s", "(a)", 800, kBandLabel);
  ASSERT_EQ(wide.lines.size(), 1u);
  EXPECT_DOUBLE_EQ(wide.title_size_px, 1.05 * kBandLabel);
  EXPECT_EQ(wide.height_px, 48);  // 2 × round(1.1 × 22)
  EXPECT_DOUBLE_EQ(wide.tag_box.x0, 0.8 * kBandLabel);

  const std::string two = "heavy body, I = diag(I₁, I₂, I₃) and its axes";
  const TitleBandLayout wrapped = layout_title_band(two, "(a)", 420, kBandLabel);
  ASSERT_EQ(wrapped.lines.size(), 2u);
  EXPECT_DOUBLE_EQ(wrapped.title_size_px, 1.05 * kBandLabel);
  EXPECT_EQ(wrapped.lines[0] + " " + wrapped.lines[1], two);
  EXPECT_GT(wrapped.height_px, wide.height_px);

  const TitleBandLayout shrunk = layout_title_band(two, "(a)", 160, kBandLabel);
  EXPECT_LT(shrunk.title_size_px, 1.05 * kBandLabel);
  EXPECT_GT(shrunk.title_size_px, 0.0);
}

}  // namespace
}  // namespace toptrace::figures
