#include "figures/image_sheet.hpp"

#include <gtest/gtest.h>

#include "util/error.hpp"

namespace toptrace::figures {
namespace {

Image filled(int w, int h, std::uint8_t value) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = (i % 4 == 3) ? 255 : value;
  return image;
}

TEST(TileImages, PlacesPanelsRowByRowWithGaps) {
  const std::vector<Image> panels = {filled(4, 3, 10), filled(4, 3, 20), filled(4, 3, 30)};
  const Image sheet = tile_images(panels, 2, 2, rgb(0xffffff));
  ASSERT_EQ(sheet.width, 4 + 2 + 4);
  ASSERT_EQ(sheet.height, 3 + 2 + 3);
  EXPECT_EQ(sheet.pixel(0, 0)[0], 10);
  EXPECT_EQ(sheet.pixel(6, 2)[0], 20);   // second column starts after the gap
  EXPECT_EQ(sheet.pixel(4, 0)[0], 255);  // the gap is background
  EXPECT_EQ(sheet.pixel(3, 5)[0], 30);   // second row
  EXPECT_EQ(sheet.pixel(7, 7)[0], 255);  // the empty fourth cell
}

TEST(Stack, PutsTheBandOverThePicture) {
  const Image s = stack(filled(5, 2, 1), filled(5, 4, 2));
  ASSERT_EQ(s.height, 6);
  EXPECT_EQ(s.pixel(4, 1)[0], 1);
  EXPECT_EQ(s.pixel(0, 2)[0], 2);
  EXPECT_THROW(stack(filled(5, 2, 1), filled(4, 2, 1)), RuntimeError);
}

}  // namespace
}  // namespace toptrace::figures
