// Where an animation frame's time goes, stage by stage, at one size: one JSON object on stdout
// for bench/run (docs/performance.md).
//   build/bench/app/bench_stages [--scene FILE] [--size WxH] [--frames N]
// Stages run one after another on this thread, so each is timed alone (in `toptrace render` the
// renderer, the encoder and the PNG threads overlap):
//   simulate   the trajectory the N frames are drawn from (60 fps, speed 1), ms per frame
//   compose    viz::AnimationFrames::frame(k): camera, growing trace, HUD text
//   render     drawing: clear, meshes (multisampled rectangles), lines, labels and HUD
//   resolve    the multisampled rectangles' resolve blits
//   read-back  glReadPixels (rows top-down where the driver can invert them, else flipped)
//   (render_ms_per_frame: the render and read-back stages phase by phase: clear, meshes,
//   lines, labels, read_pixels, flip)
//   convert    RGBA → yuv420p (media/rgba_to_yuv420)
//   encode     libx264 and the MP4 muxer, with toptrace's options at this size (x264's own
//              threads: above 720p sliced, so inside the call; at 720p partly in the
//              background, so the figure is the time the caller waits)
//   png        one PNG: encode (one thread) and the atomic write
// Peak resident memory (VmHWM, reset between passes): after start-up, the render pass, the MP4
// pass (render + encode) and the PNG pass.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "media/mp4_writer.hpp"
#include "media/png.hpp"
#include "options/image_size.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "scene/scene_motion.hpp"
#include "viz/animation_frames.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Peak resident set size since the last reset, MB (Linux: /proc/self/status VmHWM).
double peak_mb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
  }
  return -1;
}
// Resets VmHWM to the current resident size (clear_refs "5", Linux ≥ 4.0).
void reset_peak() {
  std::ofstream("/proc/self/clear_refs") << "5";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace toptrace;
  std::string scene_file = std::string(TOPTRACE_SOURCE_DIR) + "/scenes/awakened_n10.toml";
  int width = 1280, height = 720, n = 120;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--scene") scene_file = value;
    if (flag == "--size") {
      options::ImageSize size;
      if (const options::Problem problem = options::parse_image_size(value, size)) {
        std::fprintf(stderr, "bench_stages: --size: %s\n", problem->c_str());
        return 2;
      }
      width = size.width;
      height = size.height;
    }
    if (flag == "--frames") n = std::stoi(value);
  }
  media::quiet_libav_log();
  nlohmann::json out;
  out["width"] = width;
  out["height"] = height;
  out["frames"] = n;
  out["peak_mb"]["start"] = peak_mb();

  scene::Scene s = scene::load_scene(scene_file);
  auto& a = s.rendering.animation;
  a.fps = 60;
  a.speed = 1;
  a.hud = true;
  const double span = static_cast<double>(n - 1) / a.fps;  // N = round(span·fps/speed) + 1
  a.duration = span;
  s.simulation.duration = std::max(s.simulation.duration, span);
  s.rendering.render.width = width;
  s.rendering.render.height = height;

  auto t0 = Clock::now();
  const physics::Trajectory trajectory = scene::trajectory_for_pictures(s, span);
  out["ms_per_frame"]["simulate"] = ms_since(t0) / n;

  const auto temp = std::filesystem::temp_directory_path() /
                    ("toptrace-bench-stages-" + std::to_string(::getpid()));
  std::filesystem::create_directories(temp);
  double compose = 0, render = 0, resolve = 0, read_back = 0, png = 0;
  render::FrameTimings phases{};  // summed over the frames

  // Pass 1: compose and render, phases measured.
  reset_peak();
  {
    options::RenderOptions ro = s.rendering.render;
    ro.measure_phases = true;
    render::Renderer renderer(ro);
    viz::AnimationFrames frames(trajectory, s.rendering.view, a, span, width, height);
    Image image;
    for (std::int64_t k = 0; k < n; ++k) {
      t0 = Clock::now();
      const viz::FrameScene frame = frames.frame(k);
      compose += ms_since(t0);
      renderer.render_into(frame, image);
      const render::FrameTimings& p = renderer.last_timings();
      render += p.clear_ms + p.meshes_ms + p.lines_ms + p.labels_ms;
      phases.clear_ms += p.clear_ms;
      phases.meshes_ms += p.meshes_ms;
      phases.lines_ms += p.lines_ms;
      phases.labels_ms += p.labels_ms;
      phases.read_ms += p.read_ms;
      phases.copy_ms += p.copy_ms;
      resolve += p.resolve_ms;
      read_back += p.read_ms + p.copy_ms;
    }
  }
  out["peak_mb"]["render"] = peak_mb();

  // Pass 2: render and encode the MP4 synchronously (conversion and encoding timed inside).
  reset_peak();
  media::Mp4Timings mp4{};
  {
    render::Renderer renderer(s.rendering.render);
    viz::AnimationFrames frames(trajectory, s.rendering.view, a, span, width, height);
    media::Mp4Options o;
    o.width = width;
    o.height = height;
    o.fps = {60, 1};
    o.crf = a.crf;
    o.preset = a.preset;
    media::Mp4Writer writer(temp / "stages.mp4", o);
    Image image;
    for (std::int64_t k = 0; k < n; ++k) {
      renderer.render_into(frames.frame(k), image);
      writer.write(image);
    }
    writer.finish();
    mp4 = writer.timings();
    out["mp4_bytes_per_frame"] = std::filesystem::file_size(temp / "stages.mp4") / n;
  }
  out["peak_mb"]["render_mp4"] = peak_mb();

  // Pass 3: render and write PNG files on this thread.
  reset_peak();
  {
    render::Renderer renderer(s.rendering.render);
    viz::AnimationFrames frames(trajectory, s.rendering.view, a, span, width, height);
    media::PngEncoder encoder;
    Image image;
    std::uintmax_t bytes = 0;
    for (std::int64_t k = 0; k < n; ++k) {
      renderer.render_into(frames.frame(k), image);
      t0 = Clock::now();
      const auto file = temp / "frame.png";
      const std::vector<std::uint8_t> encoded = encoder.encode(image);
      media::write_png_bytes(file, encoded);
      png += ms_since(t0);
      bytes += encoded.size();
    }
    out["png_bytes_per_frame"] = bytes / static_cast<std::uintmax_t>(n);
  }
  out["peak_mb"]["render_png"] = peak_mb();
  std::filesystem::remove_all(temp);

  auto& ms = out["ms_per_frame"];
  ms["compose"] = compose / n;
  ms["render"] = render / n;
  ms["resolve"] = resolve / n;
  ms["read_back"] = read_back / n;
  ms["convert"] = mp4.convert_ms / n;
  ms["encode"] = mp4.encode_ms / n;
  ms["png"] = png / n;
  auto& parts = out["render_ms_per_frame"];  // the render and read-back stages, phase by phase
  parts["clear"] = phases.clear_ms / n;
  parts["meshes"] = phases.meshes_ms / n;
  parts["lines"] = phases.lines_ms / n;
  parts["labels"] = phases.labels_ms / n;
  parts["read_pixels"] = phases.read_ms / n;
  parts["flip"] = phases.copy_ms / n;
  std::printf("%s\n", out.dump(1).c_str());
  return 0;
}
