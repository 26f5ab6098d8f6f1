// Writes the sample figures (PNG, PDF, SVG) and a revealed strip-chart frame into a folder, to
// look at: build/tests/plot/plot_demo OUTDIR
#include <cairo.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>

#include "plot/output.hpp"
#include "plot/reveal.hpp"
#include "sample_figures.hpp"

namespace plot = toptrace::plot;

namespace {

// A straight-alpha RGBA image as PNG (through cairo, which wants premultiplied ARGB).
bool write_png(const toptrace::Image& image, const std::filesystem::path& path) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const unsigned a = p[3];
      auto pre = [a](unsigned c) { return (c * a + 127) / 255; };
      const std::uint32_t argb = a << 24 | pre(p[0]) << 16 | pre(p[1]) << 8 | pre(p[2]);
      std::memcpy(data + y * stride + 4 * x, &argb, 4);
    }
  cairo_surface_mark_dirty(s);
  const bool ok = cairo_surface_write_to_png(s, path.c_str()) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(s);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path out = argv[1];
    std::filesystem::create_directories(out);
    plot::write_figure(plot::samples::effective_potential(), out / "pote");
    plot::write_figure(plot::samples::frequency(), out / "frequency");
    plot::write_figure(plot::samples::frequency_cases(), out / "frequency_cases");
    plot::write_figure(plot::samples::strip_chart(), out / "strip", {plot::Format::Png},
                       {.dpi = 72});
    const plot::RevealChart chart(plot::samples::strip_chart(), 420, 200);
    if (!write_png(chart.frame(6.0), out / "strip_frame_t6.png")) {
      std::fprintf(stderr, "plot_demo: cannot write %s\n", (out / "strip_frame_t6.png").c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plot_demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
