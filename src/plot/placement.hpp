#pragma once
// What a legend or a label must not cover, and how much a candidate rectangle covers.
#include <utility>
#include <vector>

#include "plot/figure.hpp"
#include "plot/layout.hpp"

namespace toptrace::plot {

struct Obstacles {
  std::vector<std::pair<double, double>> points;  // samples of curves and lines, page points
  std::vector<Rect> boxes;                        // markers and placed texts
};

// Points along the panel's curves and reference lines inside the plot area, at most
// `spacing_pt` apart, and the boxes of its markers.
Obstacles data_obstacles(const Panel& panel, const PageMap& map, double spacing_pt);

// The page box of a marker.
Rect marker_box(const Marker& marker, const PageMap& map, bool xlog, bool ylog);

// How much `r` covers: one per sample point inside, 100 per box it overlaps (scaled by the
// overlapped fraction of that box).
double coverage_cost(const Rect& r, const Obstacles& obstacles);

}  // namespace toptrace::plot
