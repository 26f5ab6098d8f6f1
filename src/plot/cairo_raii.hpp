#pragma once
// Owners for cairo handles (included by .cpp files only).
#include <cairo.h>

#include <memory>

namespace toptrace::plot {

struct CairoSurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct CairoContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
struct CairoFontOptionsDeleter {
  void operator()(cairo_font_options_t* o) const { cairo_font_options_destroy(o); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, CairoContextDeleter>;
using FontOptionsPtr = std::unique_ptr<cairo_font_options_t, CairoFontOptionsDeleter>;

// Unhinted text metrics, so that the layout in points is the same on every surface (PNG at any
// dpi, PDF, SVG). Applied to the contexts handed to PLplot and to the measuring context.
void set_unhinted_font_options(cairo_t* cr);

}  // namespace toptrace::plot
