#pragma once
// Polylines as vertex records for the screen-space line shader (CPU side, no GL).
//
// Each point is written twice (sides −1 and +1) and the shader reads three records at once:
// prev = r[i], cur = r[i + 2], next = r[i + 4]. A polyline's records therefore carry one padding
// point before and after (the point itself for open ends, the wrapped neighbour for closed
// lines), and it is drawn as a triangle strip of `vertex_count` vertices from `first`.
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "viz/frame_scene.hpp"

namespace toptrace::render {

struct LineVertex {
  glm::vec3 position;     // world
  std::uint8_t color[4];  // straight RGBA8
  float side;             // −1 or +1 across the line
};
static_assert(sizeof(LineVertex) == 20);

struct LineDraw {
  std::int32_t first = 0;         // first strip vertex (record index of the leading padding)
  std::int32_t vertex_count = 0;  // 2 per drawn point
  float half_width_px = 0.5f;
  bool dim_back = false;
};

// Screen-space thinning: a point closer than `min_px` pixels on screen to the last point kept is
// dropped (ends are always kept). Fewer, longer segments draw much faster on llvmpipe, whose
// cost is per triangle here, and a deviation under a pixel or two is invisible under a line a
// few pixels wide. Without a Thinning every point is kept.
struct Thinning {
  glm::dmat4 view_projection{1.0};
  int width = 0;   // pixels
  int height = 0;  // pixels
  double min_px = 1.5;
};

// Appends every polyline with ≥ 2 points (after thinning) to `records` and its draw to `draws`.
void append_lines(std::span<const viz::Polyline> lines, std::vector<LineVertex>& records,
                  std::vector<LineDraw>& draws, const Thinning* thinning = nullptr);

// The same into a cleared `records`, returning the draws.
std::vector<LineDraw> pack_lines(std::span<const viz::Polyline> lines,
                                 std::vector<LineVertex>& records);

}  // namespace toptrace::render
