// A 10 s, 60 fps animation of an awakened top, stage by stage, at 720p and 1080p:
//   build/bench/app/bench_animation [scene.toml]
// Prints the time of each stage alone (simulate; frame building + rendering without encoding)
// and of the whole job (simulate + render + encode, overlapped), with the peak resident memory.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "media/mp4_writer.hpp"
#include "physics/sampling.hpp"
#include "pipeline/render_job.hpp"
#include "render/renderer.hpp"
#include "viz/animation_frames.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace toptrace;
  media::quiet_libav_log();
  const std::string file =
      argc > 1 ? argv[1] : std::string(TOPTRACE_SOURCE_DIR) + "/scenes/awakened_n10.toml";
  scene::Scene s = scene::load_scene(file);
  s.simulation.duration = 10;
  s.rendering.animation.duration = 10;
  s.rendering.animation.speed = 1;
  s.rendering.animation.fps = 60;
  s.rendering.animation.hud = true;
  const physics::Model model = physics::make_model(s.body, s.gravity);

  auto t0 = Clock::now();
  const physics::Trajectory traj(model, s.initial, s.simulation.integrator, 10);
  std::printf("simulate 10 s: %.3f s (%zu samples)\n", seconds_since(t0), traj.times().size());

  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
    s.rendering.render.width = w;
    s.rendering.render.height = h;
    const pipeline::SceneRenderer scene_renderer(s, 10);

    // Frame building and rendering alone: the same frames, no encoder.
    render::Renderer renderer(s.rendering.render);
    viz::AnimationFrames frames(traj, s.rendering.view, s.rendering.animation, 10, w, h);
    const std::int64_t n = frames.count();
    Image image;
    t0 = Clock::now();
    for (std::int64_t k = 0; k < n; ++k) renderer.render_into(frames.frame(k), image);
    const double render_s = seconds_since(t0);

    const std::filesystem::path out = std::filesystem::temp_directory_path() / "toptrace_bench.mp4";
    t0 = Clock::now();
    pipeline::AnimationJob job;
    job.mp4 = out;
    job.quiet = true;
    const pipeline::AnimationResult r = scene_renderer.animate(job);
    const double total_s = seconds_since(t0);
    std::printf(
        "%dx%d, %lld frames: render only %.2f s (%.1f ms/frame); simulate+render+encode %.2f s "
        "(%.1f fps); peak RSS %.0f MB; %s\n",
        w, h, static_cast<long long>(n), render_s, 1e3 * render_s / static_cast<double>(n), total_s,
        static_cast<double>(r.frames) / total_s, peak_rss_mb(), r.summary.c_str());
    std::filesystem::remove(out);
  }
  return 0;
}
