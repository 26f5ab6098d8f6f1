#pragma once
// Tick labels as a paper prints them: the same number of decimals on every tick of an axis, a
// real minus sign (U+2212), "a×10^{n}" for very large or small values, "10^{n}" on log axes.
// PLplot places the ticks; this only writes their text (through plslabelfunc).
#include <string>
#include <vector>

namespace toptrace::plot {

struct TickFormat {
  bool log = false;  // values are log10 of the data; decades print as 10^{n}
  int decimals = 0;  // digits after the point (of the mantissa when exponent ≠ 0)
  int exponent = 0;  // linear axes: labels show value / 10^exponent × 10^{exponent}
};

// The format that shows every one of `ticks` (an axis' major tick values, log10 values on a log
// axis) exactly and alike.
TickFormat choose_tick_format(const std::vector<double>& ticks, bool log);

// One label in plot markup (markup.hpp), e.g. "−0.75", "2.5×10^{−4}", "10^{−6}".
std::string format_tick(double value, const TickFormat& format);

// "−" for negative values: the sign PLplot's own labels write as a hyphen.
std::string with_minus_sign(const std::string& number);

}  // namespace toptrace::plot
