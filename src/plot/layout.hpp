#pragma once
// Where everything of a figure goes, in page points: computed once per figure (PLplot places
// the ticks and sizes the legends; the rest is measured text and geometry), then drawn as it
// is into every output, so PNG, PDF and SVG share one geometry.
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "plot/geometry.hpp"
#include "plot/ranges.hpp"
#include "plot/text_measure.hpp"
#include "plot/tick_format.hpp"

namespace toptrace::plot {

class PlplotSession;

// Font sizes of the parts of a figure, in points.
struct Fonts {
  double label = 9.0;   // axis labels, title, tag, notes
  double tick = 8.1;    // tick labels
  double legend = 8.1;  // legend text
  explicit Fonts(double font_pt = 9.0)
      : label(font_pt), tick(0.9 * font_pt), legend(0.9 * font_pt) {}
};

struct AxisLayout {
  Range range;  // axis space (log10 on a log axis)
  bool log = false;
  double step = 0.0;  // passed to plbox: 0 lets PLplot choose
  int minor = 0;
  TickFormat format;
  int label_every = 1;               // log axes: label every n-th decade
  bool numbered = true;              // tick labels drawn at all
  std::vector<double> ticks;         // the major ticks PLplot labels, axis space
  std::vector<std::string> labels;   // their markup ("" where left unlabelled)
  std::vector<TextBox> label_boxes;  // their sizes
  std::string title;                 // the axis label, PLplot escapes
  double title_disp = 0.0;           // plmtex offset, character heights of Fonts::label
};

// Axis space ↔ page points for one panel.
struct PageMap {
  Rect plot;
  Range x, y;
  double page_x(double ax) const { return plot.x0 + (ax - x.min) / x.span() * plot.width(); }
  double page_y(double ay) const { return plot.y1 - (ay - y.min) / y.span() * plot.height(); }
  double axis_x(double px) const { return x.min + (px - plot.x0) / plot.width() * x.span(); }
  double axis_y(double py) const { return y.min + (plot.y1 - py) / plot.height() * y.span(); }
};

// A string PLplot draws with plptex at a page point: its left end (just 0), middle (0.5) or
// right end (1) there, vertically centred.
struct PlacedText {
  double x = 0.0, y = 0.0;
  double just = 0.0;
  double angle_deg = 0.0;
  std::string text;  // PLplot escapes
  double font_pt = 9.0;
  Color color = kBlack;
  Rect box;  // its ink, for collision tests
};

struct LegendEntry {
  std::string text;  // PLplot escapes
  bool line = false;
  Color line_color = kBlack;
  double line_width_pt = 1.0;
  Dash dash = Dash::Solid;
  bool symbol = false;
  Color symbol_color = kBlack;
  std::string symbol_glyph;  // UTF-8, e.g. "●"
  double symbol_scale = 1.0;
};

struct LegendLayout {
  bool shown = false;
  std::vector<LegendEntry> entries;
  double width_pt = 0.0, height_pt = 0.0;  // as PLplot measured it
  Rect rect;                               // where it goes
  Color background = kWhite;
  bool frame = true;
  // OutsideRight or OutsideBelow where it is drawn outside the plot (asked for, or a Free legend
  // that found no free place inside); None inside.
  LegendPlace outside = LegendPlace::None;
  double below_y = 0.0;  // OutsideBelow: the top of the legend, page points
};

struct PanelLayout {
  Rect cell;  // the panel's share of the page
  PageMap map;
  AxisLayout x, y;
  std::string title, tag;  // PLplot escapes
  double title_disp = 0.0;
  double tag_pos = 0.0;           // plmtex position along the top edge (negative: left of the plot)
  double title_scale = 1.0;       // × the label font: shrunk where the title would reach the tag
                                  // or leave its cell (so never another panel's title)
  Rect title_box, tag_box;        // where they are drawn (empty when there is none)
  std::vector<PlacedText> texts;  // ref line labels, marker labels, notes
  LegendLayout legend;
};

struct Layout {
  int width_pt = 0, height_pt = 0;
  Fonts fonts;
  std::vector<PanelLayout> panels;
};

// Pixels per point of a raster target; plot frames are snapped to pixel centres when set.
struct PixelGrid {
  double sx = 0.0, sy = 0.0;  // 0: no snapping (vector output, or one layout for several dpi)
};

// Lays out a validated figure (validate.hpp); PLplot's part runs in `session`, a scratch page of
// the figure's size. InputError when the figure is too small for its labels.
Layout compute_layout(const Figure& figure, PlplotSession& session, const PixelGrid& pixels = {});

}  // namespace toptrace::plot
