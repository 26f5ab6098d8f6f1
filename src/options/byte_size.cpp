#include "options/byte_size.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "util/error.hpp"

namespace toptrace::options {

std::uint64_t parse_byte_size(std::string_view text, std::string_view flag) {
  const auto refuse = [&] {
    std::string message(flag);
    message += ": found \"";
    message += text;
    message += "\", expected a size such as 512M or 4G (K, M, G, T: powers of 1024)";
    return InputError(message);
  };
  double number = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
  if (error != std::errc() || !(number > 0)) throw refuse();
  std::string unit(end, text.data() + text.size());
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.ends_with("IB"))
    unit.resize(unit.size() - 2);
  else if (unit.size() == 2 && unit.back() == 'B')
    unit.pop_back();
  constexpr std::string_view kUnits = "KMGT";
  double scale = 1;
  if (unit == "B") unit.clear();
  if (!unit.empty()) {
    const std::size_t power = kUnits.find(unit);
    if (unit.size() != 1 || power == std::string_view::npos) throw refuse();
    scale = std::pow(1024.0, static_cast<double>(power + 1));
  }
  const double bytes = number * scale;
  if (!(bytes >= 1 && bytes < 0x1p63)) throw refuse();
  return static_cast<std::uint64_t>(bytes);
}

std::string format_bytes(std::uint64_t bytes) {
  constexpr const char* kNames[] = {"KiB", "MiB", "GiB", "TiB"};
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  double x = static_cast<double>(bytes);
  int unit = -1;
  while (x >= 1024 && unit < 3) {
    x /= 1024;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, x < 10 ? "%.1f %s" : "%.0f %s", x, kNames[unit]);
  return text;
}

}  // namespace toptrace::options
