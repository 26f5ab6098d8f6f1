#pragma once
// Rectangles on the page, in points, origin at the top-left corner, y downwards (as in the
// pixels of a PNG); and the page ↔ PLplot unit conversions.
#include <algorithm>

namespace toptrace::plot {

struct Rect {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;  // x0 ≤ x1, y0 ≤ y1
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  bool inside(const Rect& outer) const {
    return x0 >= outer.x0 && x1 <= outer.x1 && y0 >= outer.y0 && y1 <= outer.y1;
  }
  bool overlaps(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  Rect grown(double d) const { return {x0 - d, y0 - d, x1 + d, y1 + d}; }
  double overlap_area(const Rect& o) const {
    const double w = std::min(x1, o.x1) - std::max(x0, o.x0);
    const double h = std::min(y1, o.y1) - std::max(y0, o.y0);
    return w > 0 && h > 0 ? w * h : 0.0;
  }
};

// PLplot measures in millimetres; the cairo drivers' device has 72 units per inch.
constexpr double kMmPerPt = 25.4 / 72.0;
inline double pt_to_mm(double pt) {
  return pt * kMmPerPt;
}

// Pango renders PLplot's text at 96 dpi on a 72-unit-per-inch device, so text comes out 4/3 of
// PLplot's character height. We set PLplot's height to 3/4 of the wanted font size: then the
// glyphs have the wanted size, and one PLplot "character height" (the unit of plmtex offsets)
// is 0.75 × font size.
constexpr double kPangoScale = 96.0 / 72.0;
inline double char_height_pt(double font_pt) {
  return font_pt / kPangoScale;
}
inline double char_height_mm(double font_pt) {
  return pt_to_mm(char_height_pt(font_pt));
}
// PLplot puts the baseline of a string half a character height below its reference point.
inline double baseline_below_reference_pt(double font_pt) {
  return 0.5 * char_height_pt(font_pt);
}

}  // namespace toptrace::plot
