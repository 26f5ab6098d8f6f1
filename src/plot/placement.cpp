#include "plot/placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace toptrace::plot {
namespace {

// The part [t0, t1] of the segment p + t d, t in [0, 1], inside `clip` (Liang–Barsky); false
// when none is.
bool clipped_part(const Rect& clip, double x0, double y0, double dx, double dy, double& t0,
                  double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - clip.x0, clip.x1 - x0, y0 - clip.y0, clip.y1 - y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

// Points every `spacing` along the segment, those inside `clip`. Only the inside part is walked:
// a segment to a point far outside the plot (data beyond explicit limits, up to 1e308) would
// otherwise take length / spacing steps. The same points as walking the whole segment.
void add_segment(Obstacles& o, const Rect& clip, double x0, double y0, double x1, double y1,
                 double spacing) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  if (!std::isfinite(length)) return;
  double t0 = 0, t1 = 0;
  if (!clipped_part(clip, x0, y0, x1 - x0, y1 - y0, t0, t1)) return;
  o.segments.push_back(
      {x0 + t0 * (x1 - x0), y0 + t0 * (y1 - y0), x0 + t1 * (x1 - x0), y0 + t1 * (y1 - y0)});
  const double n = std::max(1.0, std::ceil(length / spacing));
  if (n > 1e9) {  // far outside: the inside part alone, on a lattice of its own
    const double ax = x0 + t0 * (x1 - x0), ay = y0 + t0 * (y1 - y0);
    const double bx = x0 + t1 * (x1 - x0), by = y0 + t1 * (y1 - y0);
    if (std::hypot(bx - ax, by - ay) <= 1e6 * spacing) {
      o.segments.pop_back();  // the inside part records itself
      add_segment(o, clip, ax, ay, bx, by, spacing);
    }
    return;
  }
  // One step either side of the inside part: rounding decides, as clip.contains does below.
  const auto first = static_cast<std::int64_t>(std::max(0.0, std::floor(t0 * n) - 1));
  const auto last = static_cast<std::int64_t>(std::min(n, std::ceil(t1 * n) + 1));
  for (std::int64_t k = first; k <= last; ++k) {
    const double s = static_cast<double>(k) / n;
    const double x = x0 + s * (x1 - x0), y = y0 + s * (y1 - y0);
    if (clip.contains(x, y)) o.points.emplace_back(x, y);
  }
}

}  // namespace

Rect marker_box(const Marker& m, const PageMap& map, bool xlog, bool ylog) {
  const double x = map.page_x(to_axis(m.x, xlog)), y = map.page_y(to_axis(m.y, ylog));
  const double r = 0.5 * m.size_pt;
  return {x - r, y - r, x + r, y + r};
}

Obstacles data_obstacles(const Panel& panel, const PageMap& map, double spacing_pt) {
  Obstacles o;
  const bool xlog = panel.x.log, ylog = panel.y.log;
  for (const Curve& c : panel.curves) {
    bool have = false;
    double px = 0, py = 0;
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      const double ax = to_axis(c.x[i], xlog), ay = to_axis(c.y[i], ylog);
      if (!std::isfinite(ax) || !std::isfinite(ay)) {
        have = false;
        continue;
      }
      const double x = map.page_x(ax), y = map.page_y(ay);
      if (have)
        add_segment(o, map.plot, px, py, x, y, spacing_pt);
      else if (map.plot.contains(x, y))
        o.points.emplace_back(x, y);
      px = x, py = y, have = true;
    }
  }
  for (const RefLine& l : panel.lines) {
    const bool vertical = l.orientation == RefLine::Orientation::Vertical;
    const double a = to_axis(l.value, vertical ? xlog : ylog);
    if (!std::isfinite(a)) continue;
    const Rect& p = map.plot;
    if (vertical)
      add_segment(o, p, map.page_x(a), p.y0, map.page_x(a), p.y1, spacing_pt);
    else
      add_segment(o, p, p.x0, map.page_y(a), p.x1, map.page_y(a), spacing_pt);
  }
  for (const Marker& m : panel.markers) o.boxes.push_back(marker_box(m, map, xlog, ylog));
  return o;
}

bool covers_anything(const Rect& r, const Obstacles& o) {
  for (const auto& [x, y] : o.points)
    if (r.contains(x, y)) return true;
  for (const Rect& b : o.boxes)
    if (r.overlaps(b)) return true;
  for (const Segment& s : o.segments) {
    double t0 = 0, t1 = 0;
    if (clipped_part(r, s.x0, s.y0, s.x1 - s.x0, s.y1 - s.y0, t0, t1)) return true;
  }
  return false;
}

double coverage_cost(const Rect& r, const Obstacles& o) {
  double cost = 0.0;
  for (const auto& [x, y] : o.points)
    if (r.contains(x, y)) cost += 1.0;
  for (const Rect& b : o.boxes) {
    const double area = b.width() * b.height();
    if (area > 0 && r.overlaps(b)) cost += 100.0 * (0.5 + 0.5 * r.overlap_area(b) / area);
  }
  return cost;
}

}  // namespace toptrace::plot
