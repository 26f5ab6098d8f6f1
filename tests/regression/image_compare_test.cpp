// compare(): per-pixel statistics for known differences, exact counts.
#include "regression/image_compare.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_frames.hpp"
#include "util/error.hpp"

namespace toptrace::regression {
namespace {

TEST(Compare, KnownDifferencesGiveExactStatistics) {
  const Image a = media::testing::moving_disc_frame(40, 30, 0);
  Image b = a;
  // 10 pixels: red +20 (or -20 where +20 would overflow); 5 pixels: green changed by 3.
  for (int i = 0; i < 10; ++i) {
    std::uint8_t& r = b.pixel(3 * i, 2)[0];
    r = static_cast<std::uint8_t>(r <= 235 ? r + 20 : r - 20);
  }
  for (int i = 0; i < 5; ++i) {
    std::uint8_t& g = b.pixel(i, 20)[1];
    g = static_cast<std::uint8_t>(g <= 252 ? g + 3 : g - 3);
  }
  const PixelDiff d = compare(a, b, 8);
  EXPECT_EQ(d.pixels, 40 * 30);
  EXPECT_EQ(d.max_abs_diff, 20);
  EXPECT_EQ(d.pixels_over, 10);
  EXPECT_DOUBLE_EQ(d.rms, std::sqrt((10 * 400.0 + 5 * 9.0) / (4.0 * 40 * 30)));
  EXPECT_EQ(compare(a, b, 2).pixels_over, 15);
  EXPECT_EQ(compare(a, b, 20).pixels_over, 0);  // "over" is strictly greater
  // The diff image: red exactly where over the threshold, faded grey elsewhere.
  int red = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const std::uint8_t* p = d.diff.pixel(x, y);
      const bool is_red = p[0] == 255 && p[1] == 0 && p[2] == 0;
      red += is_red;
      EXPECT_EQ(is_red, y == 2 && x % 3 == 0 && x < 30) << x << "," << y;
      if (!is_red) {
        EXPECT_EQ(p[0], p[1]);
        EXPECT_GE(p[0], 128);  // half contrast over white
      }
      EXPECT_EQ(p[3], 255);
    }
  EXPECT_EQ(red, 10);
}

TEST(Compare, IdenticalImagesHaveZeroDifference) {
  const Image a = media::testing::trace_figure(64, 48);
  const PixelDiff d = compare(a, a, 0);
  EXPECT_EQ(d.max_abs_diff, 0);
  EXPECT_EQ(d.rms, 0.0);
  EXPECT_EQ(d.pixels_over, 0);
}

TEST(Compare, DifferentSizesAreAnInputErrorNamingBoth) {
  try {
    compare(Image(4, 3), Image(3, 4), 8);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "cannot compare images of different sizes: 4x3 and 3x4");
  }
}

}  // namespace
}  // namespace toptrace::regression
