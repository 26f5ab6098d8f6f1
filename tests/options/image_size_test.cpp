// "WIDTHxHEIGHT", the one rule of `render --size` and a scene's size = "...": what it accepts,
// and the words of each refusal (which both callers print after their place).
#include "options/image_size.hpp"

#include <gtest/gtest.h>

#include <string>

namespace toptrace::options {
namespace {

TEST(ParseImageSize, TwoWholeNumbersAroundAnXOfEitherCase) {
  struct Case {
    std::string text;
    int width, height;
  };
  for (const Case& c :
       {Case{"1280x720", 1280, 720}, Case{"1920X1080", 1920, 1080}, Case{"2x2", 2, 2},
        Case{"8192x8192", 8192, 8192}, Case{"0640x0360", 640, 360}}) {
    ImageSize size;
    EXPECT_EQ(parse_image_size(c.text, size), std::nullopt) << c.text;
    EXPECT_EQ(size.width, c.width) << c.text;
    EXPECT_EQ(size.height, c.height) << c.text;
  }
}

TEST(ParseImageSize, AnythingElseIsRefusedNamingTheForm) {
  for (const std::string text :
       {"1280*720", "1280 x 720", " 1280x720", "1280x720 ", "+1280x720", "-2x4", "1280x", "x720",
        "x", "", "1280xx720", "1280x720x3", "1280×720", "1280.0x720", "big", "1e3x720"}) {
    ImageSize size{7, 9};
    EXPECT_EQ(parse_image_size(text, size),
              "found \"" + text + "\", expected an image size WIDTHxHEIGHT such as 1280x720")
        << text;
    EXPECT_EQ(size.width, 7) << "left as it was: " << text;
  }
}

TEST(ParseImageSize, SizesOutOfBoundsAreRefusedAsWritten) {
  ImageSize size;
  EXPECT_EQ(parse_image_size("1281X720", size),
            "found 1281X720, expected even width and height (H.264 in yuv420p needs them), e.g. "
            "1282x720");
  EXPECT_EQ(parse_image_size("0x0", size), "found 0x0, expected width and height in 2..8192 px");
  EXPECT_EQ(parse_image_size("8194x2", size),
            "found 8194x2, expected width and height in 2..8192 px");
  // More digits than any integer holds: out of bounds, not garbage.
  EXPECT_EQ(parse_image_size("99999999999999999999999x2", size),
            "found 99999999999999999999999x2, expected width and height in 2..8192 px");
}

}  // namespace
}  // namespace toptrace::options
