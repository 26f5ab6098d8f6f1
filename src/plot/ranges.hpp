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
Range axis_range(const Panel& panel, Direction direction, const std::string& where);

// A data value in axis space: log10 on a log axis (NaN for values ≤ 0), itself otherwise.
double to_axis(double value, bool log);

}  // namespace toptrace::plot
