// Per-frame cost of a strip-chart inset for a 1280×720 video (420 × 200 px), drawn two ways:
// a full PLplot render of the chart cut at t with a cursor line, and RevealChart's layered
// reveal (two renders once, then row copies per frame). Also: writing a two-panel figure.
// Run: build/bench/plot/plot_bench [--benchmark_filter=Inset]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <limits>
#include <string>

#include "plot/output.hpp"
#include "plot/reveal.hpp"
#include "sample_figures.hpp"

namespace {

namespace plot = toptrace::plot;
constexpr int kWidth = 420, kHeight = 200;
constexpr double kDuration = 10.0;  // the sample chart's time axis, s
constexpr int kFrames = 600;        // 10 s at 60 fps

// The chart as the full render draws frame k: curves cut at t, a cursor line at t.
plot::Figure chart_at(const plot::Figure& chart, double t) {
  plot::Figure f = chart;
  for (plot::Panel& p : f.panels) {
    for (plot::Curve& c : p.curves)
      for (std::size_t i = 0; i < c.x.size(); ++i)
        if (c.x[i] > t) c.y[i] = std::numeric_limits<double>::quiet_NaN();
    plot::RefLine cursor;
    cursor.value = t;
    cursor.style = {plot::Color::rgb(0xD00000), 1.0, plot::Dash::Solid};
    p.lines.push_back(cursor);
  }
  return f;
}

void BM_InsetFullRender(benchmark::State& state) {
  const plot::Figure chart = plot::samples::strip_chart();
  int k = 0;
  for (auto _ : state) {
    const double t = kDuration * (k++ % kFrames) / kFrames;
    benchmark::DoNotOptimize(plot::render_rgba(chart_at(chart, t), kWidth, kHeight));
  }
  state.SetLabel("420x200 px, 4 strips, 2001 points each");
}
BENCHMARK(BM_InsetFullRender)->Unit(benchmark::kMillisecond);

void BM_InsetRevealFrame(benchmark::State& state) {
  const plot::RevealChart chart(plot::samples::strip_chart(), kWidth, kHeight);
  toptrace::Image out;
  int k = 0;
  for (auto _ : state) {
    chart.frame(kDuration * (k++ % kFrames) / kFrames, out);
    benchmark::DoNotOptimize(out.rgba.data());
  }
  state.SetLabel("420x200 px, per frame");
}
BENCHMARK(BM_InsetRevealFrame)->Unit(benchmark::kMicrosecond);

void BM_InsetRevealSetup(benchmark::State& state) {
  const plot::Figure chart = plot::samples::strip_chart();
  for (auto _ : state) {
    const plot::RevealChart reveal(chart, kWidth, kHeight);
    benchmark::DoNotOptimize(reveal.full().rgba.data());
  }
  state.SetLabel("once per video: layout + two renders");
}
BENCHMARK(BM_InsetRevealSetup)->Unit(benchmark::kMillisecond);

// state.range(0): 0 PNG (300 dpi), 1 PDF, 2 SVG; the two-panel Fig. "frequency".
void BM_WriteTwoPanelFigure(benchmark::State& state) {
  const plot::Format formats[] = {plot::Format::Png, plot::Format::Pdf, plot::Format::Svg};
  const plot::Format format = formats[state.range(0)];
  const plot::Figure figure = plot::samples::frequency();
  const auto stem = std::filesystem::temp_directory_path() /
                    ("toptrace-plot-bench-" + std::to_string(::getpid()));
  for (auto _ : state) benchmark::DoNotOptimize(plot::write_figure(figure, stem, {format}));
  for (const char* ext : {".png", ".pdf", ".svg"}) std::filesystem::remove(stem.string() + ext);
  const char* names[] = {"PNG 300 dpi (1667x708 px)", "PDF", "SVG"};
  state.SetLabel(names[state.range(0)]);
}
BENCHMARK(BM_WriteTwoPanelFigure)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
