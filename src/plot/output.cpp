#include "plot/output.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cmath>
#include <ostream>

#include "plot/raster.hpp"
#include "plot/svg_ids.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::plot {
namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void finish(cairo_surface_t* surface, const char* what) {
  cairo_surface_finish(surface);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError(std::string("cairo: cannot make the ") + what + ": " +
                       cairo_status_to_string(cairo_surface_status(surface)));
}

// Draws onto a vector surface of the page's size in points.
void draw_vector(cairo_surface_t* surface, const Figure& figure, const Layout& layout,
                 const char* what) {
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError(std::string("cairo: cannot create the ") + what);
  CairoPtr cr(cairo_create(surface));
  draw_figure(cr.get(), figure, layout, Content::Everything);
  cr.reset();
  finish(surface, what);
}

std::string png_bytes(const Figure& figure, const Layout& layout, double dpi) {
  const int w = static_cast<int>(std::lround(layout.width_pt * dpi / 72.0));
  const int h = static_cast<int>(std::lround(layout.height_pt * dpi / 72.0));
  const CairoSurfacePtr surface = draw_to_image_surface(figure, layout, w, h, Content::Everything);
  std::string bytes;
  if (cairo_surface_write_to_png_stream(surface.get(), append, &bytes) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError("cairo: cannot encode the PNG");
  return bytes;
}

std::string pdf_bytes(const Figure& figure, const Layout& layout, const WriteOptions& options) {
  std::string bytes;
  CairoSurfacePtr surface(
      cairo_pdf_surface_create_for_stream(append, &bytes, layout.width_pt, layout.height_pt));
  // cairo 1.16 writes the wall-clock time unless told otherwise (it ignores SOURCE_DATE_EPOCH).
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE,
                                 options.pdf_creation_date.c_str());
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "toptrace");
  draw_vector(surface.get(), figure, layout, "PDF");
  return bytes;
}

std::string svg_bytes(const Figure& figure, const Layout& layout) {
  std::string bytes;
  CairoSurfacePtr surface(
      cairo_svg_surface_create_for_stream(append, &bytes, layout.width_pt, layout.height_pt));
  draw_vector(surface.get(), figure, layout, "SVG");
  return normalise_svg_ids(bytes);
}

std::string bytes_of(const Figure& figure, const Layout& layout, Format format,
                     const WriteOptions& options) {
  switch (format) {
    case Format::Png:
      return png_bytes(figure, layout, options.dpi);
    case Format::Pdf:
      return pdf_bytes(figure, layout, options);
    case Format::Svg:
      return svg_bytes(figure, layout);
  }
  return {};
}

void check_options(const WriteOptions& options) {
  require_input(std::isfinite(options.dpi) && options.dpi >= 10 && options.dpi <= 2400,
                "plot: dpi " + std::to_string(options.dpi) + " is out of range [10, 2400]");
}

}  // namespace

const char* extension(Format format) {
  switch (format) {
    case Format::Png:
      return ".png";
    case Format::Pdf:
      return ".pdf";
    case Format::Svg:
      return ".svg";
  }
  return "";
}

std::vector<std::filesystem::path> write_figure(const Figure& figure,
                                                const std::filesystem::path& stem,
                                                const std::vector<Format>& formats,
                                                const WriteOptions& options) {
  check_options(options);
  const Layout layout = layout_figure(figure);
  std::vector<std::filesystem::path> written;
  for (Format format : formats) {
    const std::filesystem::path path = stem.string() + extension(format);
    // Each format takes up to seconds for the largest figures: the flag is read between them.
    throw_if_interrupted(path.string() + " was not written");
    const std::string bytes = bytes_of(figure, layout, format, options);
    const auto write = [&](std::ostream& out) { out.write(bytes.data(), bytes.size()); };
    if (options.confined_to.empty())
      write_file_atomically(path, write);
    else
      write_file_atomically(path, options.confined_to, write);
    written.push_back(path);
  }
  return written;
}

std::string render_bytes(const Figure& figure, Format format, const WriteOptions& options) {
  check_options(options);
  return bytes_of(figure, layout_figure(figure), format, options);
}

std::vector<DrawnPanel> drawn_panels(const Figure& figure, double dpi) {
  check_options({.dpi = dpi});
  const Layout layout = layout_figure(figure);
  // The PNG's scale, as png_bytes makes it: whole pixels over whole points.
  const double sx =
      std::lround(layout.width_pt * dpi / 72.0) / static_cast<double>(layout.width_pt);
  const double sy =
      std::lround(layout.height_pt * dpi / 72.0) / static_cast<double>(layout.height_pt);
  const auto from_axis = [](double a, bool log) { return log ? std::pow(10.0, a) : a; };
  std::vector<DrawnPanel> out;
  for (const PanelLayout& pl : layout.panels) {
    DrawnPanel d;
    const Rect& p = pl.map.plot;
    d.left_px = p.x0 * sx, d.top_px = p.y0 * sy, d.right_px = p.x1 * sx, d.bottom_px = p.y1 * sy;
    d.x_min = from_axis(pl.x.range.min, pl.x.log), d.x_max = from_axis(pl.x.range.max, pl.x.log);
    d.y_min = from_axis(pl.y.range.min, pl.y.log), d.y_max = from_axis(pl.y.range.max, pl.y.log);
    d.legend_shown = pl.legend.shown;
    if (d.legend_shown) {
      const Rect& l = pl.legend.rect;
      d.legend_left_px = l.x0 * sx, d.legend_top_px = l.y0 * sy;
      d.legend_right_px = l.x1 * sx, d.legend_bottom_px = l.y1 * sy;
    }
    out.push_back(d);
  }
  return out;
}

Image render_rgba(const Figure& figure, int width_px, int height_px, const Color& background) {
  const Figure fitted = fitted_figure(figure, width_px, height_px, background);
  const Layout layout = fitted_layout(fitted, width_px, height_px);
  const CairoSurfacePtr surface =
      draw_to_image_surface(fitted, layout, width_px, height_px, Content::Everything);
  return to_image(surface.get());
}

}  // namespace toptrace::plot
