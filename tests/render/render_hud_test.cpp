// The HUD (viz::ScreenText) in the rendered image: its pixels inside the expected corner box and
// nowhere else, dark text on the panel, different texts → different pixels, size_px scales it,
// combining dots (φ̇) over their letter, the other corners. Expected box sizes come from DejaVu
// Sans Mono's metrics (advance 1233/2048 em, ascent + descent (1901 + 483)/2048 em).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pixel_checks.hpp"
#include "render/renderer.hpp"
#include "synthetic_motion.hpp"
#include "viz/build_frame.hpp"
#include "viz/hud.hpp"
#include "viz/text_box.hpp"

namespace toptrace::render {
namespace {

constexpr int kHudW = 640, kHudH = 360;
constexpr double kAdvanceEm = 1233.0 / 2048.0;
constexpr double kLineEm = (1901.0 + 483.0) / 2048.0;

const std::string kHud =
    "t      =    1.234 s\nθ      =   12.34°\nφ̇      =    0.512 rev/s\n"
    "ψ̇      =   12.000 rev/s\n|ΔE|/E =  1.2e-09";
constexpr int kHudCells = 23;  // "ψ̇      =   12.000 rev/s": the dot takes no cell
constexpr int kHudLines = 5;

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // inclusive pixel bounds
  long count = 0;
  bool empty() const { return count == 0; }
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
  void add(int x, int y) {  // grows the bounds to hold pixel (x, y)
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
    ++count;
  }
};

// Bounding box of the pixels where `a` and `b` differ.
Box difference(const Image& a, const Image& b) {
  Box box;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (!std::equal(a.pixel(x, y), a.pixel(x, y) + 4, b.pixel(x, y))) {
        box.add(x, y);
      }
  return box;
}

// Bounding box of pixels darker than `level` (max channel) inside `within`.
Box ink(const Image& image, const Box& within, int level) {
  Box box;
  for (int y = within.y0; y <= within.y1; ++y)
    for (int x = within.x0; x <= within.x1; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (std::max({p[0], p[1], p[2]}) < level) {
        box.add(x, y);
      }
    }
  return box;
}

options::RenderOptions hud_options(bool labels = true) {
  return testing::sized_options(kHudW, kHudH, labels);
}

struct Fixture {
  options::ViewOptions view;
  viz::FrameScene plain;
  Renderer renderer{hud_options()};
  Fixture() {
    view.style.hud_box = rgb(0xc8d8f0, 0.8f);  // visibly not the white background
    const toptrace::testing::SyntheticTop top;
    std::vector<double> times;
    const auto trace = top.trace(4.2, 2000, &times);
    plain = viz::build_frame(top.rotation(4.2), {0, 0, 1}, trace, view, times);
  }
  Image with(const std::string& text, float size_px = 15.0f,
             viz::ScreenText::Anchor anchor = viz::ScreenText::Anchor::TopLeft) {
    viz::FrameScene f = plain;
    options::ViewOptions v = view;
    v.style.hud_size_px = size_px;
    viz::add_hud(f, text, v);
    f.screen_texts.back().anchor = anchor;
    return renderer.render(f);
  }
  double margin() const { return view.style.hud_margin_px; }
};

// The panel's expected size for text of `cells` × `lines` at `size_px` (padding as add_hud).
int expected_width(int cells, float size_px) {
  return static_cast<int>(std::ceil(cells * kAdvanceEm * size_px + size_px));
}
int expected_height(int lines, float size_px) {
  return static_cast<int>(std::ceil(lines * kLineEm * size_px + size_px));
}

TEST(RenderHud, PixelsOnlyInTheTopLeftBoxOfTheExpectedSize) {
  Fixture fx;
  const Image without = fx.renderer.render(fx.plain);
  const Image with = fx.with(kHud);
  const Box d = difference(without, with);
  ASSERT_FALSE(d.empty());
  const int m = static_cast<int>(fx.margin());
  EXPECT_EQ(d.x0, m);
  EXPECT_EQ(d.y0, m);
  EXPECT_NEAR(d.width(), expected_width(kHudCells, 15.0f), 1);
  EXPECT_NEAR(d.height(), expected_height(kHudLines, 15.0f), 1);
  // Inside the box nearly every pixel changed (the panel covers it but for rounded corners).
  EXPECT_GT(static_cast<double>(d.count), 0.98 * d.width() * d.height());
}

TEST(RenderHud, DarkTextOnThePanelColour) {
  Fixture fx;
  const Image image = fx.with(kHud);
  const Box d = difference(fx.renderer.render(fx.plain), image);
  ASSERT_FALSE(d.empty());
  // A pixel in the top padding: panel over white, no ink.
  const Color box = fx.view.style.hud_box;
  const std::uint8_t* p = image.pixel((d.x0 + d.x1) / 2, d.y0 + 2);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(p[c], std::lround((box[c] * box.a + (1 - box.a)) * 255.0f), 2) << "channel " << c;
  // Ink close to the text colour, filling the lines but staying inside the padding.
  const Box dark = ink(image, d, 80);
  ASSERT_FALSE(dark.empty());
  int darkest = 255;
  for (int y = d.y0; y <= d.y1; ++y)
    for (int x = d.x0; x <= d.x1; ++x) darkest = std::min<int>(darkest, image.pixel(x, y)[0]);
  EXPECT_LE(darkest, 0x11 + 12);
  EXPECT_GT(dark.count, 300);
  EXPECT_GE(dark.x0, d.x0 + 5);
  EXPECT_GE(dark.y0, d.y0 + 5);
  EXPECT_LE(dark.x1, d.x1 - 5);
  EXPECT_LE(dark.y1, d.y1 - 5);
  EXPECT_GT(dark.height(), 4 * kLineEm * 15.0);  // five lines of ink, not one
}

TEST(RenderHud, DifferentTextsGiveDifferentPixelsInsideThePanelOnly) {
  Fixture fx;
  const Image a = fx.with("t = 1.000 s\nθ = 10.00°");
  const Image b = fx.with("t = 2.000 s\nθ = 10.00°");
  const Box d = difference(a, b);
  ASSERT_FALSE(d.empty());
  const Box panel = difference(fx.renderer.render(fx.plain), a);
  EXPECT_GE(d.x0, panel.x0);
  EXPECT_LE(d.x1, panel.x1);
  EXPECT_GE(d.y0, panel.y0);
  // Only the first line's digit differs: its cell is the 5th, on the first line.
  const int pad = 8;  // ceil(15 / 2)
  EXPECT_LT(d.y1, panel.y0 + pad + static_cast<int>(std::ceil(kLineEm * 15.0)));
  EXPECT_NEAR(0.5 * (d.x0 + d.x1), panel.x0 + 7.5 + 4.5 * kAdvanceEm * 15.0, 3.0);
}

TEST(RenderHud, ScalesWithSizePx) {
  Fixture fx;
  const Image plain = fx.renderer.render(fx.plain);
  const Box small = difference(plain, fx.with(kHud, 12.0f));
  const Box large = difference(plain, fx.with(kHud, 24.0f));
  EXPECT_NEAR(small.width(), expected_width(kHudCells, 12.0f), 1);
  EXPECT_NEAR(large.width(), expected_width(kHudCells, 24.0f), 1);
  EXPECT_NEAR(large.height(), expected_height(kHudLines, 24.0f), 1);
  const Box small_ink = ink(fx.with(kHud, 12.0f), small, 80);
  const Box large_ink = ink(fx.with(kHud, 24.0f), large, 80);
  EXPECT_NEAR(static_cast<double>(large_ink.width()) / small_ink.width(), 2.0, 0.1);
  EXPECT_NEAR(static_cast<double>(large_ink.height()) / small_ink.height(), 2.0, 0.1);
}

TEST(RenderHud, CombiningDotSitsOverItsLetterAndTakesNoCell) {
  Fixture fx;
  const Image plain = fx.renderer.render(fx.plain);
  const Image bare = fx.with("φ=1", 30.0f);
  const Image dotted = fx.with("φ̇=1", 30.0f);
  const Box panel_bare = difference(plain, bare);
  const Box panel_dotted = difference(plain, dotted);
  EXPECT_EQ(panel_dotted.width(), panel_bare.width());
  EXPECT_EQ(panel_dotted.height(), panel_bare.height());
  // The dot: what differs between the two; horizontally over the φ's ink, above its middle.
  const Box dot = difference(bare, dotted);
  ASSERT_FALSE(dot.empty());
  const double cell = kAdvanceEm * 30.0;
  Box first_cell = panel_bare;  // padding 15 px, then the φ's cell
  first_cell.x0 += 15;
  first_cell.x1 = first_cell.x0 + static_cast<int>(cell) - 1;
  const Box phi_ink = ink(bare, first_cell, 128);
  ASSERT_FALSE(phi_ink.empty());
  EXPECT_NEAR(0.5 * (dot.x0 + dot.x1), 0.5 * (phi_ink.x0 + phi_ink.x1), 1.0);
  EXPECT_LT(dot.width(), 0.5 * cell);
  EXPECT_LT(dot.y1, phi_ink.y0 + 0.5 * phi_ink.height());
}

TEST(RenderHud, OtherCornersMeasureInwardFromTheirCorner) {
  Fixture fx;
  const Image plain = fx.renderer.render(fx.plain);
  const int m = static_cast<int>(fx.margin());
  const Box br = difference(plain, fx.with(kHud, 15.0f, viz::ScreenText::Anchor::BottomRight));
  EXPECT_EQ(br.x1, kHudW - 1 - m);
  EXPECT_EQ(br.y1, kHudH - 1 - m);
  const Box tr = difference(plain, fx.with(kHud, 15.0f, viz::ScreenText::Anchor::TopRight));
  EXPECT_EQ(tr.x1, kHudW - 1 - m);
  EXPECT_EQ(tr.y0, m);
  const Box bl = difference(plain, fx.with(kHud, 15.0f, viz::ScreenText::Anchor::BottomLeft));
  EXPECT_EQ(bl.x0, m);
  EXPECT_EQ(bl.y1, kHudH - 1 - m);
}

TEST(RenderHud, NotDrawnWhenTextIsOffOrEmpty) {
  Fixture fx;
  const Image plain = fx.renderer.render(fx.plain);
  EXPECT_TRUE(difference(plain, fx.with("")).empty());
  Renderer no_text(hud_options(false));
  viz::FrameScene f = fx.plain;
  viz::add_hud(f, kHud, fx.view);
  viz::FrameScene g = fx.plain;
  EXPECT_TRUE(difference(no_text.render(f), no_text.render(g)).empty());
}

// A stacked panel (a side's title above the caption of an unusual body's traced axis) stands its
// gap beyond the panel before it at its corner as that panel came out of the font, and at its
// own position where no panel is there.
TEST(RenderHud, AStackedPanelStandsItsGapBeyondThePanelBeforeIt) {
  Fixture fx;
  using Anchor = viz::ScreenText::Anchor;
  const options::StyleOptions& style = fx.view.style;
  viz::ScreenText caption =
      viz::text_box(style, Anchor::BottomLeft, "traced: z(t), the centre of mass", 16.5f, 7.7f);
  viz::ScreenText title = viz::text_box(style, Anchor::BottomLeft, "left", 18.7f, 6.6f);
  title.stack_gap_px = 6.0f;
  viz::FrameScene with_caption = fx.plain, both = fx.plain, alone = fx.plain;
  with_caption.screen_texts = {caption};
  both.screen_texts = {caption, title};
  alone.screen_texts = {title};
  const Image plain = fx.renderer.render(fx.plain);
  const Image c = fx.renderer.render(with_caption), b = fx.renderer.render(both),
              a = fx.renderer.render(alone);
  const Box caption_box = difference(plain, c), title_box = difference(c, b),
            alone_box = difference(plain, a);
  const int m = static_cast<int>(fx.margin());
  ASSERT_FALSE(caption_box.empty());
  ASSERT_FALSE(title_box.empty());
  EXPECT_EQ(caption_box.x0, m);
  EXPECT_EQ(caption_box.y1, kHudH - 1 - m);
  EXPECT_NEAR(caption_box.height(), expected_height(1, 16.5f) + 2 * 7.7f - 16.5f, 1.5);
  EXPECT_EQ(title_box.x0, m);
  EXPECT_EQ(caption_box.y0 - title_box.y1 - 1, 6);  // the gap, in whole pixels
  EXPECT_EQ(alone_box.y1, kHudH - 1 - m);           // nothing below it: at its position
  EXPECT_EQ(alone_box.height(), title_box.height());
}

}  // namespace
}  // namespace toptrace::render
