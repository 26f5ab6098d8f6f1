// Writes the sample figures (PNG, PDF, SVG) and a revealed strip-chart frame into a folder, to
// look at: build/tests/plot/plot_demo OUTDIR
#include <cstdio>
#include <exception>
#include <filesystem>

#include "plot/output.hpp"
#include "plot/reveal.hpp"
#include "sample_figures.hpp"

namespace plot = toptrace::plot;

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
    const toptrace::Image frame = chart.frame(6.0);
    // The frame as a PNG through a one-panel figure would need media; write raw RGBA instead.
    std::FILE* f = std::fopen((out / "strip_frame_t6.rgba").c_str(), "wb");
    if (f) {
      std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), f);
      std::fclose(f);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plot_demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
