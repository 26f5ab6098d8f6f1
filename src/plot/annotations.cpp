#include "plot/annotations.hpp"

#include <cmath>
#include <limits>

#include "plot/markup.hpp"
#include "plot/styles.hpp"

namespace toptrace::plot {
namespace {

PlacedText make_text(double x, double y, double just, const std::string& markup, double font_pt,
                     const Color& color, const TextMeasurer& measure) {
  const auto runs = parse_markup(markup, "text");
  const TextBox b = measure.measure(runs, font_pt);
  PlacedText t;
  t.x = x;
  t.y = y;
  t.just = just;
  t.text = to_plplot(runs);
  t.font_pt = font_pt;
  t.color = color;
  t.box = {x - just * b.width, y - b.above, x + (1.0 - just) * b.width, y + b.below};
  return t;
}

// Moves a text (and its box) by (dx, dy).
void shift(PlacedText& t, double dx, double dy) {
  t.x += dx, t.y += dy;
  t.box = {t.box.x0 + dx, t.box.y0 + dy, t.box.x1 + dx, t.box.y1 + dy};
}

void place_line_label(const RefLine& l, const PanelLayout& layout, const Fonts& fonts,
                      const TextMeasurer& measure, std::vector<PlacedText>& out) {
  const PageMap& m = layout.map;
  const Rect& p = m.plot;
  const bool vertical = l.orientation == RefLine::Orientation::Vertical;
  const double a = to_axis(l.value, vertical ? layout.x.log : layout.y.log);
  if (!std::isfinite(a)) return;
  const double gap = 0.3 * fonts.legend;
  const Color color = line_color(l);
  if (vertical) {
    const double x = m.page_x(a);
    PlacedText t = make_text(x + gap, 0.0, 0.0, l.label, fonts.legend, color, measure);
    // label_at 1 puts the text's top at the plot's top, 0 its bottom at the bottom.
    const double h = t.box.height(),
                 top = p.y0 + gap + (1.0 - l.label_at) * (p.height() - h - 2 * gap);
    shift(t, 0.0, top - t.box.y0);
    if (t.box.x1 > p.x1 - gap) {  // no room on the right: the left side
      t = make_text(x - gap, t.y, 1.0, l.label, fonts.legend, color, measure);
    }
    out.push_back(t);
  } else {
    const double y = m.page_y(a);
    const double x = p.x0 + gap + l.label_at * (p.width() - 2 * gap);
    PlacedText t = make_text(x, 0.0, l.label_at, l.label, fonts.legend, color, measure);
    shift(t, 0.0, y - gap - t.box.y1);                             // above the line
    if (t.box.y0 < p.y0 + gap) shift(t, 0.0, y + gap - t.box.y0);  // else below it
    out.push_back(t);
  }
}

// The candidate positions of a marker label, preferred first.
enum class Side { Right, Left, Above, Below, AboveRight, AboveLeft, BelowRight, BelowLeft };

// `farther`: extra distance from the marker, points.
PlacedText label_at_side(Side side, double farther, const Rect& marker, const Marker& m,
                         const Fonts& fonts, const Color& color, const TextMeasurer& measure) {
  const double gap = 0.25 * fonts.legend + farther;
  const double cx = 0.5 * (marker.x0 + marker.x1), cy = 0.5 * (marker.y0 + marker.y1);
  const double r = 0.5 * marker.width(), d = 0.7071 * r;
  const bool right = side == Side::Right || side == Side::AboveRight || side == Side::BelowRight;
  const bool left = side == Side::Left || side == Side::AboveLeft || side == Side::BelowLeft;
  const double just = right ? 0.0 : left ? 1.0 : 0.5;
  const bool diagonal = side >= Side::AboveRight;
  double x = cx;
  if (right) x = cx + (diagonal ? d : r) + gap;
  if (left) x = cx - (diagonal ? d : r) - gap;
  PlacedText t = make_text(x, cy, just, m.label, fonts.legend, color, measure);
  const double ink_mid = 0.5 * (t.box.y0 + t.box.y1);
  switch (side) {
    case Side::Right:
    case Side::Left:
      shift(t, 0.0, cy - ink_mid);
      break;
    case Side::Above:
      shift(t, 0.0, cy - r - gap - t.box.y1);
      break;
    case Side::Below:
      shift(t, 0.0, cy + r + gap - t.box.y0);
      break;
    case Side::AboveRight:
    case Side::AboveLeft:
      shift(t, 0.0, cy - d - gap - t.box.y1);
      break;
    case Side::BelowRight:
    case Side::BelowLeft:
      shift(t, 0.0, cy + d + gap - t.box.y0);
      break;
  }
  return t;
}

std::vector<Side> sides_for(LabelSide wanted) {
  switch (wanted) {
    case LabelSide::Right:
      return {Side::Right};
    case LabelSide::Left:
      return {Side::Left};
    case LabelSide::Above:
      return {Side::Above};
    case LabelSide::Below:
      return {Side::Below};
    case LabelSide::Auto:
      break;
  }
  return {Side::Right,     Side::AboveRight, Side::BelowRight, Side::Left,
          Side::AboveLeft, Side::BelowLeft,  Side::Above,      Side::Below};
}

void place_marker_label(const Marker& m, const PanelLayout& layout, const Fonts& fonts,
                        const Color& color, const TextMeasurer& measure, Obstacles& obstacles,
                        std::vector<PlacedText>& out) {
  const Rect box = marker_box(m, layout.map, layout.x.log, layout.y.log);
  if (!std::isfinite(box.x0) || !std::isfinite(box.y0)) return;
  const Rect inside = layout.map.plot.grown(-1.0);
  double best_cost = std::numeric_limits<double>::infinity();
  PlacedText best;
  int rank = 0;
  // Beside the marker first; a little farther off where a curve runs close to it.
  for (double farther : {0.0, 0.8 * fonts.legend})
    for (Side side : sides_for(m.label_side)) {
      const PlacedText t = label_at_side(side, farther, box, m, fonts, color, measure);
      // A margin around the ink, as the curves have a width.
      double cost = coverage_cost(t.box.grown(1.0), obstacles) + 0.01 * rank++;
      if (!t.box.inside(inside)) cost += 1e6;  // outside the plot only if nothing else fits
      if (cost < best_cost) best_cost = cost, best = t;
    }
  obstacles.boxes.push_back(best.box);
  out.push_back(best);
}

}  // namespace

void place_texts(const Panel& panel, const Fonts& fonts, const Color& foreground,
                 const TextMeasurer& measure, PanelLayout& layout, Obstacles& obstacles) {
  std::vector<PlacedText>& out = layout.texts;
  for (const RefLine& l : panel.lines)
    if (!l.label.empty()) {
      place_line_label(l, layout, fonts, measure, out);
      obstacles.boxes.push_back(out.back().box);
    }
  for (const Marker& m : panel.markers)
    if (!m.label.empty()) place_marker_label(m, layout, fonts, foreground, measure, obstacles, out);
  for (const Note& n : panel.notes) {
    const double x = layout.map.page_x(to_axis(n.x, layout.x.log));
    const double y = layout.map.page_y(to_axis(n.y, layout.y.log));
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    PlacedText t = make_text(x, y, n.align, n.text, fonts.label * n.size_scale, n.color, measure);
    t.angle_deg = n.angle_deg;
    if (n.angle_deg == 0.0) obstacles.boxes.push_back(t.box);
    out.push_back(t);
  }
}

bool place_legend(const Panel& panel, const Fonts& fonts, bool wide, PanelLayout& layout,
                  const Obstacles& obstacles) {
  LegendLayout& legend = layout.legend;
  if (!legend.shown) return true;
  const Rect& p = layout.map.plot;
  const double w = legend.width_pt, h = legend.height_pt, inset = 0.4 * fonts.legend;
  const double left = p.x0 + inset, right = p.x1 - inset - w;
  const double top = p.y0 + inset, bottom = p.y1 - inset - h;
  const double mid_x = 0.5 * (p.x0 + p.x1 - w), mid_y = 0.5 * (p.y0 + p.y1 - h);
  auto at = [&](double x, double y) { return Rect{x, y, x + w, y + h}; };
  if (legend.outside == LegendPlace::OutsideRight) {
    legend.rect = at(p.x1 + 0.8 * fonts.legend, p.y0);
    return true;
  }
  if (legend.outside == LegendPlace::OutsideBelow) {
    legend.rect = at(p.x0, legend.below_y);
    return true;
  }
  switch (panel.legend.place) {
    case LegendPlace::None:
      legend.shown = false;
      return true;
    case LegendPlace::TopRight:
      legend.rect = at(right, top);
      return true;
    case LegendPlace::TopLeft:
      legend.rect = at(left, top);
      return true;
    case LegendPlace::BottomRight:
      legend.rect = at(right, bottom);
      return true;
    case LegendPlace::BottomLeft:
      legend.rect = at(left, bottom);
      return true;
    case LegendPlace::OutsideRight:
    case LegendPlace::OutsideBelow:  // legend.outside says so (compute_layout)
    case LegendPlace::Best:
    case LegendPlace::Free:
      break;
  }
  const Rect candidates[] = {at(right, top), at(left, top),     at(right, bottom), at(left, bottom),
                             at(mid_x, top), at(mid_x, bottom), at(right, mid_y),  at(left, mid_y)};
  const double clearance = 0.25 * fonts.legend;
  if (panel.legend.place == LegendPlace::Free) {
    for (const Rect& r : candidates)
      if (r.inside(p) && !covers_anything(r.grown(clearance), obstacles)) {
        legend.rect = r;
        return true;
      }
    legend.outside = wide ? LegendPlace::OutsideBelow : LegendPlace::OutsideRight;
    return false;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const Rect& r : candidates) {
    const double cost = coverage_cost(r.grown(clearance), obstacles);
    if (cost < best) best = cost, legend.rect = r;
  }
  return true;
}

}  // namespace toptrace::plot
