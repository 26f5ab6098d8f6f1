// [figure]'s plot keys (legend, xlim, ylim, width, dpi, font_size) on the 2D figures, and what
// was drawn, for figures.json.
#include <cmath>

#include "figures/plots_2d.hpp"

namespace toptrace::figures {
namespace {

plot::LegendPlace legend_place(scene::FigureLegend legend, bool wide) {
  switch (legend) {
    case scene::FigureLegend::Auto:
      return plot::LegendPlace::Free;
    case scene::FigureLegend::Outside:
      return wide ? plot::LegendPlace::OutsideBelow : plot::LegendPlace::OutsideRight;
    case scene::FigureLegend::None:
      return plot::LegendPlace::None;
    case scene::FigureLegend::UpperLeft:
      return plot::LegendPlace::TopLeft;
    case scene::FigureLegend::UpperRight:
      return plot::LegendPlace::TopRight;
    case scene::FigureLegend::LowerLeft:
      return plot::LegendPlace::BottomLeft;
    case scene::FigureLegend::LowerRight:
      return plot::LegendPlace::BottomRight;
  }
  return plot::LegendPlace::Free;
}

void set_limits(const std::vector<scene::AxisLimits>& limits, std::size_t panel, plot::Axis& axis) {
  if (limits.empty()) return;
  const scene::AxisLimits& l = limits.size() == 1 ? limits[0] : limits.at(panel);
  axis.min = l.lo;
  axis.max = l.hi;
}

}  // namespace

void apply_plot_keys(const scene::FigureDef& def, plot::Figure& figure) {
  if (def.width_pt) {
    const double scale = *def.width_pt / figure.width_pt;
    figure.width_pt = std::round(*def.width_pt);
    figure.height_pt = std::max(1.0, std::round(figure.height_pt * scale));
  }
  if (def.font_pt) figure.font_pt = *def.font_pt;
  const bool wide = figure.width_pt > 2.0 * figure.height_pt;
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    plot::Panel& p = figure.panels[i];
    if (def.legend && p.legend.place != plot::LegendPlace::None)
      p.legend.place = legend_place(*def.legend, wide);
    set_limits(def.xlim, i, p.x);
    set_limits(def.ylim, i, p.y);
  }
}

plot::WriteOptions plot_write_options(const scene::FigureDef& def,
                                      const std::filesystem::path& dir) {
  plot::WriteOptions options;
  options.dpi = def.dpi.value_or(options.dpi);
  options.confined_to = dir;
  return options;
}

void record_drawn(const plot::Figure& figure, const plot::WriteOptions& options,
                  std::vector<PlotAxes>& axes) {
  const std::vector<plot::DrawnPanel> drawn = plot::drawn_panels(figure, options.dpi);
  for (std::size_t i = 0; i < axes.size() && i < drawn.size(); ++i) {
    const plot::DrawnPanel& d = drawn[i];
    PlotAxes& a = axes[i];
    a.plot_area_px = {d.left_px, d.top_px, d.right_px, d.bottom_px};
    a.x_range = {d.x_min, d.x_max};
    a.y_range = {d.y_min, d.y_max};
    if (d.legend_shown)
      a.legend_px = std::array<double, 4>{d.legend_left_px, d.legend_top_px, d.legend_right_px,
                                          d.legend_bottom_px};
    else
      a.legend_px.reset();
  }
}

}  // namespace toptrace::figures
