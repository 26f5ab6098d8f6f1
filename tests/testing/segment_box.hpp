#pragma once
// The tests' own check that a drawn segment passes under a box (a legend): written apart from
// src/plot/placement.cpp on purpose, so that the legend tests do not trust the code they test.
#include <algorithm>

namespace toptrace::testing {

// Whether segment a → b passes through [x0, x1] × [y0, y1] (Liang–Barsky; touching counts).
inline bool segment_meets_box(double x0, double y0, double x1, double y1, double ax, double ay,
                              double bx, double by) {
  double t0 = 0, t1 = 1;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - x0, x1 - ax, ay - y0, y1 - ay};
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

}  // namespace toptrace::testing
