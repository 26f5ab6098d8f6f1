// Time per frame of the renderer (render + resolve + read-back + labels) on a figure like the
// default one: cone, axes, k, −k, sphere grid, a trace of 3000 points. Variants isolate where the
// time goes: an empty scene (clear + resolve + read-back only), no labels, each MSAA level.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "options/names.hpp"
#include "render/label_overlay.hpp"
#include "render/renderer.hpp"
#include "viz/build_frame.hpp"
#include "viz/hud.hpp"

namespace {

using namespace toptrace;

// A precessing, nutating axis (as in tests/render/synthetic_motion.hpp, inlined: no test deps).
glm::dmat3 rotation(double t) {
  const double f = 0.9 * t, q = 0.55 + 0.18 * std::sin(7.0 * t), p = 3.0 * t;
  const glm::dmat3 a(std::cos(f), std::sin(f), 0, -std::sin(f), std::cos(f), 0, 0, 0, 1);
  const glm::dmat3 b(1, 0, 0, 0, std::cos(q), std::sin(q), 0, -std::sin(q), std::cos(q));
  const glm::dmat3 c(std::cos(p), std::sin(p), 0, -std::sin(p), std::cos(p), 0, 0, 0, 1);
  return a * b * c;
}

struct Figure {
  std::vector<glm::dvec3> trace;
  std::vector<double> times;
  explicit Figure(int points) {
    for (int i = 0; i <= points; ++i) {
      const double t = 4.2 * i / points;
      trace.push_back(rotation(t)[2]);
      times.push_back(t);
    }
  }
};

enum Content { kFull = 0, kNoLabels = 1, kEmpty = 2, kGround = 3, kShell = 4, kCylinders = 5 };
const char* const kContentNames[] = {"full",   "no-labels", "empty",
                                     "ground", "shell",     "cylinder-shafts"};

// Args: width, height, msaa, content, backend (0 osmesa, 1 egl), measure phases (0/1).
void BM_RenderFrame(benchmark::State& state) {
  options::RenderOptions ro;
  ro.width = static_cast<int>(state.range(0));
  ro.height = static_cast<int>(state.range(1));
  ro.msaa = static_cast<int>(state.range(2));
  const auto content = static_cast<Content>(state.range(3));
  ro.backend = state.range(4) ? options::Backend::EGL : options::Backend::OSMesa;
  ro.labels = content != kNoLabels && content != kEmpty;
  ro.measure_phases = state.range(5) != 0;
  options::ViewOptions vo;
  if (content == kGround) vo.show.ground = true;
  if (content == kShell) vo.show.sphere = options::SphereStyle::Shell;
  if (content == kCylinders) vo.style.arrow_width_px = 0.0f;  // lit cylinder shafts
  if (content == kEmpty) {
    vo.show = {};
    vo.show.cone = vo.show.fixed_point = vo.show.lab_axes = vo.show.k_vector = false;
    vo.show.gravity_vector = vo.show.r3_axis = vo.show.trace = vo.show.labels = false;
    vo.show.sphere = options::SphereStyle::None;
  }
  const Figure figure(3000);
  render::Renderer renderer(ro);
  Image image;
  double t = 4.2;
  double phases[6] = {};
  for (auto _ : state) {
    // A new pose each frame, as in an animation (build_frame is timed separately below).
    state.PauseTiming();
    const auto frame = viz::build_frame(rotation(t), {0, 0, 1}, figure.trace, vo, figure.times);
    t += 1.0 / 60.0;
    state.ResumeTiming();
    renderer.render_into(frame, image);
    benchmark::DoNotOptimize(image.rgba.data());
    if (ro.measure_phases) {
      const auto& p = renderer.last_timings();
      phases[0] += p.clear_ms;
      phases[1] += p.meshes_ms;
      phases[2] += p.lines_ms;
      phases[3] += p.read_ms;
      phases[4] += p.copy_ms;
      phases[5] += p.labels_ms;
    }
  }
  if (ro.measure_phases) {
    const char* names[6] = {"clear", "meshes", "lines", "read", "copy", "labels"};
    for (int i = 0; i < 6; ++i)
      state.counters[names[i]] = phases[i] / static_cast<double>(state.iterations());
  }
  state.SetLabel(std::string(options::backend_name(ro.backend)) + " " + std::to_string(ro.width) +
                 "x" + std::to_string(ro.height) + " msaa " + std::to_string(ro.msaa) + " " +
                 kContentNames[content]);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
    for (int msaa : {1, 2, 4}) b->Args({w, h, msaa, kFull, 0, 0});
    for (int msaa : {1, 4}) b->Args({w, h, msaa, kNoLabels, 0, 0});
    for (int msaa : {1, 4}) b->Args({w, h, msaa, kEmpty, 0, 0});
    for (int msaa : {1, 4}) b->Args({w, h, msaa, kFull, 1, 0});
    for (int content : {kGround, kShell, kCylinders}) b->Args({w, h, 4, content, 0, 0});
    // The same with a wait after each phase, to see where the time goes (ms per phase).
    for (int msaa : {1, 4}) b->Args({w, h, msaa, kFull, 0, 1});
  }
}
// Other engineers compile on the same 2 cores: the minimum over repetitions is the number that
// measures the renderer (run with --benchmark_repetitions=5).
double minimum(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}
BENCHMARK(BM_RenderFrame)
    ->Apply(sizes)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", minimum);

void BM_BuildFrame(benchmark::State& state) {
  const Figure figure(static_cast<int>(state.range(0)));
  const options::ViewOptions vo;
  for (auto _ : state) {
    auto frame = viz::build_frame(rotation(4.2), {0, 0, 1}, figure.trace, vo, figure.times);
    benchmark::DoNotOptimize(frame.lines.data());
  }
}
BENCHMARK(BM_BuildFrame)->Arg(3000)->Arg(30000)->Unit(benchmark::kMicrosecond);

// The HUD alone (LabelOverlay over a finished image): a text that changes every frame, as in an
// animation, or stays (cached). Args: width, height, size_px, text changes (0/1). The cost is
// the panel's size (rasterised at the text size only), not the image's.
void BM_Hud(benchmark::State& state) {
  Image image(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::fill(image.rgba.begin(), image.rgba.end(), std::uint8_t{255});
  options::ViewOptions vo;
  vo.style.hud_size_px = static_cast<float>(state.range(2));
  const bool changes = state.range(3) != 0;
  render::LabelOverlay overlay;
  viz::FrameScene frame;
  double t = 0;
  for (auto _ : state) {
    frame.screen_texts.clear();
    char text[160];  // the layout of app::hud_text
    std::snprintf(text, sizeof text,
                  "t      = %8.3f s\nθ      = %7.2f°\nφ̇      = %8.3f rev/s\n"
                  "ψ̇      = %8.3f rev/s\n|ΔE|/E = %8.1e",
                  t, 20 + 10 * std::sin(t), 0.4 + 0.1 * t, 12.0 - t, 1e-9 * (1 + t));
    viz::add_hud(frame, text, vo);
    if (changes) t += 1.0 / 60.0;
    overlay.draw_screen_texts(image, frame);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.SetLabel(std::to_string(image.width) + "x" + std::to_string(image.height) + " " +
                 std::to_string(state.range(2)) + " px " + (changes ? "changing" : "same text"));
}
BENCHMARK(BM_Hud)
    ->Args({1280, 720, 15, 1})
    ->Args({1920, 1080, 15, 1})
    ->Args({1920, 1080, 22, 1})
    ->Args({1920, 1080, 15, 0})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->ComputeStatistics("min", minimum);

}  // namespace

BENCHMARK_MAIN();
