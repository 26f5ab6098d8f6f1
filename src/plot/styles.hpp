#pragma once
// The colours and patterns a figure's defaults resolve to (one place, so legend samples match).
#include <string>

#include "plot/figure.hpp"

namespace toptrace::plot {

inline constexpr Color kRefLineGrey = Color::rgb(0x555555);
inline constexpr Color kGridGrey = Color::rgb(0xDDDDDD);
inline constexpr Color kLegendFrameGrey = Color::rgb(0x999999);

// Curve i of a panel: its own colour, or the palette's next one (counting only the curves
// before it that have no colour of their own).
Color curve_color(const Panel& panel, std::size_t index);
inline Color line_color(const RefLine& l) {
  return l.style.color.value_or(kRefLineGrey);
}

// PLplot's predefined line style (pllsty) for a dash.
int plplot_line_style(Dash dash);

// The glyph standing for a marker in a legend.
std::string marker_glyph(MarkerShape shape, bool filled);

}  // namespace toptrace::plot
