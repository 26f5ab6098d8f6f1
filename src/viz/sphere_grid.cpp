#include "viz/sphere_grid.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <numbers>

#include "util/angles.hpp"

namespace toptrace::viz {

void complete_basis(const glm::dvec3& pole, glm::dvec3& u, glm::dvec3& v) {
  // Prefer e1 as the zero of longitude; fall back to e2 when the pole is near e1.
  const glm::dvec3 seed = std::abs(pole.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  u = glm::normalize(seed - glm::dot(seed, pole) * pole);
  v = glm::cross(pole, u);
}

std::vector<Polyline> sphere_grid(const glm::dvec3& pole_in, double step_deg, int segments,
                                  const Color& color, const Color& equator_color, float width_px) {
  const glm::dvec3 pole = glm::normalize(pole_in);
  glm::dvec3 u, v;
  complete_basis(pole, u, v);
  std::vector<Polyline> circles;
  const auto circle = [&](auto&& point_at, const Color& c) {
    Polyline line;
    line.closed = true;
    line.width_px = width_px;
    line.dim_back = true;
    line.colors = {c};
    line.points.reserve(segments);
    for (int i = 0; i < segments; ++i) {
      const double phi = kRadPerRev * i / segments;
      line.points.emplace_back(point_at(phi));
    }
    circles.push_back(std::move(line));
  };
  const int n_lat = static_cast<int>(std::floor(90.0 / step_deg - 1e-9));
  for (int i = -n_lat; i <= n_lat; ++i) {
    const double lat = glm::radians(i * step_deg);
    circle(
        [&](double phi) {
          return std::cos(lat) * (std::cos(phi) * u + std::sin(phi) * v) + std::sin(lat) * pole;
        },
        i == 0 ? equator_color : color);
  }
  const int n_lon = std::max(1, static_cast<int>(std::lround(180.0 / step_deg)));
  for (int j = 0; j < n_lon; ++j) {
    const double lon = std::numbers::pi * j / n_lon;
    const glm::dvec3 w = std::cos(lon) * u + std::sin(lon) * v;
    circle([&](double phi) { return std::cos(phi) * w + std::sin(phi) * pole; }, color);
  }
  return circles;
}

Polyline trace_polyline(std::span<const glm::dvec3> points, std::span<const double> times,
                        const options::StyleOptions& style, const options::TraceOptions& options) {
  Polyline line;
  line.width_px = style.trace_width_px;
  line.dim_back = options.dim_back;
  const bool timed = times.size() == points.size() && !points.empty();
  std::size_t first = 0;
  if (timed && options.tail_seconds > 0.0) {
    const double t_cut = times.back() - options.tail_seconds;
    first = static_cast<std::size_t>(std::lower_bound(times.begin(), times.end(), t_cut) -
                                     times.begin());
  }
  const std::size_t n = points.size() - first;
  if (points.size() < 2 || n < 2) return line;
  line.points.reserve(n);
  line.colors.reserve(n);
  const double t0 = timed ? times[first] : 0.0;
  const double span = timed ? times.back() - t0 : static_cast<double>(n - 1);
  for (std::size_t i = first; i < points.size(); ++i) {
    line.points.emplace_back(points[i]);
    const double age = timed ? times[i] - t0 : static_cast<double>(i - first);
    const float s = span > 0.0 ? static_cast<float>(age / span) : 1.0f;  // 0 oldest, 1 newest
    switch (options.coloring) {
      case options::TraceColoring::Solid:
        line.colors.push_back(style.trace);
        break;
      case options::TraceColoring::ByTime:
        line.colors.push_back(glm::mix(style.trace_old, style.trace, s));
        break;
      case options::TraceColoring::Fade: {
        Color c = style.trace;
        c.a *= options.fade_min_alpha + (1.0f - options.fade_min_alpha) * s;
        line.colors.push_back(c);
        break;
      }
    }
  }
  return line;
}

}  // namespace toptrace::viz
