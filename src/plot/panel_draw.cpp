#include "plot/panel_draw.hpp"

#include <plplot.h>

#include <cmath>
#include <string>
#include <vector>

#include "plot/axis_ticks.hpp"
#include "plot/legend.hpp"
#include "plot/marker_shapes.hpp"
#include "plot/styles.hpp"
#include "util/angles.hpp"

namespace toptrace::plot {
namespace {

constexpr double kMajorTickPt = 3.5;
constexpr double kMinorTickPt = 2.0;
constexpr double kGridWidthPt = 0.4;

// The panel's plot area as PLplot's viewport (millimetres from the page's lower-left corner).
void use_plot_viewport(const Layout& layout, const PanelLayout& pl) {
  const Rect& p = pl.map.plot;
  plsvpa(pt_to_mm(p.x0), pt_to_mm(p.x1), pt_to_mm(layout.height_pt - p.y1),
         pt_to_mm(layout.height_pt - p.y0));
  plwind(pl.map.x.min, pl.map.x.max, pl.map.y.min, pl.map.y.max);
}

// The whole page as the viewport, with the window extended so that axis coordinates land where
// they do in the plot area: markers and texts are then clipped at the page, not the plot.
void use_page_viewport(const Layout& layout, const PanelLayout& pl) {
  plsvpa(0.0, pt_to_mm(layout.width_pt), 0.0, pt_to_mm(layout.height_pt));
  plwind(pl.map.axis_x(0.0), pl.map.axis_x(layout.width_pt), pl.map.axis_y(layout.height_pt),
         pl.map.axis_y(0.0));
}

std::string box_options(const AxisLayout& a, bool y) {
  std::string opt = "bcst";                 // box edges, major and minor ticks
  if (a.numbered) opt += y ? "nov" : "no";  // labels through the callback; y ones horizontal
  if (a.log) opt += 'l';
  return opt;
}

void set_line(ColorTable& colors, const Color& color, double width_pt, Dash dash) {
  plcol0(colors.index(color));
  plwidth(width_pt);
  pllsty(plplot_line_style(dash));
}

// A polyline in axis space, broken at every non-finite point.
void draw_broken_line(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<PLFLT> run_x, run_y;
  auto flush = [&] {
    if (run_x.size() >= 2) plline(static_cast<PLINT>(run_x.size()), run_x.data(), run_y.data());
    run_x.clear();
    run_y.clear();
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      flush();
      continue;
    }
    run_x.push_back(x[i]);
    run_y.push_back(y[i]);
  }
  flush();
}

void draw_curves(ColorTable& colors, const Panel& panel, const PanelLayout& pl) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < panel.curves.size(); ++i) {
    const Curve& c = panel.curves[i];
    x.resize(c.x.size());
    y.resize(c.y.size());
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      x[k] = to_axis(c.x[k], pl.x.log);
      y[k] = to_axis(c.y[k], pl.y.log);
    }
    set_line(colors, curve_color(panel, i), c.style.width_pt, c.style.dash);
    draw_broken_line(x, y);
  }
}

void draw_ref_lines(ColorTable& colors, const Panel& panel, const PanelLayout& pl) {
  for (const RefLine& l : panel.lines) {
    const bool vertical = l.orientation == RefLine::Orientation::Vertical;
    const double a = to_axis(l.value, vertical ? pl.x.log : pl.y.log);
    if (!std::isfinite(a)) continue;
    set_line(colors, line_color(l), l.style.width_pt, l.style.dash);
    PLFLT x[2], y[2];
    if (vertical) {
      x[0] = x[1] = a, y[0] = pl.map.y.min, y[1] = pl.map.y.max;
    } else {
      y[0] = y[1] = a, x[0] = pl.map.x.min, x[1] = pl.map.x.max;
    }
    plline(2, x, y);
  }
}

// With the page viewport current.
void draw_markers(ColorTable& colors, const Figure& figure, const Panel& panel,
                  const PanelLayout& pl) {
  pllsty(1);
  for (const Marker& m : panel.markers) {
    const double cx = pl.map.page_x(to_axis(m.x, pl.x.log));
    const double cy = pl.map.page_y(to_axis(m.y, pl.y.log));
    if (!std::isfinite(cx) || !std::isfinite(cy)) continue;
    const MarkerOutline outline = marker_outline(m.shape, m.size_pt);
    for (const Polyline& s : outline.strokes) {
      std::vector<PLFLT> x(s.x.size()), y(s.y.size());
      for (std::size_t k = 0; k < s.x.size(); ++k) {
        x[k] = pl.map.axis_x(cx + s.x[k]);
        y[k] = pl.map.axis_y(cy + s.y[k]);
      }
      const auto n = static_cast<PLINT>(x.size());
      if (outline.fillable && (m.filled || figure.background.a > 0)) {
        plcol0(colors.index(m.filled ? m.color : figure.background));
        plfill(n - 1, x.data(), y.data());  // the closing vertex is implied
      }
      plcol0(colors.index(m.color));
      plwidth(outline.fillable ? (m.filled ? 0.3 : std::max(0.6, 0.15 * m.size_pt))
                               : std::max(0.7, 0.18 * m.size_pt));
      plline(n, x.data(), y.data());
    }
  }
}

// With the page viewport current.
void draw_texts(ColorTable& colors, const PanelLayout& pl) {
  const double sx = pl.map.x.span() / pl.map.plot.width();
  const double sy = pl.map.y.span() / pl.map.plot.height();
  for (const PlacedText& t : pl.texts) {
    const double a = t.angle_deg * kRadPerDeg;
    plschr(char_height_mm(t.font_pt), 1.0);
    plcol0(colors.index(t.color));
    // PLplot takes the text's direction in world units.
    plptex(pl.map.axis_x(t.x), pl.map.axis_y(t.y), std::cos(a) * sx, std::sin(a) * sy, t.just,
           t.text.c_str());
  }
}

void draw_axes(PlplotSession& session, ColorTable& colors, const Figure& figure,
               const Layout& layout, const PanelLayout& pl) {
  plcol0(colors.index(figure.foreground));
  plwidth(figure.axis_width_pt);
  pllsty(1);
  plschr(char_height_mm(layout.fonts.tick), 1.0);
  plsmaj(pt_to_mm(kMajorTickPt), 1.0);
  plsmin(pt_to_mm(kMinorTickPt), 1.0);
  {
    const TickLabelScope labels(session, pl.x, pl.y);
    plbox(box_options(pl.x, false).c_str(), pl.x.step, pl.x.minor, box_options(pl.y, true).c_str(),
          pl.y.step, pl.y.minor);
  }
  plschr(char_height_mm(layout.fonts.label), 1.0);
  if (!pl.x.title.empty()) plmtex("b", pl.x.title_disp, 0.5, 0.5, pl.x.title.c_str());
  if (!pl.y.title.empty()) plmtex("l", pl.y.title_disp, 0.5, 0.5, pl.y.title.c_str());
}

void draw_titles(const Panel& panel, const Layout& layout, const PanelLayout& pl) {
  if (!panel.title.empty()) {
    // plmtex's displacement is in character heights: the same line at a shrunk size.
    if (pl.title_scale != 1.0) plschr(char_height_mm(layout.fonts.label * pl.title_scale), 1.0);
    plmtex("t", pl.title_disp / pl.title_scale, 0.5, 0.5, pl.title.c_str());
    if (pl.title_scale != 1.0) plschr(char_height_mm(layout.fonts.label), 1.0);
  }
  if (!panel.tag.empty()) plmtex("t", pl.title_disp, pl.tag_pos, 0.0, pl.tag.c_str());
}

}  // namespace

void draw_panel(PlplotSession& session, ColorTable& colors, const Figure& figure,
                const Panel& panel, const Layout& layout, const PanelLayout& pl, Content content) {
  use_plot_viewport(layout, pl);
  if (panel.grid) {
    set_line(colors, kGridGrey, kGridWidthPt, Dash::Solid);
    const std::string x = pl.x.log ? "gl" : "g", y = pl.y.log ? "gl" : "g";
    plbox(x.c_str(), pl.x.step, pl.x.minor, y.c_str(), pl.y.step, pl.y.minor);
  }
  draw_ref_lines(colors, panel, pl);
  if (content == Content::Everything) {
    draw_curves(colors, panel, pl);
    use_page_viewport(layout, pl);
    draw_markers(colors, figure, panel, pl);
    use_plot_viewport(layout, pl);
  }
  draw_axes(session, colors, figure, layout, pl);
  plcol0(colors.index(figure.foreground));
  draw_titles(panel, layout, pl);
  use_page_viewport(layout, pl);
  draw_texts(colors, pl);
  use_plot_viewport(layout, pl);
  if (pl.legend.shown) draw_legend(session, colors, layout.fonts, pl.map, pl.legend);
}

}  // namespace toptrace::plot
