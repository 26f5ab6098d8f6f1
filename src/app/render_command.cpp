#include "app/render_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/exit_codes.hpp"
#include "media/image_hash.hpp"
#include "options/checks.hpp"
#include "options/names.hpp"
#include "options/part.hpp"
#include "physics/integrator.hpp"
#include "pipeline/render_plan.hpp"
#include "scene/output_path.hpp"
#include "scene/scene.hpp"
#include "scene/scene_motion.hpp"
#include "scene/units.hpp"
#include "toptrace/version.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::app {
namespace {

struct RenderFlags {
  std::vector<std::string> scenes;
  std::string output_dir = "output";
  CLI::Option* output_dir_option = nullptr;  // given: --png/--mp4/--frames paths go inside it
  std::string png;
  std::string at;  // "0.6", "0.6 s", "600 ms"
  std::string mp4;
  std::string frames;
  std::string size;  // "1280x720"
  std::optional<double> fps;
  std::string duration;
  std::optional<double> speed;
  std::string shutter;       // "180", "180 deg", "0"
  std::string plot;          // "theta,energy_error", "none"
  std::string side_by_side;  // the MP4 of two scenes side by side
  std::string backend;
  std::optional<int> msaa;
  std::string segment;  // "I/N"
  bool quiet = false;
};

// A refusal of a flag's value: "--fps: found 300, expected 0 < fps <= 240", the same words the
// scene reader puts after "file:line:column: animation.fps: ".
void refuse(std::string_view flag, const options::Problem& problem) {
  if (problem) throw InputError(std::string(flag) + ": " + *problem);
}

double parse_time(const std::string& text, const char* flag) {
  const std::string with_unit =
      text.find_first_not_of("0123456789.eE+-") == std::string::npos ? text + " s" : text;
  const scene::QuantityParse q = scene::parse_quantity(with_unit, scene::Quantity::Time);
  require_input(q.value.has_value(),
                fmt::format("{}: found \"{}\", expected a time such as 0.6 or \"600 ms\" ({})",
                            flag, text, q.problem));
  return *q.value;
}

// "180" (degrees), "180 deg", "3.14 rad": the shutter angle in degrees, checked like the key.
double parse_shutter(const std::string& text) {
  const std::string with_unit =
      text.find_first_not_of("0123456789.eE+-") == std::string::npos ? text + " deg" : text;
  const scene::QuantityParse q = scene::parse_quantity(with_unit, scene::Quantity::Angle);
  require_input(q.value.has_value(),
                fmt::format("--shutter: found \"{}\", expected an angle such as 180 or \"90 deg\" "
                            "({})",
                            text, q.problem));
  const double deg = *q.value * 180 / 3.14159265358979323846;
  refuse("--shutter", options::check_range("shutter", deg, options::kShutter));
  return deg;
}

// "theta,energy_error" (or "none"): each name and the list checked like [animation].plot.
std::vector<options::PlotQuantity> parse_plot(const std::string& text) {
  std::vector<options::PlotQuantity> strips;
  if (text == "none") return strips;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string name = text.substr(from, comma - from);
    refuse("--plot", options::check_plot_name(name));
    strips.push_back(*options::plot_named(name));
    refuse("--plot", options::check_plot_list(strips));
    from = comma + 1;
  }
  return strips;
}

void parse_size(const std::string& text, int& width, int& height) {
  long long w = 0, h = 0;
  char x = 0;
  char rest = 0;
  const int n = std::sscanf(text.c_str(), "%lld%c%lld%c", &w, &x, &h, &rest);
  require_input(n == 3 && (x == 'x' || x == 'X'),
                fmt::format("--size: found \"{}\", expected an image size WIDTHxHEIGHT such as "
                            "1280x720",
                            text));
  refuse("--size", options::check_image_size(w, h));
  width = static_cast<int>(w);
  height = static_cast<int>(h);
}

// The flags that change the scene's own settings, each through the validator its scene key
// passes, then the cross-checks the scene reader makes, on the result.
void apply_overrides(const RenderFlags& f, scene::Scene& s) {
  scene::RenderSettings& r = s.rendering;
  if (!f.size.empty()) parse_size(f.size, r.render.width, r.render.height);
  if (f.fps) {
    refuse("--fps", options::check_range("fps", *f.fps, options::kFps));
    r.animation.fps = *f.fps;
  }
  if (f.speed) {
    refuse("--speed", options::check_range("speed", *f.speed, options::kSpeed));
    r.animation.speed = *f.speed;
  }
  if (!f.duration.empty()) {
    const double d = parse_time(f.duration, "--duration");
    refuse("--duration", options::check_range("duration", d, options::kDuration));
    r.animation.duration = d;
    s.simulation.duration = std::max(s.simulation.duration, d);
    if (physics::is_fixed_step(s.simulation.integrator.method))
      refuse("--duration",
             options::check_fixed_steps(s.simulation.duration, s.simulation.integrator.step));
  }
  if (!f.shutter.empty()) r.animation.shutter_deg = parse_shutter(f.shutter);
  if (!f.plot.empty()) r.animation.plot = parse_plot(f.plot);
  if (!f.backend.empty()) {
    const std::optional<options::Backend> backend = options::backend_named(f.backend);
    require_input(backend.has_value(),
                  fmt::format("--backend: found \"{}\", expected one of: {}", f.backend,
                              options::quoted_list(options::kBackendNames)));
    r.render.backend = *backend;
  }
  if (f.msaa) {
    refuse("--msaa", options::check_msaa(*f.msaa));
    r.render.msaa = *f.msaa;
  }
  if (const auto problem = options::check_animation(r.animation, s.simulation.duration)) {
    // Blame the flag most likely set too far, as the scene reader blames the key.
    std::string flag = "--" + std::string(problem->field);
    if (problem->field == "frames")
      flag = f.speed ? "--speed" : !f.duration.empty() ? "--duration" : "--fps";
    throw InputError(flag + ": " + problem->message);
  }
}

// Names one render, for the segments' tags: the scene file's bytes, every flag that changes the
// pictures, and the toptrace version. Segments rendered with different ones are not joined.
std::string render_id(const RenderFlags& f, const scene::Scene& s) {
  std::ifstream in(s.source, std::ios::binary);
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  require_input(!in.bad(), s.source.string() + ": cannot read the scene file");
  text += fmt::format("\n--size {} --fps {} --duration {} --speed {} --backend {} --msaa {} {}",
                      f.size, f.fps ? fmt::format("{:.17g}", *f.fps) : "", f.duration,
                      f.speed ? fmt::format("{:.17g}", *f.speed) : "", f.backend,
                      f.msaa ? std::to_string(*f.msaa) : "", kVersion);
  return media::sha256_hex(text).substr(0, 16);
}

// A path from a flag: as written, or with -o DIR inside DIR (which is made), checked like a
// scene's output path (relative, no "..").
std::filesystem::path flag_path(const RenderFlags& f, const std::string& p, const char* flag) {
  if (f.output_dir_option->count() == 0) return p;
  std::filesystem::create_directories(f.output_dir);
  return scene::resolve_output_path(f.output_dir, p, flag);
}

// From the flags when --png, --mp4 or --frames is given (paths as the user wrote them, or inside
// -o DIR), else the scene's [[output]] list inside the output folder.
pipeline::RenderPlan make_plan(const RenderFlags& f, const scene::Scene& s) {
  if (f.png.empty() && f.mp4.empty() && f.frames.empty()) {
    require_input(f.at.empty(), "--at: only with --png");
    require_input(f.segment.empty(), "--segment: only with --mp4 (and without --png or --frames)");
    return pipeline::plan_scene_outputs(s, f.output_dir, f.size.empty(), f.quiet);
  }
  pipeline::RenderPlan plan;
  const bool inside = f.output_dir_option->count() > 0;
  auto path = [&](const std::string& p, const char* flag) { return flag_path(f, p, flag); };
  if (!f.png.empty()) {
    plan.add_still(s, f.at.empty() ? s.simulation.duration : parse_time(f.at, "--at"),
                   path(f.png, "--png"), 0, 0);
    // A still is an instant unless --shutter asks for an exposure.
    if (!f.shutter.empty()) plan.stills.back().shutter_deg = s.rendering.animation.shutter_deg;
  }
  if (!f.mp4.empty()) plan.animation_job(s, f.quiet).mp4 = path(f.mp4, "--mp4");
  if (!f.segment.empty()) {
    require_input(!f.mp4.empty() && f.frames.empty() && f.png.empty(),
                  "--segment: only with --mp4 (and without --png or --frames)");
    pipeline::AnimationJob& job = plan.animation_job(s, f.quiet);
    job.segment = options::parse_part(f.segment, "--segment");
    job.render = render_id(f, s);
  }
  if (!f.frames.empty()) plan.animation_job(s, f.quiet).frames_dir = path(f.frames, "--frames");
  if (inside) plan.confine_to(f.output_dir);
  return plan;
}

int report(const pipeline::AnimationResult& r) {
  if (r.interrupted) {
    std::cerr << fmt::format("render: interrupted by {} after {} of {} frames; kept {}\n",
                             interrupt_signal_name(), r.frames, r.frames_planned, r.summary);
    return kExitInterrupted;
  }
  return kExitSuccess;
}

void say(const std::string& line) {
  std::cerr << line << "\n";
}

// The scene drawn beside `left` ([animation].beside, or the second scene of --side-by-side),
// with the same flags applied, checked by pipeline::check_beside.
scene::Scene load_right(const RenderFlags& f, const std::filesystem::path& file,
                        const scene::Scene& left) {
  scene::Scene right = scene::load_scene(file);
  apply_overrides(f, right);
  pipeline::check_beside(left, right);
  return right;
}

int run_one(const RenderFlags& f, const std::string& file) {
  scene::Scene s = scene::load_scene(file);
  apply_overrides(f, s);
  const pipeline::RenderPlan plan = make_plan(f, s);
  std::optional<scene::Scene> right;
  if (plan.animation && !s.rendering.animation.beside.empty())
    right = load_right(f, s.rendering.animation.beside, s);
  return report(pipeline::run_plan(s, plan, say, right ? &*right : nullptr));
}

// toptrace render A.toml B.toml --side-by-side out.mp4 [--frames DIR]
int run_side_by_side(const RenderFlags& f) {
  require_input(f.scenes.size() == 2,
                fmt::format("--side-by-side: found {} scene{}, expected two scenes (left and "
                            "right)",
                            f.scenes.size(), f.scenes.size() == 1 ? "" : "s"));
  require_input(f.png.empty() && f.mp4.empty(),
                "--side-by-side: expected no --png or --mp4 with it (it is the video)");
  require_input(std::filesystem::path(f.side_by_side).extension() == ".mp4",
                fmt::format("--side-by-side: found \"{}\", expected a file name ending in .mp4",
                            f.side_by_side));
  scene::Scene left = scene::load_scene(f.scenes[0]);
  apply_overrides(f, left);
  left.rendering.animation.beside.clear();
  const scene::Scene right = load_right(f, f.scenes[1], left);
  auto path = [&](const std::string& p, const char* flag) { return flag_path(f, p, flag); };
  pipeline::RenderPlan plan;
  pipeline::AnimationJob& job = plan.animation_job(left, f.quiet);
  job.mp4 = path(f.side_by_side, "--side-by-side");
  if (!f.frames.empty()) job.frames_dir = path(f.frames, "--frames");
  if (f.output_dir_option->count() > 0) plan.confine_to(f.output_dir);
  return report(pipeline::run_plan(left, plan, say, &right));
}

int run(const RenderFlags& f) {
  if (!f.side_by_side.empty()) return run_side_by_side(f);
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
  f->output_dir_option =
      cmd->add_option("-o,--output-dir", f->output_dir,
                      "Folder for the scene's [[output]] list (and for --png/--mp4/--frames "
                      "paths, when given)")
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
  cmd->add_option("--shutter", f->shutter,
                  "Exposure per frame as an angle of the frame interval (degrees, or with a "
                  "unit; default 180, 0: an instant); with --png, the still's exposure");
  cmd->add_option("--plot", f->plot,
                  "Inset strip chart: comma-separated theta, phi_dot, psi_dot, energy_error "
                  "(or none)");
  cmd->add_option("--side-by-side", f->side_by_side,
                  "Render the two scenes given side by side, on one clock, into FILE (MP4)");
  cmd->add_option("--backend", f->backend, "OpenGL backend: osmesa (default) or egl");
  cmd->add_option("--msaa", f->msaa, "Samples per pixel: 1, 2, 4 or 8");
  cmd->add_option("--segment", f->segment,
                  "With --mp4: render only segment I/N of the animation (whole GOPs, starting on "
                  "a key frame); join the segments with `toptrace merge`");
  cmd->add_flag("-q,--quiet", f->quiet, "No progress output");
  cmd->footer(
      "Examples:\n"
      "  toptrace render scenes/awakened_n10.toml                 # the scene's [[output]] list "
      "into output/\n"
      "  toptrace render scenes/*.toml -o output/scenes           # every shipped scene\n"
      "  toptrace render scenes/horizontal.toml --png h.png --at 0.5 --size 1920x1080\n"
      "  toptrace render scenes/fast_top.toml --mp4 fast.mp4 --fps 60 --speed 0.25 --duration 2\n"
      "  toptrace render scenes/awakened_n10.toml --mp4 a.mp4 --plot theta,energy_error\n"
      "  toptrace render scenes/awakened_n10.toml scenes/awakened_n20.toml --side-by-side "
      "n10_n20.mp4\n"
      "  toptrace render scenes/fast_top.toml --mp4 part2.mp4 --segment 2/4   # then toptrace "
      "merge\n"
      "Ctrl-C during an animation finishes the MP4 with the frames so far (exit code 130).");
  cmd->callback([f] {
    const int code = run(*f);
    if (code != kExitSuccess) throw CLI::RuntimeError(code);
  });
}

}  // namespace toptrace::app
