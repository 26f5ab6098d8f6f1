// MP4 encode throughput (frames per second) and hash/compare time for synthetic frames.
// Run: build/bench/media/media_bench [--benchmark_filter=Encode]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "media/encode_pipeline.hpp"
#include "media/mp4_writer.hpp"
#include "regression/image_compare.hpp"
#include "regression/image_hash.hpp"

namespace {

using toptrace::Image;
namespace media = toptrace::media;
namespace regression = toptrace::regression;

// A shaded background with a moving disc: smooth areas and sharp edges, like a render.
Image frame(int w, int h, int k) {
  Image image(w, h);
  const double cx = w * (0.2 + 0.01 * k), cy = h * 0.5, r = h / 6.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      const bool inside = (x - cx) * (x - cx) + (y - cy) * (y - cy) < r * r;
      p[0] = inside ? 230 : static_cast<std::uint8_t>(255 * x / w);
      p[1] =
          inside ? static_cast<std::uint8_t>(40 + 5 * k) : static_cast<std::uint8_t>(255 * y / h);
      p[2] = inside ? 30 : 128;
      p[3] = 255;
    }
  return image;
}

const std::vector<Image>& frames(int w, int h) {
  static std::vector<Image> cache;  // bench-only: generated once per size
  if (cache.empty() || cache.front().width != w) {
    cache.clear();
    for (int k = 0; k < 30; ++k) cache.push_back(frame(w, h, k));
  }
  return cache;
}

std::filesystem::path out_path() {
  return std::filesystem::temp_directory_path() /
         ("toptrace-bench-" + std::to_string(::getpid()) + ".mp4");
}

// state.range: width, height, x264 threads, async (0/1). 60 frames per iteration.
void BM_Mp4Encode(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const auto& source = frames(w, h);
  media::quiet_libav_log();
  media::Mp4Options options;
  options.width = w;
  options.height = h;
  options.fps = {60, 1};
  options.threads = static_cast<int>(state.range(2));
  constexpr int kFrames = 60;
  for (auto _ : state) {
    if (state.range(3)) {
      media::AsyncSink sink(std::make_unique<media::Mp4Sink>(out_path(), options));
      for (int k = 0; k < kFrames; ++k) sink.write(source[k % source.size()]);
      sink.finish();
    } else {
      media::Mp4Writer writer(out_path(), options);
      for (int k = 0; k < kFrames; ++k) writer.write(source[k % source.size()]);
      writer.finish();
    }
  }
  state.SetItemsProcessed(state.iterations() * kFrames);  // items/s = frames per second
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(out_path())) / 1e6;
  std::filesystem::remove(out_path());
}
BENCHMARK(BM_Mp4Encode)
    ->ArgNames({"w", "h", "threads", "async"})
    ->Args({1280, 720, 2, 0})
    ->Args({1920, 1080, 2, 0})
    ->Args({1920, 1080, 2, 1})
    ->Args({1920, 1080, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

const Image& hd() {
  static const Image image = frame(1920, 1080, 3);
  return image;
}

void BM_HashImage1080p(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(regression::hash_image(hd()));
}
BENCHMARK(BM_HashImage1080p)->Unit(benchmark::kMillisecond);

void BM_PixelSha256_1080p(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(regression::pixel_sha256(hd()));
}
BENCHMARK(BM_PixelSha256_1080p)->Unit(benchmark::kMillisecond);

void BM_Phash1080p(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(regression::phash(hd()));
}
BENCHMARK(BM_Phash1080p)->Unit(benchmark::kMillisecond);

void BM_Thumbnail1080p(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(media::thumbnail(hd()));
}
BENCHMARK(BM_Thumbnail1080p)->Unit(benchmark::kMillisecond);

void BM_Compare1080p(benchmark::State& state) {
  const Image other = frame(1920, 1080, 4);
  for (auto _ : state) benchmark::DoNotOptimize(regression::compare(hd(), other, 8));
}
BENCHMARK(BM_Compare1080p)->Unit(benchmark::kMillisecond);

void BM_LooksSame1080p(benchmark::State& state) {
  const Image other = frame(1920, 1080, 4);
  for (auto _ : state) benchmark::DoNotOptimize(regression::looks_same(hd(), other));
}
BENCHMARK(BM_LooksSame1080p)->Unit(benchmark::kMillisecond);

// What one golden entry's comparison costs at the golden size (tests/golden: 320x240).
void BM_CheckGolden320x240(benchmark::State& state) {
  const Image result = frame(320, 240, 3);
  const regression::ImageHashes base = regression::hash_image(frame(320, 240, 4));
  const Image base_thumb = media::thumbnail(frame(320, 240, 4));
  for (auto _ : state)
    benchmark::DoNotOptimize(regression::check_golden(result, base.phash, base.dhash, base_thumb));
}
BENCHMARK(BM_CheckGolden320x240)->Unit(benchmark::kMicrosecond);

// Thumbnails of see-through images are averaged premultiplied (an extra pass each way).
void BM_ThumbnailTransparent1080p(benchmark::State& state) {
  Image see_through = hd();
  for (std::size_t i = 3; i < see_through.rgba.size(); i += 8) see_through.rgba[i] = 0;
  for (auto _ : state) benchmark::DoNotOptimize(media::thumbnail(see_through));
}
BENCHMARK(BM_ThumbnailTransparent1080p)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
