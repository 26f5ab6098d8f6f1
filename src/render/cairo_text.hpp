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

// The A8 surface's coverage, width × height bytes without row padding.
std::vector<std::uint8_t> coverage_of(cairo_surface_t* surface, int width, int height);

}  // namespace toptrace::render
