#include "plot/raster.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "util/error.hpp"

namespace toptrace::plot {

CairoSurfacePtr draw_to_image_surface(const Figure& figure, const Layout& layout, int width_px,
                                      int height_px, Content content) {
  require_input(width_px >= 1 && height_px >= 1 && width_px <= 32768 && height_px <= 32768,
                "image size " + std::to_string(width_px) + " × " + std::to_string(height_px) +
                    " px is out of range [1, 32768]");
  CairoSurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, height_px));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError("cairo: cannot create a " + std::to_string(width_px) + " × " +
                       std::to_string(height_px) + " image");
  CairoPtr cr(cairo_create(surface.get()));
  cairo_scale(cr.get(), static_cast<double>(width_px) / layout.width_pt,
              static_cast<double>(height_px) / layout.height_pt);
  draw_figure(cr.get(), figure, layout, content);
  cairo_surface_flush(surface.get());
  return surface;
}

Image to_image(cairo_surface_t* surface) {
  const int w = cairo_image_surface_get_width(surface), h = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    for (int x = 0; x < w; ++x) {
      const std::uint32_t p = row[x];
      const unsigned a = p >> 24;
      std::uint8_t* out = image.pixel(x, y);
      if (a == 0) {
        out[0] = out[1] = out[2] = out[3] = 0;
        continue;
      }
      // Undo premultiplication, rounding to nearest.
      auto straight = [a](unsigned c) { return static_cast<std::uint8_t>((c * 255 + a / 2) / a); };
      out[0] = straight((p >> 16) & 0xff);
      out[1] = straight((p >> 8) & 0xff);
      out[2] = straight(p & 0xff);
      out[3] = static_cast<std::uint8_t>(a);
    }
  }
  return image;
}

Figure fitted_figure(const Figure& figure, int width_px, int height_px, const Color& background) {
  require_input(width_px >= 1 && height_px >= 1, "image size " + std::to_string(width_px) + " × " +
                                                     std::to_string(height_px) +
                                                     " px must be positive");
  Figure fitted = figure;
  fitted.background = background;
  const double width_pt = std::round(figure.width_pt);
  if (width_pt > 0) fitted.height_pt = std::round(height_px * width_pt / width_px);
  return fitted;
}

Layout fitted_layout(const Figure& fitted, int width_px, int height_px) {
  const double width_pt = std::round(fitted.width_pt), height_pt = std::round(fitted.height_pt);
  return layout_figure(fitted, {width_px / width_pt, height_px / height_pt});
}

}  // namespace toptrace::plot
