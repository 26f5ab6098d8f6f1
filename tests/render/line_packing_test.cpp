// pack_lines: the record layout the line shader reads (prev = r[i], cur = r[i+2], next = r[i+4]).
#include "render/line_packing.hpp"

#include <gtest/gtest.h>

namespace toptrace::render {
namespace {

viz::Polyline line(std::initializer_list<glm::vec3> points, bool closed) {
  viz::Polyline l;
  l.points = points;
  l.colors = {Color(1.0f, 0.5f, 0.0f, 1.0f)};
  l.closed = closed;
  l.width_px = 3.0f;
  return l;
}

TEST(LinePacking, OpenLinePadsWithItsEndsAndEveryReadStaysInside) {
  const std::vector<viz::Polyline> lines{line({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, false)};
  std::vector<LineVertex> r;
  const auto draws = pack_lines(lines, r);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].first, 0);
  EXPECT_EQ(draws[0].vertex_count, 6);
  EXPECT_FLOAT_EQ(draws[0].half_width_px, 1.5f);
  ASSERT_EQ(r.size(), 10u);  // (1 + 3 + 1) points × 2 sides
  for (int i = 0; i < draws[0].vertex_count; ++i) {
    const int v = draws[0].first + i;
    ASSERT_LT(v + 4, static_cast<int>(r.size()));
    EXPECT_FLOAT_EQ(r[v + 2].position.x, static_cast<float>(i / 2));  // cur
    EXPECT_FLOAT_EQ(r[v + 2].side, i % 2 == 0 ? -1.0f : 1.0f);
  }
  EXPECT_FLOAT_EQ(r[0].position.x, 0.0f);  // prev of the first point is itself
  EXPECT_FLOAT_EQ(r[9].position.x, 2.0f);  // next of the last point is itself
  EXPECT_EQ(r[4].color[0], 255);
  EXPECT_EQ(r[4].color[1], 128);
}

TEST(LinePacking, ClosedLineWrapsAroundAndSecondLineFollows) {
  const std::vector<viz::Polyline> lines{line({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, true),
                                         line({{5, 5, 5}}, false),  // too short: skipped
                                         line({{7, 0, 0}, {8, 0, 0}}, false)};
  std::vector<LineVertex> r;
  const auto draws = pack_lines(lines, r);
  ASSERT_EQ(draws.size(), 2u);
  EXPECT_EQ(draws[0].vertex_count, 8);                          // p0 p1 p2 p0
  EXPECT_FLOAT_EQ(r[0].position.y, 1.0f);                       // prev of p0 is p2
  EXPECT_FLOAT_EQ(r[draws[0].first + 7 + 2].position.x, 0.0f);  // closes on p0
  EXPECT_FLOAT_EQ(r[draws[0].first + 7 + 4].position.x, 1.0f);  // next after is p1
  EXPECT_EQ(draws[1].first, 12);
  EXPECT_FLOAT_EQ(r[draws[1].first + 2].position.x, 7.0f);
}

}  // namespace
}  // namespace toptrace::render

namespace toptrace::render {
namespace {

TEST(LinePacking, ThinningDropsPointsCloserThanTheLimitAndKeepsEnds) {
  // Points 0.1 px apart on screen with an identity projection over a 20 × 20 image
  // (clip x ∈ [−1, 1] ↦ ±10 px): 0.01 in clip units is 0.1 px.
  viz::Polyline l;
  for (int i = 0; i <= 100; ++i) l.points.emplace_back(-0.5f + 0.01f * i, 0.0f, 0.0f);
  l.colors = {Color(1.0f)};
  const std::vector<viz::Polyline> lines{l};
  const Thinning thinning{glm::dmat4(1.0), 20, 20, 1.5};
  std::vector<LineVertex> r;
  std::vector<LineDraw> draws;
  append_lines(lines, r, draws, &thinning);
  ASSERT_EQ(draws.size(), 1u);
  const int kept = draws[0].vertex_count / 2;
  // 10 px of line at ≥ 1.5 px spacing: ⌊10 / 1.5⌋ interior steps plus both ends.
  EXPECT_GE(kept, 7);
  EXPECT_LE(kept, 9);
  EXPECT_FLOAT_EQ(r[2].position.x, -0.5f);                     // first point kept
  EXPECT_FLOAT_EQ(r[draws[0].vertex_count].position.x, 0.5f);  // last point kept
  for (int i = 0; i + 2 < kept; ++i) {
    const float gap = r[2 + 2 * (i + 1)].position.x - r[2 + 2 * i].position.x;
    EXPECT_GE(gap, 0.15f - 1e-5f) << i;  // ≥ 1.5 px apart, except possibly before the end
  }
}

}  // namespace
}  // namespace toptrace::render
