#include "options/image_size.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>

#include "options/part.hpp"

namespace toptrace::options {
namespace {

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A whole number too large for int64 stands for itself in the message, out of bounds like any
// other number above kMaxImageSide.
std::int64_t side_of(std::string_view digits) {
  const std::optional<std::size_t> n = parse_whole(digits);
  constexpr auto kHuge = static_cast<std::size_t>(std::numeric_limits<std::int64_t>::max());
  return static_cast<std::int64_t>(n && *n < kHuge ? *n : kHuge);
}

}  // namespace

Problem parse_image_size(std::string_view text, ImageSize& size) {
  const std::size_t x = text.find_first_of("xX");
  const std::string_view w = text.substr(0, x);
  const std::string_view h = x == std::string_view::npos ? std::string_view() : text.substr(x + 1);
  if (!all_digits(w) || !all_digits(h))
    return "found \"" + std::string(text) + "\", expected " + std::string(kImageSizeForm);
  const std::int64_t width = side_of(w), height = side_of(h);
  if (Problem problem = check_image_size(width, height, text)) return problem;
  size = {static_cast<int>(width), static_cast<int>(height)};
  return std::nullopt;
}

}  // namespace toptrace::options
