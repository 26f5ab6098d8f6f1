#include "plot/legend.hpp"

#include <plplot.h>

#include "plot/markup.hpp"
#include "plot/styles.hpp"

namespace toptrace::plot {
namespace {

// In character heights of the legend font, or points where named so.
constexpr double kSampleLengthEm = 2.4;  // line sample, × legend font size
constexpr double kTextOffset = 0.8;
constexpr double kTextSpacing = 2.0;
constexpr double kFrameWidthPt = 0.5;

// Where pllegend puts a legend, as offsets of its top-left corner in the viewport.
struct Anchor {
  PLFLT x, y;
  PLFLT sample_width;  // line sample length, viewport widths
};

struct Arrays {
  std::vector<PLINT> opt, text_colors, line_colors, line_styles, symbol_colors, symbol_numbers;
  std::vector<PLFLT> line_widths, symbol_scales;
  std::vector<const char*> text, symbols;
};

void call_pllegend(const LegendLayout& legend, const Anchor& at, const Arrays& a, PLINT background,
                   PLINT frame_color, PLFLT* width, PLFLT* height) {
  PLINT opt = PL_LEGEND_BACKGROUND;
  if (legend.frame) opt |= PL_LEGEND_BOUNDING_BOX;
  const PLINT position =
      PL_POSITION_TOP | PL_POSITION_LEFT | PL_POSITION_INSIDE | PL_POSITION_VIEWPORT;
  plwidth(kFrameWidthPt);
  pllsty(1);
  pllegend(width, height, opt, position, at.x, at.y, at.sample_width, background, frame_color, 1, 0,
           0, static_cast<PLINT>(a.opt.size()), a.opt.data(), kTextOffset, 1.0, kTextSpacing, 0.0,
           a.text_colors.data(), a.text.data(), nullptr, nullptr, nullptr, nullptr,
           a.line_colors.data(), a.line_styles.data(), a.line_widths.data(), a.symbol_colors.data(),
           a.symbol_scales.data(), a.symbol_numbers.data(), a.symbols.data());
}

// The per-entry arrays; colours from `color_of` (an index per colour).
template <typename ColorIndex>
Arrays arrays_for(const LegendLayout& legend, ColorIndex color_of, PLINT text_color) {
  Arrays a;
  for (const LegendEntry& e : legend.entries) {
    PLINT opt = 0;
    if (e.line) opt |= PL_LEGEND_LINE;
    if (e.symbol) opt |= PL_LEGEND_SYMBOL;
    a.opt.push_back(opt ? opt : PL_LEGEND_NONE);
    a.text_colors.push_back(text_color);
    a.text.push_back(e.text.c_str());
    a.line_colors.push_back(color_of(e.line_color));
    a.line_styles.push_back(plplot_line_style(e.dash));
    a.line_widths.push_back(e.line_width_pt);
    a.symbol_colors.push_back(color_of(e.symbol_color));
    a.symbol_scales.push_back(e.symbol_scale);
    a.symbol_numbers.push_back(1);
    a.symbols.push_back(e.symbol_glyph.c_str());
  }
  return a;
}

}  // namespace

std::vector<LegendEntry> legend_entries(const Panel& panel) {
  std::vector<LegendEntry> entries;
  for (std::size_t i = 0; i < panel.curves.size(); ++i) {
    const Curve& c = panel.curves[i];
    if (c.legend.empty()) continue;
    LegendEntry e;
    e.text = to_plplot(c.legend, "legend");
    e.line = true;
    e.line_color = curve_color(panel, i);
    e.line_width_pt = c.style.width_pt;
    e.dash = c.style.dash;
    entries.push_back(e);
  }
  for (const RefLine& l : panel.lines) {
    if (l.legend.empty()) continue;
    LegendEntry e;
    e.text = to_plplot(l.legend, "legend");
    e.line = true;
    e.line_color = line_color(l);
    e.line_width_pt = l.style.width_pt;
    e.dash = l.style.dash;
    entries.push_back(e);
  }
  for (const Marker& m : panel.markers) {
    if (m.legend.empty()) continue;
    LegendEntry e;
    e.text = to_plplot(m.legend, "legend");
    e.symbol = true;
    e.symbol_color = m.color;
    e.symbol_glyph = marker_glyph(m.shape, m.filled);
    e.symbol_scale = m.size_pt / 6.0;  // the glyphs are about 0.75 of PLplot's character height
    entries.push_back(e);
  }
  return entries;
}

void measure_legend(PlplotSession&, const Fonts& fonts, int page_width_pt, int page_height_pt,
                    LegendLayout& legend) {
  constexpr double kViewport = 0.8;  // plvpor(0.1, 0.9, …)
  plvpor(0.1, 0.9, 0.1, 0.9);
  plwind(0.0, 1.0, 0.0, 1.0);
  plschr(char_height_mm(fonts.legend), 1.0);
  const double vp_w = kViewport * page_width_pt, vp_h = kViewport * page_height_pt;
  const Arrays a = arrays_for(
      legend, [](const Color&) { return 1; }, 1);
  PLFLT w = 0, h = 0;
  call_pllegend(legend, {0.0, 0.0, kSampleLengthEm * fonts.legend / vp_w}, a, 0, 1, &w, &h);
  legend.width_pt = w * vp_w;
  legend.height_pt = h * vp_h;
}

void draw_legend(PlplotSession&, ColorTable& colors, const Fonts& fonts, const PageMap& map,
                 const LegendLayout& legend) {
  colors.reserve(2 * static_cast<int>(legend.entries.size()) + 2);
  const PLINT background = colors.index(legend.background);
  const PLINT frame = colors.index(kLegendFrameGrey);
  const Arrays a = arrays_for(
      legend, [&](const Color& c) { return colors.index(c); }, 1);
  plschr(char_height_mm(fonts.legend), 1.0);
  const Rect& p = map.plot;
  const Anchor at{(legend.rect.x0 - p.x0) / p.width(), (legend.rect.y0 - p.y0) / p.height(),
                  kSampleLengthEm * fonts.legend / p.width()};
  PLFLT w = 0, h = 0;
  call_pllegend(legend, at, a, background, frame, &w, &h);
}

}  // namespace toptrace::plot
