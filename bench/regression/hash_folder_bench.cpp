// `toptrace hash --check` on a figure set: 100 PNGs at 1080p checked against their library
// (issue 13: under 3 s on 2 cores), recorded, and the parts one picture costs (PNG decode,
// hashes and thumbnail). Run: build/bench/regression/hash_folder_bench
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "media/png.hpp"
#include "regression/baseline_check.hpp"
#include "regression/folder_check.hpp"
#include "regression/folder_hashes.hpp"
#include "regression/hash_library.hpp"
#include "regression/library_record.hpp"
#include "util/parallel.hpp"

namespace {

using toptrace::Image;
namespace media = toptrace::media;
namespace regression = toptrace::regression;

constexpr int kW = 1920, kH = 1080, kPictures = 100;

// Coverage of a w-pixel wide anti-aliased stroke at distance d from its centre line.
double stroke(double d, double w) {
  return std::clamp(w / 2 + 0.5 - std::abs(d), 0.0, 1.0);
}

void blend(std::uint8_t* p, const std::uint8_t* rgb, double a) {
  for (int c = 0; c < 3; ++c)
    p[c] = static_cast<std::uint8_t>(std::lround(p[c] * (1 - a) + rgb[c] * a));
}

// Like a render of the top (and like its PNG's size, ~0.25 MB): white background, a grey
// latitude/longitude sphere of thin circles, a cone of coloured sectors, a blue trace that winds
// with `k`.
Image figure(int k) {
  Image image(kW, kH);
  std::fill(image.rgba.begin(), image.rgba.end(), std::uint8_t{255});
  const double cx = kW / 2.0, cy = kH / 2.0, r = kH * 0.4;
  const std::uint8_t grey[3] = {170, 170, 170}, blue[3] = {30, 60, 200};
  const std::uint8_t sectors[2][3] = {{200, 120, 60}, {140, 80, 40}};
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      const double rho = std::hypot(dx, dy);
      for (int i = 1; i <= 5; ++i) {  // latitude circles as ellipses
        const double e = std::hypot(dx, dy * (1.0 + 0.25 * i)) - r * i / 5.5;
        blend(p, grey, 0.6 * stroke(e, 1.2));
      }
      blend(p, grey, 0.8 * stroke(rho - r, 1.5));
      // The cone: a triangle from the centre upwards, sectors by angle.
      const double up = cy - (y + 0.5);
      if (up > 0 && up < r * 0.8 && std::abs(dx) < up * 0.35) {
        const int s = static_cast<int>((dx / (up * 0.35) + 1) * 3 + k) % 2;
        blend(p, sectors[s], 1.0);
      }
      // The trace: a nutating curve near the cone's rim.
      const double a = std::atan2(dy, dx);
      const double rt = r * (0.55 + 0.05 * std::sin(6 * a + 0.1 * k));
      blend(p, blue, stroke(rho - rt, 3.0));
      p[3] = 255;
    }
  return image;
}

struct FigureSet {
  std::filesystem::path dir, library;
  FigureSet() {
    dir = std::filesystem::temp_directory_path() /
          ("toptrace-hash-bench-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "figures");
    toptrace::parallel_for(kPictures, 0, [&](std::size_t i) {
      media::write_png(dir / "figures" / ("fig" + std::to_string(i) + ".png"),
                       figure(static_cast<int>(i)));
    });
    library = dir / "figures.json";
    regression::record_library(library, {dir / "figures"}, {});
  }
  ~FigureSet() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

const FigureSet& figure_set() {
  static const FigureSet set;  // bench-only: written once per run
  return set;
}

void BM_CheckFolder100x1080p(benchmark::State& state) {
  const FigureSet& set = figure_set();
  const regression::HashLibrary library = regression::read_hash_library(set.library);
  regression::CheckOptions options;
  options.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    const regression::FolderCheck check =
        regression::check_folders(set.library, library, {set.dir / "figures"}, options);
    if (check.exit_code() != 0) state.SkipWithError("the figure set does not match");
  }
  state.SetItemsProcessed(state.iterations() * kPictures);
}
BENCHMARK(BM_CheckFolder100x1080p)
    ->ArgName("threads")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_RecordFolder100x1080p(benchmark::State& state) {
  const FigureSet& set = figure_set();
  for (auto _ : state)
    regression::record_library(set.dir / "again.json", {set.dir / "figures"}, {});
  state.SetItemsProcessed(state.iterations() * kPictures);
}
BENCHMARK(BM_RecordFolder100x1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

// The parts of one picture: decoding its PNG, then hashes and thumbnail (regression::digest).
void BM_ReadPng1080p(benchmark::State& state) {
  const FigureSet& set = figure_set();
  for (auto _ : state) benchmark::DoNotOptimize(media::read_png(set.dir / "figures/fig0.png"));
  state.counters["MB"] =
      static_cast<double>(std::filesystem::file_size(set.dir / "figures/fig0.png")) / 1e6;
}
BENCHMARK(BM_ReadPng1080p)->Unit(benchmark::kMillisecond);

void BM_Digest1080p(benchmark::State& state) {
  const Image image = figure(0);
  for (auto _ : state) benchmark::DoNotOptimize(regression::digest(image));
}
BENCHMARK(BM_Digest1080p)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
