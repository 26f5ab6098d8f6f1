#pragma once
// Where on screen the meshes are: the renderer multisamples only these rectangles (the lines
// carry their own anti-aliasing), which is most of what makes 4× MSAA affordable on llvmpipe.
#include <glm/mat4x4.hpp>
#include <span>
#include <vector>

#include "viz/frame_scene.hpp"

namespace toptrace::render {

// Half-open pixel rectangle [x0, x1) × [y0, y1) in GL window coordinates (origin bottom-left).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  long area() const { return static_cast<long>(x1 - x0) * (y1 - y0); }
};

// The larger side, in pixels, of the rectangle bounding a mesh on screen (1e9 when it reaches
// behind the camera): picks its level of detail.
double screen_extent_px(const viz::MeshInstance& mesh, const glm::dmat4& view_projection, int width,
                        int height);

// Disjoint rectangles covering the meshes' projections, and for each mesh the rectangle that
// holds it (−1: off screen), so each mesh is drawn once, inside its own rectangle.
struct MeshRects {
  std::vector<PixelRect> rects;
  std::vector<int> owner;  // one per mesh
};

// Bounding rectangles of the meshes' projections, padded by `pad` pixels, clamped to the image
// and merged where they touch. A mesh reaching behind the camera covers the whole image; when
// the rectangles cover most of the image, one full-image rectangle holds everything.
MeshRects mesh_rects(std::span<const viz::MeshInstance> meshes, const glm::dmat4& view_projection,
                     int width, int height, int pad = 3);

// `rect` cut into a grid of equal-as-possible tiles no larger than max_w × max_h, row by row:
// the multisampled buffer stays bounded whatever the rectangle.
std::vector<PixelRect> split_rect(const PixelRect& rect, int max_w, int max_h);

// Where each tile is drawn in the multisampled buffer: tiles side by side in rows ("shelves") of
// at most max_w pixels, rows stacked up to max_h; a tile that no longer fits starts a new batch,
// which the renderer draws and resolves before it clears the buffer for the next. Clearing the
// whole buffer once per batch is llvmpipe's fast path: a scissored clear per tile cost ~3× as
// much per pixel, ~13 ms a 4K frame. Positions are multiples of `align` (their pixels then meet
// the rasteriser exactly as in the image). Every tile must fit max_w × max_h.
struct TilePlace {
  int x = 0, y = 0;  // lower-left corner in the multisampled buffer
};
struct TileBatch {
  std::size_t first = 0, count = 0;  // tiles [first, first + count)
  int width = 0, height = 0;         // the part of the buffer they use
};
struct TileAtlas {
  std::vector<TilePlace> places;  // one per tile
  std::vector<TileBatch> batches;
};
TileAtlas pack_tiles(std::span<const PixelRect> tiles, int max_w, int max_h, int align);

}  // namespace toptrace::render
