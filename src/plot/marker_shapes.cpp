#include "plot/marker_shapes.hpp"

#include <cmath>
#include <numbers>

namespace toptrace::plot {
namespace {

Polyline regular_polygon(int n, double radius, double start_angle) {
  Polyline p;
  for (int i = 0; i <= n; ++i) {  // closed: the first vertex again at the end
    const double a = start_angle + 2.0 * std::numbers::pi * (i % n) / n;
    p.x.push_back(radius * std::cos(a));
    p.y.push_back(-radius * std::sin(a));
  }
  return p;
}

Polyline segment(double x0, double y0, double x1, double y1) {
  return {{x0, x1}, {y0, y1}};
}

}  // namespace

MarkerOutline marker_outline(MarkerShape shape, double size_pt) {
  const double r = 0.5 * size_pt;
  const double pi = std::numbers::pi;
  switch (shape) {
    case MarkerShape::Circle:
      return {{regular_polygon(32, r, 0.0)}, true};
    // Squares look bigger than circles of the same width: 0.9 of it.
    case MarkerShape::Square:
      return {{regular_polygon(4, 0.9 * r * std::sqrt(2.0), pi / 4)}, true};
    case MarkerShape::Diamond:
      return {{regular_polygon(4, 1.1 * r, pi / 2)}, true};
    // Triangles: the centroid on the point, circumradius 1.15 r.
    case MarkerShape::TriangleUp:
      return {{regular_polygon(3, 1.15 * r, pi / 2)}, true};
    case MarkerShape::TriangleDown:
      return {{regular_polygon(3, 1.15 * r, -pi / 2)}, true};
    case MarkerShape::Cross: {
      const double d = r * std::sqrt(0.5);
      return {{segment(-d, -d, d, d), segment(-d, d, d, -d)}, false};
    }
    case MarkerShape::Plus:
      return {{segment(-r, 0, r, 0), segment(0, -r, 0, r)}, false};
  }
  return {{regular_polygon(32, r, 0.0)}, true};
}

}  // namespace toptrace::plot
