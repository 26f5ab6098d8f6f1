#include "plot/cairo_raii.hpp"

namespace toptrace::plot {

void set_unhinted_font_options(cairo_t* cr, cairo_antialias_t antialias) {
  CairoFontOptionsPtr options(cairo_font_options_create());
  cairo_font_options_set_antialias(options.get(), antialias);
  cairo_font_options_set_hint_style(options.get(), CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options.get(), CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, options.get());
}

}  // namespace toptrace::plot
