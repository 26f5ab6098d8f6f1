#pragma once
// Owners for Cairo handles and the font options every Cairo text is drawn with: one set for the
// 2D figures (plot) and the overlays' labels and HUD (render, which uses plot). Included by .cpp
// files only.
#include <cairo.h>

#include <memory>

namespace toptrace::plot {

struct CairoSurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct CairoDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
struct CairoFontOptionsDeleter {
  void operator()(cairo_font_options_t* o) const { cairo_font_options_destroy(o); }
};
using CairoSurfacePtr = std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter>;
using CairoPtr = std::unique_ptr<cairo_t, CairoDeleter>;
using CairoFontOptionsPtr = std::unique_ptr<cairo_font_options_t, CairoFontOptionsDeleter>;

// Unhinted outlines and metrics, so that text measures and draws the same on every surface (a
// PNG at any dpi, PDF, SVG) and machine with the same font: applied to the contexts handed to
// PLplot, to the measuring context, and (with CAIRO_ANTIALIAS_GRAY: coverage masks, no
// subpixel colour) to the overlays' text. CAIRO_ANTIALIAS_DEFAULT leaves the surface's own.
void set_unhinted_font_options(cairo_t* cr, cairo_antialias_t antialias = CAIRO_ANTIALIAS_DEFAULT);

}  // namespace toptrace::plot
