#include "plot/styles.hpp"

namespace toptrace::plot {

Color curve_color(const Panel& panel, std::size_t index) {
  const Curve& c = panel.curves.at(index);
  if (c.style.color) return *c.style.color;
  std::size_t automatic = 0;
  for (std::size_t i = 0; i < index; ++i)
    if (!panel.curves[i].style.color) ++automatic;
  return palette(automatic);
}

int plplot_line_style(Dash dash) {
  switch (dash) {
    case Dash::Solid:
      return 1;
    case Dash::Dashed:
      return 2;
    case Dash::LongDashed:
      return 3;
    case Dash::DashDot:
      return 5;
  }
  return 1;
}

std::string marker_glyph(MarkerShape shape, bool filled) {
  switch (shape) {
    case MarkerShape::Circle:
      return filled ? "\u25CF" : "\u25CB";
    case MarkerShape::Square:
      return filled ? "\u25A0" : "\u25A1";
    case MarkerShape::Diamond:
      return filled ? "\u25C6" : "\u25C7";
    case MarkerShape::TriangleUp:
      return filled ? "\u25B2" : "\u25B3";
    case MarkerShape::TriangleDown:
      return filled ? "\u25BC" : "\u25BD";
    case MarkerShape::Cross:
      return "\u00D7";
    case MarkerShape::Plus:
      return "+";
  }
  return "\u25CF";
}

}  // namespace toptrace::plot
