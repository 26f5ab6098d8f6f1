#pragma once
// "I/N": part I of N (1-based), the one syntax of `sweep --shard` and `render --segment`.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace toptrace::options {

struct Part {
  std::size_t index = 1;  // I, 1-based
  std::size_t count = 1;  // N
};

// A whole number >= 0 written as all of `text` (digits only), or nothing.
std::optional<std::size_t> parse_whole(std::string_view text);

// "I/N" with 1 <= I <= N; InputError "<flag>: found "...", expected I/N with 1 <= I <= N, e.g.
// 2/8" otherwise.
Part parse_part(const std::string& text, std::string_view flag);

}  // namespace toptrace::options
