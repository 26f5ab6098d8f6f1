// add_hud: one screen text in the top-left corner, styled from options::ViewOptions, nothing else
// touched.
#include "viz/hud.hpp"

#include <gtest/gtest.h>

#include "synthetic_motion.hpp"
#include "viz/build_frame.hpp"

namespace toptrace::viz {
namespace {

TEST(AddHud, AddsExactlyOneTopLeftTextAtTheMarginInTheHudStyle) {
  options::ViewOptions o;
  o.style.hud_margin_px = 17.0f;
  o.style.hud_size_px = 13.0f;
  o.style.hud_text = rgb(0x223344);
  o.style.hud_box = rgb(0xeeddcc, 0.6f);
  o.style.hud_font_family = "DejaVu Sans Mono";
  FrameScene f = build_frame(toptrace::testing::SyntheticTop{}.rotation(0.7), {0, 0, 1}, {}, o);
  const std::size_t labels = f.labels.size(), meshes = f.meshes.size(), lines = f.lines.size();
  ASSERT_TRUE(f.screen_texts.empty());  // build_frame itself adds no HUD

  add_hud(f, "t = 1.000 s\nθ = 12.00°", o);
  ASSERT_EQ(f.screen_texts.size(), 1u);
  const ScreenText& h = f.screen_texts.front();
  EXPECT_EQ(h.anchor, ScreenText::Anchor::TopLeft);
  EXPECT_DOUBLE_EQ(h.position_px.x, 17.0);
  EXPECT_DOUBLE_EQ(h.position_px.y, 17.0);
  EXPECT_EQ(h.text, "t = 1.000 s\nθ = 12.00°");
  EXPECT_EQ(h.color, rgb(0x223344));
  EXPECT_EQ(h.box, rgb(0xeeddcc, 0.6f));
  EXPECT_FLOAT_EQ(h.size_px, 13.0f);
  EXPECT_GT(h.padding_px, 0.0f);
  EXPECT_EQ(h.font_family, "DejaVu Sans Mono");
  EXPECT_EQ(f.labels.size(), labels);
  EXPECT_EQ(f.meshes.size(), meshes);
  EXPECT_EQ(f.lines.size(), lines);
}

TEST(AddHud, DefaultStyleIsMonospacedAndSmallerThanTheLabels) {
  const options::ViewOptions o;
  EXPECT_LT(o.style.hud_size_px, o.style.label_size_px);
  EXPECT_GT(o.style.hud_size_px, 0.5f * o.style.label_size_px);
  EXPECT_LT(o.style.hud_box.a, 1.0f);
  EXPECT_EQ(o.style.hud_font_family, "DejaVu Sans Mono");
}

}  // namespace
}  // namespace toptrace::viz
