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
// the multisampled buffer needs to be only one tile large.
std::vector<PixelRect> split_rect(const PixelRect& rect, int max_w, int max_h);

}  // namespace toptrace::render
