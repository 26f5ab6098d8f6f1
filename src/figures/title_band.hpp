#pragma once
// Where a 3D panel's title and tag go in the band above it: the tag (a), (b), … at the left, the
// title centred, never over the tag nor past the panel's sides (so never over its neighbours'):
// a title too wide for one line is wrapped at a space into two, and shrunk if it still does not
// fit, at any panel width. Text is measured by the plot layer (plot/text_measure.hpp: cairo's
// extents of DejaVu Sans).
#include <string>
#include <vector>

namespace toptrace::figures {

struct BandBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // px, in the band, y down
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

struct TitleBandLayout {
  double title_size_px = 0;  // the title's font size (the tag's is 1.05 label sizes)
  double tag_size_px = 0;
  std::vector<std::string> lines;   // the title's lines, each centred, top to bottom
  std::vector<BandBox> line_boxes;  // where each line's text lies
  std::string tag;                  // "(a)", or empty
  BandBox tag_box;                  // where the tag lies (empty without one)
  int height_px = 0;                // the band's height: even, enough for every line
};

// `label_size_px`: the scene's [view.style].label_size. `most_title_size_px` > 0: the title no
// larger than that (the panels of one sheet share the smallest).
TitleBandLayout layout_title_band(const std::string& title, const std::string& tag, int width_px,
                                  double label_size_px, double most_title_size_px = 0);

// The band's height for `lines` lines of a title of `title_size_px`.
int title_band_height(std::size_t lines, double title_size_px, double label_size_px);

}  // namespace toptrace::figures
