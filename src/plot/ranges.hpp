#pragma once
// A panel's axis limits: explicit, or from its data with a margin (log axes: whole decades).
#include "plot/figure.hpp"

namespace toptrace::plot {

// Limits in axis space: log10 of the data on a log axis, the data otherwise.
struct Range {
  double min = 0.0, max = 1.0;
  double span() const { return max - min; }
};

enum class Direction { X, Y };

// Throws InputError naming `where` when a log axis has no positive data and no explicit limits.
// The range is always representable_range's: finite, min < max, and wide enough for ticks.
Range axis_range(const Panel& panel, Direction direction, const std::string& where);

// The limits of what an axis may span, so that tick placement (PLplot's, which steps
// tick = tick + interval until past the end) takes a handful of steps on any finite data:
// - |limits| ≤ kMaxAxisMagnitude, so the span and its margins stay finite (data beyond lie
//   outside the panel, clipped at its edge);
// - span ≥ kMinRelativeSpan × the larger |limit|: 1e7 times the limits' ulp (2.2e-16
//   relative), so that every tick interval (≥ span / 50) still adds to the value; a quantity
//   constant to a few ulps gets a span around it. 1e-9, the span below which the video insets
//   already pad their limits (viz/inset_chart.cpp): data spanning more is drawn as before;
// - span ≥ kMinAxisSpan: tick values and their labels' 10^-exponent stay normal doubles
//   (denormal data, around 5e-324, gets a span around 0 of that size).
inline constexpr double kMaxAxisMagnitude = 1e300;
inline constexpr double kMinRelativeSpan = 1e-9;
inline constexpr double kMinAxisSpan = 1e-290;

// [lo, hi] widened (around its middle) or clipped to the limits above. Both must be finite
// (NaN and infinities are left out of the data, and refused in explicit limits, before this):
// std::invalid_argument otherwise.
Range representable_range(double lo, double hi);

// Automatic linear limits (the data and its margin) rounded out to a multiple of a 1-2-5 step
// of about a fortieth of the span, so the frame lands on a round number: [23.76, 161.04] becomes
// [20, 165]. Never narrower than `r`; representable_range's, as axis_range's are. `r` itself where
// rounding would not be exact (a span below the limits' resolution).
Range nice_range(const Range& r);

// A data value in axis space: log10 on a log axis (NaN for values ≤ 0), itself otherwise.
double to_axis(double value, bool log);

}  // namespace toptrace::plot
