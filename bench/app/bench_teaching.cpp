// What issue 11's teaching features cost per frame at 720p (frame building + rendering, no
// encoder), each variant run in turn several times and the best kept (the machine is shared):
//   build/bench/app/bench_teaching [scene.toml]   (default scenes/fast_top.toml, 50 rev/s)
// Variants: shutter 0 (an instant, the frame before issue 11), shutter 180° (the default: the
// sectors averaged in the shader), the inset chart of two strips on top, and the frame side by
// side with itself (two 640×720 halves).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "physics/sampling.hpp"
#include "render/renderer.hpp"
#include "render/side_by_side_renderer.hpp"
#include "scene/scene.hpp"
#include "scene/scene_motion.hpp"
#include "viz/animation_frames.hpp"
#include "viz/side_by_side.hpp"

namespace {
using Clock = std::chrono::steady_clock;
}

int main(int argc, char** argv) {
  using namespace toptrace;
  const std::string file =
      argc > 1 ? argv[1] : std::string(TOPTRACE_SOURCE_DIR) + "/scenes/fast_top.toml";
  scene::Scene s = scene::load_scene(file);
  s.rendering.render.width = 1280;
  s.rendering.render.height = 720;
  const double span = scene::animation_span(s);
  const physics::Trajectory traj = scene::trajectory_for_pictures(s, span);
  constexpr int kFrames = 60, kRounds = 3;
  struct Variant {
    const char* name;
    double shutter;
    bool plot;
    bool beside;
    double best_ms = 1e9;
  };
  Variant variants[] = {{"shutter 0 (instant)", 0, false, false},
                        {"shutter 180 deg", 180, false, false},
                        {"shutter 180 + inset (2 strips)", 180, true, false},
                        {"side by side (2 halves)", 180, false, true}};
  render::Renderer renderer(s.rendering.render);
  for (int round = 0; round < kRounds; ++round)
    for (Variant& v : variants) {
      options::AnimationOptions a = s.rendering.animation;
      a.shutter_deg = v.shutter;
      a.plot.clear();
      if (v.plot) a.plot = {"theta", "energy_error"};
      Image image;
      double ms = 0;
      if (!v.beside) {
        viz::AnimationFrames frames(traj, s.rendering.view, a, span, 1280, 720);
        const std::int64_t step = std::max<std::int64_t>(1, frames.count() / kFrames);
        const auto t0 = Clock::now();
        for (int i = 0; i < kFrames; ++i)
          renderer.render_into(frames.frame((i * step) % frames.count()), image);
        ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / kFrames;
      } else {
        const viz::SideInput side{&traj, s.rendering.view, a, span, s.title};
        viz::SideBySideFrames frames(side, side, 1280, 720);
        const viz::HalfOptions halves =
            viz::side_by_side_options(s.rendering.render, s.rendering.render, frames.layout());
        render::SideBySideRenderer pair(halves.left, halves.right);
        const std::int64_t step = std::max<std::int64_t>(1, frames.count() / kFrames);
        const auto t0 = Clock::now();
        for (int i = 0; i < kFrames; ++i) {
          const std::int64_t k = (i * step) % frames.count();
          pair.render_into(frames.left(k), frames.right(k), image);
        }
        ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / kFrames;
      }
      v.best_ms = std::min(v.best_ms, ms);
    }
  std::printf("%s at 1280x720, %d frames, best of %d rounds:\n", file.c_str(), kFrames, kRounds);
  for (const Variant& v : variants)
    std::printf("  %-32s %7.2f ms/frame (%.2fx the instant)\n", v.name, v.best_ms,
                v.best_ms / variants[0].best_ms);
  return 0;
}
