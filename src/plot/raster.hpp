#pragma once
// Figures drawn into cairo image surfaces, and those surfaces as toptrace::Image.
#include "plot/cairo_raii.hpp"
#include "plot/figure_draw.hpp"
#include "util/image.hpp"

namespace toptrace::plot {

// A width_px × height_px ARGB32 surface with the figure drawn over it (page points scaled to
// fill it). RuntimeError if cairo cannot allocate it.
CairoSurfacePtr draw_to_image_surface(const Figure& figure, const Layout& layout, int width_px,
                                      int height_px, Content content);

// Premultiplied ARGB32 → straight RGBA8, rows top-down.
Image to_image(cairo_surface_t* surface);

// The figure with `background` and the height that fills width_px × height_px at the scale
// width_px / width_pt (what render_rgba and RevealChart draw).
Figure fitted_figure(const Figure& figure, int width_px, int height_px, const Color& background);

// The layout of a fitted figure for a width_px × height_px image, frames on pixel centres.
Layout fitted_layout(const Figure& fitted, int width_px, int height_px);

}  // namespace toptrace::plot
