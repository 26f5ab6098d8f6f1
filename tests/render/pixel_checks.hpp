#pragma once
// Reading and comparing pixels of rendered images in tests.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <string>

#include "options/render_options.hpp"
#include "util/color.hpp"
#include "util/image.hpp"
#include "viz/camera.hpp"

namespace toptrace::render::testing {

// Options of a width × height render, the rest the defaults.
inline options::RenderOptions sized_options(int width, int height, bool labels = true) {
  options::RenderOptions o;
  o.width = width;
  o.height = height;
  o.labels = labels;
  return o;
}

// Largest channel difference (0..255) between the pixel containing `at` and `expected`.
inline int color_error(const Image& image, glm::dvec2 at, const Color& expected) {
  const int x = static_cast<int>(std::floor(at.x));
  const int y = static_cast<int>(std::floor(at.y));
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return 1000;
  const std::uint8_t* p = image.pixel(x, y);
  int worst = 0;
  for (int c = 0; c < 4; ++c)
    worst = std::max(worst, std::abs(p[c] - static_cast<int>(std::lround(expected[c] * 255.0f))));
  return worst;
}

inline std::string pixel_text(const Image& image, glm::dvec2 at) {
  const std::uint8_t* p =
      image.pixel(static_cast<int>(std::floor(at.x)), static_cast<int>(std::floor(at.y)));
  // snprintf rather than string concatenation, which trips GCC 12's -Wrestrict at -O2.
  char text[96];
  std::snprintf(text, sizeof text, "(%d,%d,%d,%d) at (%.1f,%.1f)", p[0], p[1], p[2], p[3], at.x,
                at.y);
  return text;
}

// Distance in pixels from `p` to the polyline through the projected points.
inline double distance_to_polyline(glm::dvec2 p, std::span<const glm::dvec2> poly) {
  double best = 1e300;
  for (std::size_t i = 1; i < poly.size(); ++i) {
    const glm::dvec2 a = poly[i - 1], ab = poly[i] - poly[i - 1];
    const double len2 = glm::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(p - (a + t * ab)));
  }
  return best;
}

}  // namespace toptrace::render::testing
