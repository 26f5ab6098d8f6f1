// Thumbnails: exact area averages to the longer side, and only what shows counts.
#include "media/thumbnail.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

namespace toptrace::media {
namespace {

TEST(Thumbnail, AreaAveragesToTheLongerSide) {
  EXPECT_EQ(thumbnail(Image(1920, 1080)).width, 160);
  EXPECT_EQ(thumbnail(Image(1920, 1080)).height, 90);
  EXPECT_EQ(thumbnail(Image(100, 50)).width, 100);  // never enlarged
  Image four(4, 2);
  // Left 2x2 block: values 0, 10, 20, 30 -> mean 15; right block: all 200.
  const std::uint8_t left[4] = {0, 10, 20, 30};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 4; ++c)
        four.pixel(x, y)[c] = c == 3 ? 255 : x < 2 ? left[y * 2 + x] : 200;
  const Image small = thumbnail(four, 2);
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 1);
  EXPECT_EQ(small.pixel(0, 0)[0], 15);
  EXPECT_EQ(small.pixel(1, 0)[0], 200);
  EXPECT_EQ(small.pixel(1, 0)[3], 255);
}

// A see-through 2x1 block: one opaque orange pixel beside one with alpha 0. Averaged
// premultiplied, the thumbnail pixel is orange at alpha 128 whatever colour hides under alpha 0.
TEST(Thumbnail, IgnoresTheColourUnderAlphaZero) {
  for (const std::uint8_t hidden : {0, 255}) {
    Image two(2, 1);
    const std::uint8_t orange[4] = {240, 120, 60, 255};
    std::copy(orange, orange + 4, two.pixel(0, 0));
    std::fill(two.pixel(1, 0), two.pixel(1, 0) + 3, hidden);
    two.pixel(1, 0)[3] = 0;
    const Image small = thumbnail(two, 1);
    ASSERT_EQ(small.width, 1);
    EXPECT_EQ(small.pixel(0, 0)[3], 128);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(small.pixel(0, 0)[c], orange[c], 1) << "hidden " << +hidden;
  }
}

}  // namespace
}  // namespace toptrace::media
