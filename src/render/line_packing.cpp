#include "render/line_packing.hpp"

#include <algorithm>
#include <cmath>

namespace toptrace::render {

namespace {

void to_rgba8(const viz::Color& c, std::uint8_t out[4]) {
  for (int i = 0; i < 4; ++i)
    out[i] = static_cast<std::uint8_t>(std::lround(std::clamp(c[i], 0.0f, 1.0f) * 255.0f));
}

}  // namespace

std::vector<LineDraw> pack_lines(std::span<const viz::Polyline> lines,
                                 std::vector<LineVertex>& records) {
  records.clear();
  std::vector<LineDraw> draws;
  for (const auto& line : lines) {
    const std::size_t n = line.points.size();
    if (n < 2 || line.colors.empty()) continue;
    const bool per_point = line.colors.size() == n;
    const auto emit = [&](std::size_t i) {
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
  return draws;
}

}  // namespace toptrace::render
