#include "render/screen_rects.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace toptrace::render {

namespace {

// Corners of each unit shape's local bounding box (see viz::Shape).
std::array<glm::dvec3, 8> local_corners(viz::Shape shape) {
  const double z0 = shape == viz::Shape::Sphere ? -1.0 : 0.0;
  const double z1 = shape == viz::Shape::Disk ? 0.0 : 1.0;
  std::array<glm::dvec3, 8> c;
  for (int i = 0; i < 8; ++i) c[i] = {i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? z1 : z0};
  return c;
}

bool touch(const PixelRect& a, const PixelRect& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

PixelRect unite(const PixelRect& a, const PixelRect& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

struct Bounds {
  bool behind = false;
  double x_lo = 1e300, y_lo = 1e300, x_hi = -1e300, y_hi = -1e300;  // window pixels
};

Bounds project_bounds(const viz::MeshInstance& m, const glm::dmat4& view_projection, int width,
                      int height) {
  const glm::dmat4 mvp = view_projection * m.transform;
  Bounds b;
  for (const auto& corner : local_corners(m.shape)) {
    const glm::dvec4 clip = mvp * glm::dvec4(corner, 1.0);
    if (clip.w <= 1e-9) {
      b.behind = true;
      return b;
    }
    const double x = (0.5 * clip.x / clip.w + 0.5) * width;
    const double y = (0.5 * clip.y / clip.w + 0.5) * height;
    b.x_lo = std::min(b.x_lo, x);
    b.x_hi = std::max(b.x_hi, x);
    b.y_lo = std::min(b.y_lo, y);
    b.y_hi = std::max(b.y_hi, y);
  }
  return b;
}

}  // namespace

double screen_extent_px(const viz::MeshInstance& mesh, const glm::dmat4& view_projection, int width,
                        int height) {
  const Bounds b = project_bounds(mesh, view_projection, width, height);
  return b.behind ? 1e9 : std::max(b.x_hi - b.x_lo, b.y_hi - b.y_lo);
}

MeshRects mesh_rects(std::span<const viz::MeshInstance> meshes, const glm::dmat4& view_projection,
                     int width, int height, int pad) {
  const PixelRect full{0, 0, width, height};
  const auto everything = [&] { return MeshRects{{full}, std::vector<int>(meshes.size(), 0)}; };
  std::vector<PixelRect> rects;
  std::vector<int> owner(meshes.size(), -1);
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const Bounds b = project_bounds(meshes[k], view_projection, width, height);
    if (b.behind) return everything();
    PixelRect r{
        static_cast<int>(std::floor(b.x_lo)) - pad, static_cast<int>(std::floor(b.y_lo)) - pad,
        static_cast<int>(std::ceil(b.x_hi)) + pad, static_cast<int>(std::ceil(b.y_hi)) + pad};
    r = {std::clamp(r.x0, 0, width), std::clamp(r.y0, 0, height), std::clamp(r.x1, 0, width),
         std::clamp(r.y1, 0, height)};
    if (r.area() > 0) {
      owner[k] = static_cast<int>(rects.size());
      rects.push_back(r);
    }
  }
  // Merge until no two touch (a handful of rectangles: quadratic is fine).
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < rects.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < rects.size() && !merged; ++j)
        if (touch(rects[i], rects[j])) {
          rects[i] = unite(rects[i], rects[j]);
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
          for (int& o : owner) {
            if (o == static_cast<int>(j))
              o = static_cast<int>(i);
            else if (o > static_cast<int>(j))
              --o;
          }
          merged = true;
        }
  }
  long covered = 0;
  for (const auto& r : rects) covered += r.area();
  if (covered > full.area() * 6 / 10) return everything();
  return {std::move(rects), std::move(owner)};
}

std::vector<PixelRect> split_rect(const PixelRect& rect, int max_w, int max_h) {
  const int w = rect.x1 - rect.x0, h = rect.y1 - rect.y0;
  if (w <= 0 || h <= 0) return {};
  const int nx = (w + max_w - 1) / max_w, ny = (h + max_h - 1) / max_h;
  // Tile i spans [i * w / n, (i + 1) * w / n): sizes differ by at most one pixel.
  const auto edge = [](int lo, int size, int n, int i) { return lo + size * i / n; };
  std::vector<PixelRect> tiles;
  tiles.reserve(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      tiles.push_back({edge(rect.x0, w, nx, i), edge(rect.y0, h, ny, j),
                       edge(rect.x0, w, nx, i + 1), edge(rect.y0, h, ny, j + 1)});
  return tiles;
}

TileAtlas pack_tiles(std::span<const PixelRect> tiles, int max_w, int max_h, int align) {
  const auto up = [align](int v) { return (v + align - 1) / align * align; };
  TileAtlas atlas;
  atlas.places.reserve(tiles.size());
  int x = 0, y = 0, shelf = 0;  // the current row's next free column, its bottom, its height
  TileBatch batch;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const int w = tiles[i].x1 - tiles[i].x0, h = tiles[i].y1 - tiles[i].y0;
    if (x > 0 && x + w > max_w) {  // next row
      y += shelf;
      x = shelf = 0;
    }
    if (batch.count > 0 && y + h > max_h) {  // next batch
      atlas.batches.push_back(batch);
      batch = TileBatch{.first = i, .count = 0, .width = 0, .height = 0};
      x = y = shelf = 0;
    }
    atlas.places.push_back({x, y});
    ++batch.count;
    batch.width = std::max(batch.width, x + w);
    batch.height = std::max(batch.height, y + h);
    x = up(x + w);
    shelf = std::max(shelf, up(h));
  }
  if (batch.count > 0) atlas.batches.push_back(batch);
  return atlas;
}

}  // namespace toptrace::render
