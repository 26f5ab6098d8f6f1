#include "render/cairo_text.hpp"

#include <algorithm>

#include "util/error.hpp"

namespace toptrace::render {

CairoCanvas make_a8_canvas(int width, int height, const std::string& what) {
  CairoCanvas canvas;
  canvas.surface.reset(
      cairo_image_surface_create(CAIRO_FORMAT_A8, std::max(1, width), std::max(1, height)));
  canvas.cr.reset(cairo_create(canvas.surface.get()));
  if (cairo_status(canvas.cr.get()) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError("Cairo: cannot draw " + what + ": " +
                       cairo_status_to_string(cairo_status(canvas.cr.get())));
  return canvas;
}

void set_font(cairo_t* cr, const std::string& family, float size_px) {
  cairo_select_font_face(cr, family.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
  plot::set_unhinted_font_options(cr, CAIRO_ANTIALIAS_GRAY);
}

std::vector<std::uint8_t> coverage_of(cairo_surface_t* surface, int width, int height) {
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    std::copy_n(data + static_cast<std::ptrdiff_t>(y) * stride, width,
                out.begin() + static_cast<std::ptrdiff_t>(y) * width);
  return out;
}

}  // namespace toptrace::render
