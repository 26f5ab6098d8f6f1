#pragma once
// Figures to files (PNG, PDF, SVG) and to RGBA images.
//
//   plot::Figure fig;  fig.panels.push_back(panel);
//   plot::write_figure(fig, "output/pote");          // pote.png (300 dpi), pote.pdf, pote.svg
//   toptrace::Image inset = plot::render_rgba(fig, 420, 200, plot::kTransparent);
//
// One layout serves every format, so the three files have the same geometry in points. Output
// is byte-reproducible: the same figure gives the same bytes, in any thread, in any run (the
// PDF's creation date is fixed, the SVG's object ids are numbered per file).
#include <filesystem>
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "util/image.hpp"

namespace toptrace::plot {

enum class Format { Png, Pdf, Svg };

struct WriteOptions {
  double dpi = 300.0;  // PNG resolution: the PNG is round(points × dpi / 72) pixels
  std::string pdf_creation_date = "2000-01-01T00:00:00Z";  // ISO 8601, written into the PDF
  // The output folder the files are confined to (util/atomic_file.hpp): no symbolic link inside
  // it is followed. Empty: the stem as given.
  std::filesystem::path confined_to = {};
};

// The extension write_figure appends to the stem for `format`: ".png", ".pdf", ".svg".
const char* extension(Format format);

// Writes STEM.png, STEM.pdf and/or STEM.svg (the extension is appended to the stem), each
// atomically: a temporary file beside it, renamed when complete. InputError for an invalid
// figure or when a file cannot be created (the message names the path; nothing is left at it);
// RuntimeError when writing fails. Returns the paths written, in the order of `formats`.
std::vector<std::filesystem::path> write_figure(
    const Figure& figure, const std::filesystem::path& stem,
    const std::vector<Format>& formats = {Format::Png, Format::Pdf, Format::Svg},
    const WriteOptions& options = {});

// The figure drawn into a width_px × height_px image over `background` (which replaces the
// figure's). The figure is scaled by width_px / figure.width_pt and laid out for the height
// that fills the image at that scale, so nothing is distorted.
Image render_rgba(const Figure& figure, int width_px, int height_px,
                  const Color& background = kWhite);

// Where a figure written by write_figure put each panel, in pixels of its PNG at `dpi` (origin
// at the top-left corner, y down; the PDF and SVG have the same geometry in points, × 72 / dpi):
// what a test needs to map the figure's data onto the picture.
struct DrawnPanel {
  double left_px = 0, top_px = 0, right_px = 0, bottom_px = 0;  // the plot area (the frame)
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;            // the limits drawn, in data units
  bool legend_shown = false;
  double legend_left_px = 0, legend_top_px = 0, legend_right_px = 0, legend_bottom_px = 0;
};
std::vector<DrawnPanel> drawn_panels(const Figure& figure, double dpi = 300.0);

// The same figure as bytes of one format (what write_figure writes), for tests and pipes.
std::string render_bytes(const Figure& figure, Format format, const WriteOptions& options = {});

}  // namespace toptrace::plot
