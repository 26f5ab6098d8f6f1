#pragma once
// The Cairo canvases and font set-up of the label and HUD overlays, on plot's Cairo owners.
// Included by .cpp files only.
#include <cstdint>
#include <string>
#include <vector>

#include "plot/cairo_raii.hpp"

namespace toptrace::render {

using plot::CairoPtr;
using plot::CairoSurfacePtr;

// An A8 surface of the given size (at least 1 × 1) and a context on it; RuntimeError naming
// `what` if Cairo cannot make them.
struct CairoCanvas {
  CairoSurfacePtr surface;
  CairoPtr cr;
};
CairoCanvas make_a8_canvas(int width, int height, const std::string& what);

// `family` at `size_px`, unhinted and greyscale (plot::set_unhinted_font_options): the same
// pixels on every machine with the same font.
void set_font(cairo_t* cr, const std::string& family, float size_px);

// A screen text laid out as rasterise_text_panel draws it (text_panel.hpp), for the PNG and the
// vector pages alike: runs of glyphs, each in one font, from the panel's top-left corner; the
// panel's size and its corners' radius.
struct GlyphRun {
  float size_px = 0;
  bool bold = false;
  bool italic = false;
  std::vector<cairo_glyph_t> glyphs;
};
struct TextPanelGlyphs {
  int width = 0;  // 0: nothing to draw
  int height = 0;
  double radius = 0;
  std::vector<GlyphRun> runs;
};
TextPanelGlyphs lay_out_text_panel(const std::string& text, float size_px, float padding_px,
                                   const std::string& family, bool markup = false);
// The run's font on `cr` (set_font for an upright, regular run).
void select_run_font(cairo_t* cr, const std::string& family, const GlyphRun& run);
// Every run's glyphs on `cr` in the current source.
void show_glyph_runs(cairo_t* cr, const std::string& family, const TextPanelGlyphs& laid);
// The panel's rounded rectangle, w × h with corners of radius r, as the current path.
void rounded_panel_path(cairo_t* cr, double w, double h, double r);

// The A8 surface's coverage, width × height bytes without row padding.
std::vector<std::uint8_t> coverage_of(cairo_surface_t* surface, int width, int height);

}  // namespace toptrace::render
