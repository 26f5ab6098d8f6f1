#include "plot/layout.hpp"

#include <algorithm>
#include <cmath>

#include "plot/annotations.hpp"
#include "plot/axis_ticks.hpp"
#include "plot/legend.hpp"
#include "plot/markup.hpp"
#include "plot/plplot_session.hpp"
#include "util/error.hpp"

namespace toptrace::plot {
namespace {

constexpr int kMaxLayoutPasses = 8;

// Space around the parts, in units of the label font size.
constexpr double kPad = 0.35;        // to the page edge (each side of a panel's cell)
constexpr double kLabelGap = 0.35;   // tick labels to axis label
constexpr double kTitleGap = 0.45;   // top of the plot (or its tick labels) to the title
constexpr double kTitleSpace = 0.5;  // the tag to the title, at least
constexpr double kLegendGap = 0.8;   // plot to an outside legend
constexpr double kColumnGap = 0.6;   // between the cells of neighbouring panels
constexpr double kRowGap = 0.5;
// PLplot writes x tick labels centred 1.5 character heights below the axis, and y tick labels
// ('v': horizontal, right-justified) 0.5 character heights left of it.
constexpr double kXTickDisp = 1.5;
constexpr double kYTickDisp = 0.5;

// The measured texts of a panel that are not tick labels.
struct PanelTexts {
  TextBox xlabel, ylabel, title, tag;
};

// How far a panel's decorations reach beyond its plot area, and where its labels go (page
// points from the plot's edge to the label's reference point).
struct Margins {
  double left = 0, right = 0, top = 0, bottom = 0;
  double xlabel_centre = 0, ylabel_centre = 0, title_centre = 0;
  double legend_top = 0;  // an OutsideBelow legend's top, below the plot's bottom edge
};

Margins margins_of(const Panel& panel, const PanelLayout& pl, const PanelTexts& t,
                   const Fonts& fonts, double plot_w, double plot_h) {
  const double f = fonts.label, pad = kPad * f, tick_chr = char_height_pt(fonts.tick);
  Margins m;
  // Left: y tick labels, then the rotated y label (its descenders face the plot).
  double y_label_width = 0;
  for (const TextBox& b : pl.y.label_boxes) y_label_width = std::max(y_label_width, b.width);
  const double y_ticks = pl.y.numbered ? kYTickDisp * tick_chr + y_label_width : 0.0;
  m.left = y_ticks;
  if (!panel.y.label.empty()) {
    m.ylabel_centre = y_ticks + kLabelGap * f + t.ylabel.below;
    m.left = m.ylabel_centre + t.ylabel.above;
  }
  // Bottom: x tick labels, then the x label.
  // (Without numbers only the tick marks, which point inwards.)
  double x_ticks = pl.x.numbered ? kXTickDisp * tick_chr : 0.0;
  for (const TextBox& b : pl.x.label_boxes)
    x_ticks = std::max(x_ticks, kXTickDisp * tick_chr + b.below);
  m.bottom = x_ticks;
  if (!panel.x.label.empty()) {
    m.xlabel_centre = x_ticks + kLabelGap * f + t.xlabel.above;
    m.bottom = m.xlabel_centre + t.xlabel.below;
  }
  // x tick labels are centred on their ticks: the outer ones may reach past the plot's sides;
  // y tick labels likewise past its top and bottom.
  double over_left = 0, over_right = 0, over_top = 0, over_bottom = 0;
  for (std::size_t i = 0; i < pl.x.ticks.size(); ++i) {
    const double pos = (pl.x.ticks[i] - pl.x.range.min) / pl.x.range.span() * plot_w;
    const double half = 0.5 * pl.x.label_boxes[i].width;
    over_left = std::max(over_left, half - pos);
    over_right = std::max(over_right, half - (plot_w - pos));
  }
  for (std::size_t i = 0; i < pl.y.ticks.size(); ++i) {
    const double pos = (pl.y.ticks[i] - pl.y.range.min) / pl.y.range.span() * plot_h;
    over_top = std::max(over_top, pl.y.label_boxes[i].above - (plot_h - pos));
    over_bottom = std::max(over_bottom, pl.y.label_boxes[i].below - pos);
  }
  m.left = std::max(m.left, over_left) + pad;
  m.right = over_right + pad;
  m.bottom = std::max(m.bottom, over_bottom) + pad;
  m.top = over_top;
  if (!panel.title.empty() || !panel.tag.empty()) {
    m.title_centre = over_top + kTitleGap * f + std::max(t.title.below, t.tag.below);
    m.top = m.title_centre + std::max(t.title.above, t.tag.above);
  }
  m.top += pad;
  if (pl.legend.shown && pl.legend.outside == LegendPlace::OutsideRight)
    m.right = std::max(m.right, kLegendGap * fonts.legend + pl.legend.width_pt + pad);
  if (pl.legend.shown && pl.legend.outside == LegendPlace::OutsideBelow) {
    m.legend_top = m.bottom - pad + kLegendGap * fonts.legend;
    m.bottom = m.legend_top + pl.legend.height_pt + pad;
  }
  return m;
}

// Lays the grid out: every plot area of a column has the same left and right edges, every one
// of a row the same top and bottom, and all are the same size.
void place_grid(const Figure& f, const std::vector<Margins>& margins, const PixelGrid& pixels,
                Layout& layout) {
  const double col_gap = kColumnGap * layout.fonts.label, row_gap = kRowGap * layout.fonts.label;
  std::vector<double> left(f.cols, 0), right(f.cols, 0), top(f.rows, 0), bottom(f.rows, 0);
  for (std::size_t i = 0; i < margins.size(); ++i) {
    const int r = static_cast<int>(i) / f.cols, c = static_cast<int>(i) % f.cols;
    left[c] = std::max(left[c], margins[i].left);
    right[c] = std::max(right[c], margins[i].right);
    top[r] = std::max(top[r], margins[i].top);
    bottom[r] = std::max(bottom[r], margins[i].bottom);
  }
  double sum_w = 0, sum_h = 0;
  for (int c = 0; c < f.cols; ++c) sum_w += left[c] + right[c];
  for (int r = 0; r < f.rows; ++r) sum_h += top[r] + bottom[r];
  const double plot_w = (layout.width_pt - sum_w - (f.cols - 1) * col_gap) / f.cols;
  const double plot_h = (layout.height_pt - sum_h - (f.rows - 1) * row_gap) / f.rows;
  if (plot_w < 12.0 || plot_h < 12.0)
    throw InputError("figure: " + std::to_string(layout.width_pt) + " × " +
                     std::to_string(layout.height_pt) +
                     " pt is too small for its panels and labels (plot areas of " +
                     std::to_string(static_cast<int>(plot_w)) + " × " +
                     std::to_string(static_cast<int>(plot_h)) + " pt)");
  for (std::size_t i = 0; i < margins.size(); ++i) {
    const int r = static_cast<int>(i) / f.cols, c = static_cast<int>(i) % f.cols;
    double x = 0, y = 0;
    for (int k = 0; k < c; ++k) x += left[k] + plot_w + right[k] + col_gap;
    for (int k = 0; k < r; ++k) y += top[k] + plot_h + bottom[k] + row_gap;
    PanelLayout& pl = layout.panels[i];
    pl.cell = {x, y, x + left[c] + plot_w + right[c], y + top[r] + plot_h + bottom[r]};
    Rect& p = pl.map.plot;
    p = {x + left[c], y + top[r], x + left[c] + plot_w, y + top[r] + plot_h};
    if (pixels.sx > 0 && pixels.sy > 0) {
      // Frame lines on pixel centres: one sharp row or column instead of two grey ones.
      auto snap = [](double v, double s) { return (std::floor(v * s) + 0.5) / s; };
      p = {snap(p.x0, pixels.sx), snap(p.y0, pixels.sy), snap(p.x1, pixels.sx),
           snap(p.y1, pixels.sy)};
    }
  }
}

// True when neighbouring labels of the axis would touch at the panel's size.
bool crowded(const AxisLayout& a, double length_pt, double min_gap_pt, bool horizontal) {
  double prev_pos = 0, prev_half = 0;
  bool have = false;
  for (std::size_t i = 0; i < a.ticks.size(); ++i) {
    if (a.labels[i].empty()) continue;
    const double pos = (a.ticks[i] - a.range.min) / a.range.span() * length_pt;
    const TextBox& b = a.label_boxes[i];
    const double half = horizontal ? 0.5 * b.width : 0.5 * std::max(b.height(), 0.0);
    if (have && pos - prev_pos < prev_half + half + min_gap_pt) return true;
    prev_pos = pos, prev_half = half, have = true;
  }
  return false;
}

AxisLayout initial_axis(const Panel& panel, Direction d, const std::string& where) {
  const Axis& a = d == Direction::X ? panel.x : panel.y;
  AxisLayout axis;
  axis.range = axis_range(panel, d, where);
  // Automatic limits with a margin frame the data on round numbers.
  if (!a.log && !a.min && !a.max && a.margin > 0) axis.range = nice_range(axis.range);
  axis.log = a.log;
  axis.step = a.log ? 0.0 : bounded_tick_step(axis.range, a.tick_step);
  axis.minor = a.minor;
  axis.numbered = a.tick_labels;
  axis.title = to_plplot(a.label, where + ".label");
  return axis;
}

// The title centred over the plot at the label size, or smaller where it would reach the tag
// (at the cell's left) or past the cell's sides: it never overlaps the tag nor, since cells are
// apart, another panel's title.
void place_title(const Panel& p, const PanelTexts& t, const Fonts& fonts, const Margins& m,
                 PanelLayout& pl) {
  const double f = fonts.label, centre = 0.5 * (pl.map.plot.x0 + pl.map.plot.x1);
  const double y = pl.map.plot.y0 - m.title_centre;
  const double tag_x0 = pl.cell.x0 + kPad * f;
  if (!p.tag.empty()) pl.tag_box = {tag_x0, y - t.tag.above, tag_x0 + t.tag.width, y + t.tag.below};
  if (p.title.empty()) return;
  const double left = p.tag.empty() ? tag_x0 : pl.tag_box.x1 + kTitleSpace * f;
  const double half_room = std::max(0.0, std::min(centre - left, pl.cell.x1 - kPad * f - centre));
  const double half = 0.5 * t.title.width;
  if (half > half_room) pl.title_scale = half > 0 ? 0.99 * half_room / half : 1.0;
  const double s = pl.title_scale;
  pl.title_box = {centre - s * half, y - s * t.title.above, centre + s * half,
                  y + s * t.title.below};
}

}  // namespace

Layout compute_layout(const Figure& figure, PlplotSession& session, const PixelGrid& pixels) {
  Layout layout;
  layout.width_pt = static_cast<int>(std::lround(figure.width_pt));
  layout.height_pt = static_cast<int>(std::lround(figure.height_pt));
  layout.fonts = Fonts(figure.font_pt);
  const Fonts& fonts = layout.fonts;
  const TextMeasurer measure;

  std::vector<PanelTexts> texts;
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const Panel& p = figure.panels[i];
    const std::string where = "figure.panels[" + std::to_string(i) + "]";
    PanelLayout pl;
    pl.x = initial_axis(p, Direction::X, where + ".x");
    pl.y = initial_axis(p, Direction::Y, where + ".y");
    pl.map.x = pl.x.range;
    pl.map.y = pl.y.range;
    pl.title = to_plplot(p.title, where + ".title");
    const auto tag_runs = parse_markup("\\bf{" + p.tag + "}", where + ".tag");
    pl.tag = to_plplot(tag_runs);
    fill_tick_labels(session, Direction::X, measure, fonts.tick, pl.x);
    fill_tick_labels(session, Direction::Y, measure, fonts.tick, pl.y);
    pl.legend.entries = legend_entries(p);
    pl.legend.shown = p.legend.place != LegendPlace::None && !pl.legend.entries.empty();
    pl.legend.frame = p.legend.frame;
    if (p.legend.place == LegendPlace::OutsideRight || p.legend.place == LegendPlace::OutsideBelow)
      pl.legend.outside = p.legend.place;
    pl.legend.background =
        p.legend.background.value_or(figure.background.a < 1.0 ? kWhite : figure.background);
    if (pl.legend.shown)
      measure_legend(session, fonts, layout.width_pt, layout.height_pt, pl.legend);
    texts.push_back({measure.measure(p.x.label, fonts.label),
                     measure.measure(p.y.label, fonts.label), measure.measure(p.title, fonts.label),
                     measure.measure(tag_runs, fonts.label)});
    layout.panels.push_back(std::move(pl));
  }

  // Margins depend on the plot size (labels reaching past its ends) and the tick labels on the
  // margins (crowded ones are thinned): iterate until nothing changes. Then the texts and
  // legends are placed; a Free legend that finds no free place inside goes outside, and the
  // grid is made again with the room for it (a legend outside stays there).
  const bool wide = figure.width_pt > 2.0 * figure.height_pt;
  std::vector<Margins> margins(figure.panels.size());
  double plot_w = 0.6 * layout.width_pt / figure.cols,
         plot_h = 0.6 * layout.height_pt / figure.rows;
  // Each arrangement but the last moves at least one legend outside for good: at most
  // panels + 1 of them.
  for (std::size_t arrangement = 0; arrangement <= figure.panels.size(); ++arrangement) {
    for (int pass = 0; pass < kMaxLayoutPasses; ++pass) {
      for (std::size_t i = 0; i < figure.panels.size(); ++i)
        margins[i] =
            margins_of(figure.panels[i], layout.panels[i], texts[i], fonts, plot_w, plot_h);
      place_grid(figure, margins, pixels, layout);
      plot_w = layout.panels[0].map.plot.width();
      plot_h = layout.panels[0].map.plot.height();
      bool thinned = false;
      for (PanelLayout& pl : layout.panels) {
        if (crowded(pl.x, plot_w, 0.8 * fonts.tick, true) && thin_ticks(pl.x)) {
          fill_tick_labels(session, Direction::X, measure, fonts.tick, pl.x);
          thinned = true;
        }
        if (crowded(pl.y, plot_h, 0.4 * fonts.tick, false) && thin_ticks(pl.y)) {
          fill_tick_labels(session, Direction::Y, measure, fonts.tick, pl.y);
          thinned = true;
        }
      }
      if (!thinned && pass > 0) break;
    }
    // The margins of the final tick labels.
    for (std::size_t i = 0; i < figure.panels.size(); ++i)
      margins[i] = margins_of(figure.panels[i], layout.panels[i], texts[i], fonts, plot_w, plot_h);
    place_grid(figure, margins, pixels, layout);

    const double label_chr = char_height_pt(fonts.label);
    bool all_placed = true;
    for (std::size_t i = 0; i < figure.panels.size(); ++i) {
      const Panel& p = figure.panels[i];
      PanelLayout& pl = layout.panels[i];
      pl.x.title_disp = margins[i].xlabel_centre / label_chr;
      pl.y.title_disp = margins[i].ylabel_centre / label_chr;
      pl.title_disp = margins[i].title_centre / label_chr;
      pl.tag_pos = (pl.cell.x0 + kPad * fonts.label - pl.map.plot.x0) / pl.map.plot.width();
      pl.title_box = pl.tag_box = Rect{};
      pl.title_scale = 1.0;
      place_title(p, texts[i], fonts, margins[i], pl);
      pl.texts.clear();
      pl.legend.below_y = pl.map.plot.y1 + margins[i].legend_top;
      Obstacles obstacles = data_obstacles(p, pl.map, 1.5);
      place_texts(p, fonts, figure.foreground, measure, pl, obstacles);
      if (!place_legend(p, fonts, wide, pl, obstacles)) all_placed = false;
    }
    if (all_placed) break;
  }
  return layout;
}

}  // namespace toptrace::plot
