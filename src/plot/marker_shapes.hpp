#pragma once
// Marker outlines as polygons in points around the marker's centre (y downwards), drawn with
// PLplot's fill and line calls, so that a marker sits exactly on its data point at any size
// (a font glyph would sit where the font's metrics put it).
#include <vector>

#include "plot/figure.hpp"

namespace toptrace::plot {

struct Polyline {
  std::vector<double> x, y;
};

struct MarkerOutline {
  std::vector<Polyline> strokes;  // closed polygons when fillable, open strokes otherwise
  bool fillable = true;           // false for Cross and Plus
};

MarkerOutline marker_outline(MarkerShape shape, double size_pt);

}  // namespace toptrace::plot
