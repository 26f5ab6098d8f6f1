#pragma once
// A strip chart that grows with a video: each frame shows the curves up to time t and a cursor
// at t. The chart is drawn by PLplot twice, once: complete, and without its curves and markers.
// A frame is then the second image with the columns left of the cursor copied from the first
// (within each panel), plus the cursor: a few row copies instead of a PLplot render.
//
//   plot::RevealChart chart(figure, 420, 200, plot::kTransparent);
//   for (double t : frame_times) { chart.frame(t, inset); composite(inset, video_frame); }
//
// The x axis of every panel is the time axis (data units of its Axis x).
#include <vector>

#include "plot/figure.hpp"
#include "plot/mapping.hpp"
#include "util/image.hpp"

namespace toptrace::plot {

struct Cursor {
  Color color = Color::rgb(0xD00000);
  int width_px = 1;
};

class RevealChart {
 public:
  // Draws the figure as render_rgba(figure, width_px, height_px, background) does.
  RevealChart(const Figure& figure, int width_px, int height_px, const Color& background = kWhite,
              Cursor cursor = {});

  int width() const { return full_.width; }
  int height() const { return full_.height; }
  const PanelMapping& mapping(std::size_t panel) const { return maps_.at(panel); }
  std::size_t panel_count() const { return maps_.size(); }

  // The chart revealed up to x = t in every panel, with the cursor on the column containing t
  // (none where t is outside a panel's x range). `out` is resized if needed.
  void frame(double t, Image& out) const;
  Image frame(double t) const;

  const Image& full() const { return full_; }  // everything (equals render_rgba's image)
  const Image& base() const { return base_; }  // without curves and markers

 private:
  struct Region {
    int x0, y0, x1, y1;  // pixels that may differ between full_ and base_
  };
  Image full_, base_;
  std::vector<PanelMapping> maps_;
  std::vector<Region> regions_;
  Cursor cursor_;
};

}  // namespace toptrace::plot
