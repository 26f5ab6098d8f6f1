#pragma once
// A 3D figure as a vector page (PDF or SVG): each frame's lines (trace, grid, circles, arrow
// shafts) as paths, split into visible and hidden pieces by the renderer's own depth buffer of
// the PNG's frame (Renderer::last_depth), so what is hidden there is hidden here; its labels
// and screen texts as text in the embedded font, laid out glyph by glyph as the PNG's are; its
// shaded surfaces (cone, ellipsoid, sphere, arrow heads, ground) as one embedded raster drawn
// at a multiple of the PNG's pixels. The page is the PNG's size at kPointsPerPixel.
#include <string>
#include <vector>

#include "util/color.hpp"
#include "util/image.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::render {

// A PNG pixel on the page: 0.75 pt, i.e. the PNG at 96 pixels an inch (CSS's pixel).
inline constexpr double kPointsPerPixel = 0.75;
// The surfaces' raster: this many raster pixels a PNG pixel (384 dpi on the page).
inline constexpr int kSurfaceRasterScale = 4;

enum class VectorFormat { Pdf, Svg };

// One frame of a page at (x_px, y_px), PNG pixels from the page's top-left corner.
struct VectorPicture {
  viz::FrameScene scene;
  int width = 0;  // the frame's PNG pixels
  int height = 0;
  double x_px = 0;
  double y_px = 0;
  std::vector<float> depth;  // width × height window depths, rows top-down; empty: no lines hidden
  Image surfaces;            // surfaces_only(scene) at a multiple of width × height; empty: none
  bool labels = true;        // options::RenderOptions::labels
};

struct VectorPage {
  double width_px = 0;
  double height_px = 0;
  Color background{1.0f};
  bool transparent = false;
  std::vector<VectorPicture> pictures;
};

// The shaded part of `scene`: its meshes and arrow heads and the shadow, without lines, labels,
// charts or screen texts (what the raster of a vector page holds).
viz::FrameScene surfaces_only(const viz::FrameScene& scene);

// The lines of `picture` as the page draws them: for each polyline (arrow shafts first, then
// FrameScene::lines in order), its visible pieces grouped by colour and opacity, each group one
// path. Points: the polyline's own where they are visible, and one where a piece starts or ends.
struct VectorStroke {
  Color color;  // alpha: the line's times FrameScene::back_alpha on the far side (dim_back)
  float width_px = 1;
  std::vector<std::vector<glm::dvec2>> pieces;  // PNG pixels of the frame
};
std::vector<VectorStroke> vector_strokes(const VectorPicture& picture);

// The page's bytes: a PDF of one page, or an SVG, width_px × height_px × kPointsPerPixel points.
// Byte-reproducible (a fixed PDF date, the SVG's ids numbered per file). RuntimeError if Cairo
// fails.
std::string vector_page_bytes(const VectorPage& page, VectorFormat format);

}  // namespace toptrace::render
