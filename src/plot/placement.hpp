#pragma once
// What a legend or a label must not cover, and how much a candidate rectangle covers.
#include <utility>
#include <vector>

#include "plot/figure.hpp"
#include "plot/layout.hpp"

namespace toptrace::plot {

// A straight piece of a curve or reference line, page points.
struct Segment {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

struct Obstacles {
  std::vector<std::pair<double, double>> points;  // samples of curves and lines, page points
  std::vector<Rect> boxes;                        // markers and placed texts
  std::vector<Segment> segments;  // every drawn segment between samples, clipped to the plot
};

// Points along the panel's curves and reference lines inside the plot area, at most
// `spacing_pt` apart, and the boxes of its markers.
Obstacles data_obstacles(const Panel& panel, const PageMap& map, double spacing_pt);

// The page box of a marker.
Rect marker_box(const Marker& marker, const PageMap& map, bool xlog, bool ylog);

// True when `r` touches anything of `obstacles`: a segment that passes through it (not only a
// sample inside), a point, or a box.
bool covers_anything(const Rect& r, const Obstacles& obstacles);

// How much `r` covers: one per sample point inside, 100 per box it overlaps (scaled by the
// overlapped fraction of that box).
double coverage_cost(const Rect& r, const Obstacles& obstacles);

}  // namespace toptrace::plot
