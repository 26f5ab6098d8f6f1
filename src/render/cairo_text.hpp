#pragma once
// Cairo objects with RAII owners and the font set-up shared by the label and HUD overlays.
#include <cairo.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace toptrace::render {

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

// An A8 surface of the given size (at least 1 × 1) and a context on it; RuntimeError naming
// `what` if Cairo cannot make them.
struct CairoCanvas {
  CairoSurfacePtr surface;
  CairoPtr cr;
};
CairoCanvas make_a8_canvas(int width, int height, const std::string& what);

// Unhinted, greyscale: the same pixels on every machine with the same font.
void set_font(cairo_t* cr, const std::string& family, float size_px);

// The A8 surface's coverage, width × height bytes without row padding.
std::vector<std::uint8_t> coverage_of(cairo_surface_t* surface, int width, int height);

}  // namespace toptrace::render
