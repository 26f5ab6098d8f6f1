#include "plot/tick_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace toptrace::plot {
namespace {

constexpr int kMaxDecimals = 8;
constexpr char kMinus[] = "\xE2\x88\x92";  // U+2212
constexpr char kTimes[] = "\xC3\x97";      // U+00D7

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return with_minus_sign(buf);
}

bool is_integer(double v) {
  return std::fabs(v - std::round(v)) < 1e-6;
}

}  // namespace

std::string with_minus_sign(const std::string& number) {
  if (number.empty() || number[0] != '-') return number;
  // "-0.00" is zero: no sign at all.
  if (number.find_first_not_of("-0.") == std::string::npos) return number.substr(1);
  return kMinus + number.substr(1);
}

TickFormat choose_tick_format(const std::vector<double>& ticks, bool log) {
  TickFormat format;
  format.log = log;
  if (log) {
    // Decades need no decimals; other values print with %g (see format_tick).
    return format;
  }
  double magnitude = 0.0;
  for (double t : ticks) magnitude = std::max(magnitude, std::fabs(t));
  if (magnitude >= 1e5 || (magnitude > 0.0 && magnitude < 1e-3))
    format.exponent = static_cast<int>(std::floor(std::log10(magnitude)));
  const double scale = std::pow(10.0, -format.exponent);
  for (format.decimals = 0; format.decimals < kMaxDecimals; ++format.decimals) {
    const double shift = std::pow(10.0, format.decimals);
    const bool exact = std::all_of(ticks.begin(), ticks.end(), [&](double t) {
      const double v = t * scale * shift;
      return std::fabs(v - std::round(v)) < 1e-6;
    });
    if (exact) break;
  }
  return format;
}

std::string format_tick(double value, const TickFormat& format) {
  if (format.log) {
    if (is_integer(value))
      return "10^{" + with_minus_sign(std::to_string(static_cast<long>(std::round(value)))) + "}";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", std::pow(10.0, value));
    return with_minus_sign(buf);
  }
  if (format.exponent == 0) return fixed(value, format.decimals);
  const double mantissa = value * std::pow(10.0, -format.exponent);
  if (std::fabs(mantissa) < 0.5 * std::pow(10.0, -format.decimals)) return "0";
  return fixed(mantissa, format.decimals) + kTimes + "10^{" +
         with_minus_sign(std::to_string(format.exponent)) + "}";
}

}  // namespace toptrace::plot
