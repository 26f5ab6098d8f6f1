#include "plot/figure_draw.hpp"

#include <cmath>

#include "plot/cairo_raii.hpp"
#include "plot/plplot_colors.hpp"
#include "plot/plplot_session.hpp"
#include "plot/validate.hpp"
#include "util/error.hpp"

namespace toptrace::plot {

Layout layout_figure(const Figure& figure, const PixelGrid& pixels) {
  validate_figure(figure);
  CairoSurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
  CairoPtr cr(cairo_create(scratch.get()));
  if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError("cairo: cannot create a scratch context");
  set_unhinted_font_options(cr.get());
  PlplotSession session(cr.get(), static_cast<int>(std::lround(figure.width_pt)),
                        static_cast<int>(std::lround(figure.height_pt)));
  Layout layout = compute_layout(figure, session, pixels);
  session.check();
  return layout;
}

void draw_figure(cairo_t* cr, const Figure& figure, const Layout& layout, Content content) {
  cairo_save(cr);
  if (figure.background.a > 0) {
    const Color& b = figure.background;
    cairo_set_source_rgba(cr, b.r, b.g, b.b, b.a);
    cairo_rectangle(cr, 0, 0, layout.width_pt, layout.height_pt);
    cairo_fill(cr);
  }
  set_unhinted_font_options(cr);
  {
    PlplotSession session(cr, layout.width_pt, layout.height_pt);
    ColorTable colors(session, figure.background, figure.foreground);
    for (std::size_t i = 0; i < figure.panels.size(); ++i)
      draw_panel(session, colors, figure, figure.panels[i], layout, layout.panels[i], content);
    session.check();
  }
  cairo_restore(cr);
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError(std::string("cairo: ") + cairo_status_to_string(cairo_status(cr)));
}

}  // namespace toptrace::plot
