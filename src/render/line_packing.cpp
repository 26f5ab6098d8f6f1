#include "render/line_packing.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace toptrace::render {

namespace {

void to_rgba8(const Color& c, std::uint8_t out[4]) {
  for (int i = 0; i < 4; ++i)
    out[i] = static_cast<std::uint8_t>(std::lround(std::clamp(c[i], 0.0f, 1.0f) * 255.0f));
}

// Indices of the points kept by `thinning` (all without it).
void kept_points(const viz::Polyline& line, const Thinning* thinning,
                 std::vector<std::size_t>& kept) {
  kept.clear();
  const std::size_t n = line.points.size();
  if (!thinning) {
    for (std::size_t i = 0; i < n; ++i) kept.push_back(i);
    return;
  }
  const auto screen = [&](std::size_t i, bool& in_front) {
    const glm::dvec4 c = thinning->view_projection * glm::dvec4(glm::dvec3(line.points[i]), 1.0);
    in_front = c.w > 1e-9;
    return glm::dvec2(c.x / c.w * 0.5 * thinning->width, c.y / c.w * 0.5 * thinning->height);
  };
  const double min2 = thinning->min_px * thinning->min_px;
  bool front = true;
  glm::dvec2 last = screen(0, front);
  kept.push_back(0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const glm::dvec2 p = screen(i, front);
    const glm::dvec2 d = p - last;
    if (!front || glm::dot(d, d) >= min2) {
      kept.push_back(i);
      last = p;
    }
  }
  kept.push_back(n - 1);
}

}  // namespace

void append_lines(std::span<const viz::Polyline> lines, std::vector<LineVertex>& records,
                  std::vector<LineDraw>& draws, const Thinning* thinning) {
  std::vector<std::size_t> kept;
  for (const auto& line : lines) {
    if (line.points.size() < 2 || line.colors.empty()) continue;
    const bool per_point = line.colors.size() == line.points.size();
    kept_points(line, thinning, kept);
    const std::size_t n = kept.size();
    const auto emit = [&](std::size_t k) {
      const std::size_t i = kept[k];
      LineVertex v{};
      v.position = line.points[i];
      to_rgba8(per_point ? line.colors[i] : line.colors.front(), v.color);
      v.side = -1.0f;
      records.push_back(v);
      v.side = 1.0f;
      records.push_back(v);
    };
    LineDraw draw;
    draw.first = static_cast<std::int32_t>(records.size());
    draw.half_width_px = 0.5f * std::max(line.width_px, 1.0f);
    draw.dim_back = line.dim_back;
    emit(line.closed ? n - 1 : 0);
    for (std::size_t i = 0; i < n; ++i) emit(i);
    if (line.closed) emit(0);
    emit(line.closed ? 1 : n - 1);
    const std::size_t drawn = line.closed ? n + 1 : n;
    draw.vertex_count = static_cast<std::int32_t>(2 * drawn);
    draws.push_back(draw);
  }
}

std::vector<LineDraw> pack_lines(std::span<const viz::Polyline> lines,
                                 std::vector<LineVertex>& records) {
  records.clear();
  std::vector<LineDraw> draws;
  append_lines(lines, records, draws);
  return draws;
}

}  // namespace toptrace::render
