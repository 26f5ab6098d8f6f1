#include "options/part.hpp"

#include <charconv>

#include "util/error.hpp"

namespace toptrace::options {

std::optional<std::size_t> parse_whole(std::string_view text) {
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

Part parse_part(const std::string& text, std::string_view flag) {
  std::string expected(flag);
  expected += ": found \"" + text + "\", expected I/N with 1 <= I <= N, e.g. 2/8";
  const auto slash = text.find('/');
  require_input(slash != std::string::npos, expected);
  const std::size_t i = parse_whole(std::string_view(text).substr(0, slash)).value_or(0);
  const std::size_t n = parse_whole(std::string_view(text).substr(slash + 1)).value_or(0);
  require_input(n >= 1 && i >= 1 && i <= n, expected);
  return {i, n};
}

}  // namespace toptrace::options
