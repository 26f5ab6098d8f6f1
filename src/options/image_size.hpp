#pragma once
// An image size written as text, read by one rule wherever it is written: `render --size` and a
// scene's `size = "..."` ([render], [[output]]). "WIDTHxHEIGHT": two whole numbers (digits
// only) around one x, either case — "1280x720", "1920X1080" — then the bounds of
// check_image_size.
#include <optional>
#include <string_view>

#include "options/checks.hpp"

namespace toptrace::options {

struct ImageSize {
  int width = 0;   // px
  int height = 0;  // px
};

// What a size is expected to look like, for messages.
inline constexpr std::string_view kImageSizeForm = "an image size WIDTHxHEIGHT such as 1280x720";

// The size `text` writes, into `size`; else what is wrong, in the words both callers print after
// their place ("--size: ", "scene.toml:12:8: render.size: "):
//   found "1280*720", expected an image size WIDTHxHEIGHT such as 1280x720
//   found 1281x720, expected even width and height (H.264 in yuv420p needs them), e.g. 1282x720
Problem parse_image_size(std::string_view text, ImageSize& size);

}  // namespace toptrace::options
