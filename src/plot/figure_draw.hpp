#pragma once
// A whole figure: its layout (on a scratch page) and its drawing into a cairo context.
#include "plot/figure.hpp"
#include "plot/layout.hpp"
#include "plot/panel_draw.hpp"

typedef struct _cairo cairo_t;

namespace toptrace::plot {

// Validates (InputError) and lays out the figure.
Layout layout_figure(const Figure& figure, const PixelGrid& pixels = {});

// Draws the figure into `cr`, whose transformation maps page points to its surface; paints the
// figure's background first unless it is transparent.
void draw_figure(cairo_t* cr, const Figure& figure, const Layout& layout, Content content);

}  // namespace toptrace::plot
