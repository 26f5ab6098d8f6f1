// Rectangles are cut into tiles (split_rect), the tiles placed side by side in the multisampled
// buffer in batches (pack_tiles), each drawn with a shifted viewport and resolved to its place. A
// sphere spanning several tiles, or several batches, must come out where the single-sample render
// puts it, with no seams, and the buffer's growth must not change what smaller frames look like.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>

#include "render/renderer.hpp"
#include "render/screen_rects.hpp"
#include "viz/build_frame.hpp"

namespace toptrace::render {
namespace {

constexpr int kTilesW = 1280, kTilesH = 720;

TEST(SplitRect, TilesCoverTheRectangleExactlyAndRespectTheLimit) {
  const PixelRect r{37, 11, 37 + 1100, 11 + 513};
  const auto tiles = split_rect(r, 512, 512);
  ASSERT_EQ(tiles.size(), 3u * 2u);  // ceil(1100 / 512) × ceil(513 / 512)
  long area = 0;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const auto& t = tiles[i];
    EXPECT_LE(t.x1 - t.x0, 512);
    EXPECT_LE(t.y1 - t.y0, 512);
    EXPECT_GE(t.x0, r.x0);
    EXPECT_LE(t.x1, r.x1);
    EXPECT_GE(t.y0, r.y0);
    EXPECT_LE(t.y1, r.y1);
    area += t.area();
    for (std::size_t j = i + 1; j < tiles.size(); ++j) {
      const auto& u = tiles[j];
      EXPECT_FALSE(t.x0 < u.x1 && u.x0 < t.x1 && t.y0 < u.y1 && u.y0 < t.y1) << i << " " << j;
    }
  }
  EXPECT_EQ(area, r.area());  // disjoint and inside, so they cover it
  EXPECT_EQ(split_rect({5, 5, 5, 9}, 512, 512).size(), 0u);
  EXPECT_EQ(split_rect({0, 0, 512, 512}, 512, 512).size(), 1u);
}

bool overlap(const PixelRect& a, const PixelRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

TEST(PackTiles, PlacesEveryTileInsideItsBatchAlignedAndApart) {
  // Tiles as split_rect makes them (a 4K cone's four, then small arrow heads), and twelve of
  // the largest, which need several batches.
  std::vector<PixelRect> tiles = split_rect({1513, 666, 1513 + 685, 666 + 715}, 512, 512);
  for (const PixelRect& t : split_rect({0, 0, 2000, 1500}, 512, 512)) tiles.push_back(t);
  tiles.push_back({1293, 586, 1293 + 92, 586 + 88});
  tiles.push_back({2659, 695, 2659 + 89, 695 + 80});
  const TileAtlas atlas = pack_tiles(tiles, 1024, 1024, 2);
  ASSERT_EQ(atlas.places.size(), tiles.size());
  ASSERT_GT(atlas.batches.size(), 1u);
  std::size_t next = 0;
  for (const TileBatch& b : atlas.batches) {
    EXPECT_EQ(b.first, next);  // batches take the tiles in order, each once
    ASSERT_GT(b.count, 0u);
    next = b.first + b.count;
    EXPECT_LE(b.width, 1024);
    EXPECT_LE(b.height, 1024);
    int width = 0, height = 0;
    for (std::size_t i = b.first; i < next; ++i) {
      const TilePlace at = atlas.places[i];
      const PixelRect placed{at.x, at.y, at.x + tiles[i].x1 - tiles[i].x0,
                             at.y + tiles[i].y1 - tiles[i].y0};
      EXPECT_EQ(at.x % 2, 0);
      EXPECT_EQ(at.y % 2, 0);
      EXPECT_GE(at.x, 0);
      EXPECT_GE(at.y, 0);
      width = std::max(width, placed.x1);
      height = std::max(height, placed.y1);
      for (std::size_t j = b.first; j < i; ++j) {
        const TilePlace o = atlas.places[j];
        EXPECT_FALSE(overlap(
            placed, {o.x, o.y, o.x + tiles[j].x1 - tiles[j].x0, o.y + tiles[j].y1 - tiles[j].y0}))
            << i << " " << j;
      }
    }
    EXPECT_EQ(b.width, width);
    EXPECT_EQ(b.height, height);
  }
  EXPECT_EQ(next, tiles.size());
  // The four cone tiles (~343 × 358) and the small ones share one batch: one clear a frame.
  const std::vector<PixelRect> cone(tiles.begin(), tiles.begin() + 4);
  EXPECT_EQ(pack_tiles(cone, 1024, 1024, 2).batches.size(), 1u);
  EXPECT_TRUE(pack_tiles({}, 1024, 1024, 2).batches.empty());
}

// A sphere of four flat sector colours filling most of the image height (scale 1.2): its
// rectangle is larger than one tile, and sector edges cross the tile seams. At scale 2.5 it
// covers the whole image, whose tiles need two batches.
viz::FrameScene big_sphere(double scale = 1.2) {
  viz::FrameScene f;
  viz::MeshInstance m;
  m.shape = viz::Shape::Sphere;
  m.transform = glm::scale(glm::dmat4(1.0), glm::dvec3(scale));
  m.lit = false;
  m.sectors = 4;
  m.sector_colors = {{0.8f, 0.1f, 0.1f, 1.0f},
                     {0.1f, 0.6f, 0.1f, 1.0f},
                     {0.1f, 0.2f, 0.8f, 1.0f},
                     {0.9f, 0.8f, 0.1f, 1.0f}};
  m.transform = glm::rotate(m.transform, 1.0, glm::dvec3(1, 0, 0));  // sector edges slant
  f.meshes.push_back(m);
  return f;
}

Image render(const viz::FrameScene& f, int msaa) {
  options::RenderOptions ro;
  ro.width = kTilesW;
  ro.height = kTilesH;
  ro.msaa = msaa;
  ro.labels = false;
  return Renderer(ro).render(f);
}

int max_channel_difference(const Image& a, const Image& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]));
  return d;
}

// Fully covered pixels are shaded once at their centre either way: the same colour. Only pixels
// on the silhouette or on a sector edge (partly covered, or split between sectors) may differ; a
// tile drawn or resolved at the wrong place would differ over a large area.
void expect_multisampled_matches_single_sample(const viz::FrameScene& f, double edge_px) {
  const Image single = render(f, 1), multi = render(f, 4);
  long differing = 0, changed_colour = 0;
  for (int y = 0; y < kTilesH; ++y)
    for (int x = 0; x < kTilesW; ++x) {
      const int d = max_channel_difference(single, multi, x, y);
      differing += d > 2;
      changed_colour += d > 200;
    }
  EXPECT_LT(differing, static_cast<long>(edge_px)) << differing;
  EXPECT_LT(changed_colour, 50) << "an edge moves by a fraction of a pixel, not a whole one";
}

TEST(RenderTiles, SphereSpanningSeveralTilesMatchesTheSingleSampleRenderAwayFromEdges) {
  const viz::FrameScene f = big_sphere();
  const auto [rects, owner] =
      mesh_rects(f.meshes, f.camera.view_projection(kTilesW, kTilesH), kTilesW, kTilesH);
  ASSERT_EQ(rects.size(), 1u);
  ASSERT_GT(split_rect(rects[0], 512, 512).size(), 1u) << "the test needs several tiles";
  const double radius_px = 0.5 * (rects[0].x1 - rects[0].x0);
  // The silhouette (2π r) and four sector edges across the sphere (each ~2 r), 1 pixel wide.
  expect_multisampled_matches_single_sample(f, 2 * 3.2 * radius_px + 4 * 2 * radius_px);
}

TEST(RenderTiles, SphereSpanningSeveralBatchesMatchesTheSingleSampleRender) {
  const viz::FrameScene f = big_sphere(2.5);
  const auto [rects, owner] =
      mesh_rects(f.meshes, f.camera.view_projection(kTilesW, kTilesH), kTilesW, kTilesH);
  ASSERT_EQ(rects.size(), 1u);
  const auto tiles = split_rect(rects[0], 512, 512);
  ASSERT_GT(pack_tiles(tiles, 1024, 1024, 2).batches.size(), 1u) << "the test needs 2 batches";
  // Sector edges across the whole image, no silhouette inside it.
  expect_multisampled_matches_single_sample(f, 4 * 2.0 * (kTilesW + kTilesH));
}

TEST(RenderTiles, GrowingTheTileBufferLeavesSmallerFramesUnchanged) {
  options::RenderOptions ro;
  ro.width = kTilesW;
  ro.height = kTilesH;
  ro.labels = false;  // as render() below
  Renderer r(ro);
  const viz::FrameScene small = viz::build_frame(glm::dmat3(1.0), {0, 0, 1}, {}, {});
  const Image before = r.render(small);
  const Image big = r.render(big_sphere());
  EXPECT_NE(before.rgba, big.rgba);
  const Image after = r.render(small);
  EXPECT_EQ(before.rgba, after.rgba);
  // And a fresh renderer, whose buffer has not grown yet, draws the same picture.
  EXPECT_EQ(before.rgba, render(small, 4).rgba);
}

}  // namespace
}  // namespace toptrace::render
