#pragma once
// Data → pixel for a figure drawn as an image: where each panel's plot area is, so that a
// cursor or a test lands exactly where PLplot drew.
#include <cmath>
#include <vector>

#include "plot/figure.hpp"

namespace toptrace::plot {

// Pixel coordinates are continuous: pixel (i, j) covers [i, i + 1) × [j, j + 1), row 0 on top.
struct PanelMapping {
  double left_px = 0, right_px = 0, top_px = 0, bottom_px = 0;  // the plot area's edges
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;            // its data limits
  bool x_log = false, y_log = false;

  double x_to_px(double x) const {
    const double a = x_log ? std::log10(x) : x, lo = x_log ? std::log10(x_min) : x_min,
                 hi = x_log ? std::log10(x_max) : x_max;
    return left_px + (a - lo) / (hi - lo) * (right_px - left_px);
  }
  double y_to_px(double y) const {
    const double a = y_log ? std::log10(y) : y, lo = y_log ? std::log10(y_min) : y_min,
                 hi = y_log ? std::log10(y_max) : y_max;
    return bottom_px - (a - lo) / (hi - lo) * (bottom_px - top_px);
  }
  // The pixel column / row that contains the data coordinate.
  int column(double x) const { return static_cast<int>(std::floor(x_to_px(x))); }
  int row(double y) const { return static_cast<int>(std::floor(y_to_px(y))); }
};

// The mappings of render_rgba(figure, width_px, height_px, …), one per panel.
std::vector<PanelMapping> pixel_mappings(const Figure& figure, int width_px, int height_px);

}  // namespace toptrace::plot
