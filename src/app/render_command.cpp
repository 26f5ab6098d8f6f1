#include "app/render_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/exit_codes.hpp"
#include "app/render_job.hpp"
#include "physics/integrator.hpp"
#include "scene/output_path.hpp"
#include "scene/scene.hpp"
#include "scene/units.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::app {
namespace {

struct RenderFlags {
  std::vector<std::string> scenes;
  std::string output_dir = "output";
  std::string png;
  std::string at;  // "0.6", "0.6 s", "600 ms"
  std::string mp4;
  std::string frames;
  std::string size;  // "1280x720"
  double fps = 0;
  std::string duration;
  double speed = 0;
  std::string backend;
  int msaa = 0;
  bool quiet = false;
};

double parse_time(const std::string& text, const char* flag) {
  const std::string with_unit =
      text.find_first_not_of("0123456789.eE+-") == std::string::npos ? text + " s" : text;
  const scene::QuantityParse q = scene::parse_quantity(with_unit, scene::Quantity::Time);
  require_input(q.value.has_value(),
                fmt::format("{}: found \"{}\", expected a time such as 0.6 or \"600 ms\" ({})",
                            flag, text, q.problem));
  return *q.value;
}

void parse_size(const std::string& text, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0;
  char rest = 0;
  const int n = std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest);
  require_input(
      n == 3 && (x == 'x' || x == 'X') && w > 0 && h > 0 && w % 2 == 0 && h % 2 == 0 && w <= 8192 &&
          h <= 8192,
      fmt::format("--size: found \"{}\", expected WxH with even W and H in 2..8192, e.g. 1280x720",
                  text));
  width = w;
  height = h;
}

// Applies the flags that change the scene's own settings.
void apply_overrides(const RenderFlags& f, scene::Scene& s) {
  scene::RenderSettings& r = s.rendering;
  if (!f.size.empty()) parse_size(f.size, r.render.width, r.render.height);
  if (f.fps != 0) {
    require_input(f.fps > 0 && f.fps <= 240,
                  fmt::format("--fps: found {}, expected 0 < fps <= 240", f.fps));
    r.animation.fps = f.fps;
  }
  if (f.speed != 0) {
    require_input(f.speed > 0 && f.speed <= 1000,
                  fmt::format("--speed: found {}, expected 0 < speed <= 1000", f.speed));
    r.animation.speed = f.speed;
  }
  if (!f.duration.empty()) {
    const double d = parse_time(f.duration, "--duration");
    require_input(d > 0 && d <= scene::kMaxDuration,
                  fmt::format("--duration: found {} s, expected 0 < duration <= {} s", d,
                              scene::kMaxDuration));
    r.animation.duration = d;
    s.simulation.duration = std::max(s.simulation.duration, d);
  }
  if (!f.backend.empty()) {
    require_input(f.backend == "osmesa" || f.backend == "egl",
                  fmt::format("--backend: found \"{}\", expected osmesa or egl", f.backend));
    r.render.backend = f.backend == "egl" ? render::Backend::EGL : render::Backend::OSMesa;
  }
  if (f.msaa != 0) {
    require_input(f.msaa == 1 || f.msaa == 2 || f.msaa == 4 || f.msaa == 8,
                  fmt::format("--msaa: found {}, expected 1, 2, 4 or 8", f.msaa));
    r.render.msaa = f.msaa;
  }
}

struct Plan {
  std::vector<StillJob> stills;
  std::optional<AnimationJob> animation;
  double t_end = 0;
};

// From the flags when --png, --mp4 or --frames is given (paths as the user wrote them), else
// from the scene's [[output]] list (paths inside the output folder).
Plan make_plan(const RenderFlags& f, const scene::Scene& s) {
  Plan plan;
  const double end = s.simulation.duration;
  auto add_still = [&](double t, std::filesystem::path path, int w, int h) {
    require_input(
        t >= 0 && t <= end,
        fmt::format("still at t = {} s: expected 0 <= t <= the scene's duration ({} s)", t, end));
    plan.stills.push_back({t, std::move(path), w, h});
    plan.t_end = std::max(plan.t_end, t);
  };
  auto animation = [&]() -> AnimationJob& {
    if (!plan.animation) plan.animation = AnimationJob{};
    plan.animation->quiet = f.quiet;
    plan.t_end = std::max(plan.t_end, animation_duration(s));
    return *plan.animation;
  };
  if (!f.png.empty() || !f.mp4.empty() || !f.frames.empty()) {
    if (!f.png.empty()) add_still(f.at.empty() ? end : parse_time(f.at, "--at"), f.png, 0, 0);
    if (!f.mp4.empty()) animation().mp4 = f.mp4;
    if (!f.frames.empty()) animation().frames_dir = f.frames;
    return plan;
  }
  require_input(f.at.empty(), "--at: only with --png");
  const std::filesystem::path dir = f.output_dir;
  std::filesystem::create_directories(dir);
  const std::string where = s.source.string() + ": output";
  if (s.rendering.outputs.empty()) {
    add_still(end, dir / (s.source.stem().string() + ".png"), 0, 0);
    return plan;
  }
  for (const scene::OutputDef& o : s.rendering.outputs) {
    const std::filesystem::path path = scene::resolve_output_path(dir, o.path.string(), where);
    const bool size_flag = !f.size.empty();  // --size wins over a per-output size
    const int w = size_flag ? 0 : o.width.value_or(0), h = size_flag ? 0 : o.height.value_or(0);
    switch (o.kind) {
      case scene::OutputDef::Kind::Png:
        add_still(o.at, path, w, h);
        break;
      case scene::OutputDef::Kind::Mp4: {
        AnimationJob& job = animation();
        require_input(job.mp4.empty(), where + ": expected at most one mp4 output per scene");
        job.mp4 = path;
        job.width = w;
        job.height = h;
        break;
      }
      case scene::OutputDef::Kind::Frames: {
        AnimationJob& job = animation();
        require_input(job.frames_dir.empty(),
                      where + ": expected at most one frames output per scene");
        job.frames_dir = path;
        if (job.mp4.empty()) {
          job.width = w;
          job.height = h;
        }
        break;
      }
    }
  }
  return plan;
}

// The trajectory the pictures need, or an error naming the scene and the time reached.
std::unique_ptr<SceneRenderer> scene_renderer(const scene::Scene& s, const std::string& file,
                                              double t_end) {
  try {
    return std::make_unique<SceneRenderer>(s, t_end);
  } catch (const physics::IntegrationError& e) {
    throw RuntimeError(fmt::format("{}: {} (of {:g} s)", file, e.what(), t_end));
  }
}

int run_one(const RenderFlags& f, const std::string& file) {
  scene::Scene s = scene::load_scene(file);
  apply_overrides(f, s);
  const Plan plan = make_plan(f, s);
  const std::unique_ptr<SceneRenderer> owned = scene_renderer(s, file, plan.t_end);
  const SceneRenderer& renderer = *owned;
  for (const StillJob& job : plan.stills) std::cerr << renderer.still(job) << "\n";
  if (plan.animation) {
    const AnimationResult r = renderer.animate(*plan.animation);
    if (r.interrupted) {
      std::cerr << fmt::format("render: interrupted by {} after {} of {} frames; kept {}\n",
                               interrupt_signal_name(), r.frames, r.frames_planned, r.summary);
      return kExitInterrupted;
    }
    std::cerr << "wrote " << r.summary << "\n";
  }
  return kExitSuccess;
}

int run(const RenderFlags& f) {
  const bool single = !f.png.empty() || !f.mp4.empty() || !f.frames.empty();
  require_input(!single || f.scenes.size() == 1,
                fmt::format("--png, --mp4 and --frames take one scene; found {}", f.scenes.size()));
  for (const std::string& file : f.scenes) {
    const int code = run_one(f, file);
    if (code != kExitSuccess) return code;
  }
  return kExitSuccess;
}

}  // namespace

void add_render_command(CLI::App& root) {
  auto f = std::make_shared<RenderFlags>();
  CLI::App* cmd = root.add_subcommand(
      "render", "Render a scene: stills (PNG) and animations (MP4, PNG frames)");
  cmd->add_option("scenes", f->scenes, "Scene files (TOML); each renders its [[output]] list")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output-dir", f->output_dir, "Folder for the scene's [[output]] list")
      ->capture_default_str();
  cmd->add_option("--png", f->png, "Render one still to FILE instead of the scene's outputs");
  cmd->add_option("--at", f->at,
                  "Simulated time of the --png still (s, or with a unit: \"600 ms\"); default: the "
                  "scene's duration");
  cmd->add_option("--mp4", f->mp4, "Render the animation to FILE (H.264 MP4)");
  cmd->add_option("--frames", f->frames, "Render the animation as frame_00000.png ... into DIR");
  cmd->add_option("--size", f->size, "Image size WxH (even), e.g. 1920x1080");
  cmd->add_option("--fps", f->fps, "Video frames per second");
  cmd->add_option("--duration", f->duration, "Simulated seconds to animate (s, or with a unit)");
  cmd->add_option("--speed", f->speed, "Simulated seconds per video second (0.25: 4x slow motion)");
  cmd->add_option("--backend", f->backend, "OpenGL backend: osmesa (default) or egl");
  cmd->add_option("--msaa", f->msaa, "Samples per pixel: 1, 2, 4 or 8");
  cmd->add_flag("-q,--quiet", f->quiet, "No progress output");
  cmd->footer(
      "Examples:\n"
      "  toptrace render scenes/awakened_n10.toml                 # the scene's [[output]] list "
      "into output/\n"
      "  toptrace render scenes/*.toml -o output/scenes           # every shipped scene\n"
      "  toptrace render scenes/horizontal.toml --png h.png --at 0.5 --size 1920x1080\n"
      "  toptrace render scenes/fast_top.toml --mp4 fast.mp4 --fps 60 --speed 0.25 --duration 2\n"
      "Ctrl-C during an animation finishes the MP4 with the frames so far (exit code 130).");
  cmd->callback([f] {
    const int code = run(*f);
    if (code != kExitSuccess) throw CLI::RuntimeError(code);
  });
}

}  // namespace toptrace::app
