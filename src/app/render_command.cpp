// The work of `toptrace render` (in the drawing module): the flags applied to each scene and its
// stills and animations written through the pipeline.
#include "app/render_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/exit_codes.hpp"
#include "media/sha256.hpp"
#include "options/byte_size.hpp"
#include "options/checks.hpp"
#include "options/image_size.hpp"
#include "options/names.hpp"
#include "options/part.hpp"
#include "physics/integrator.hpp"
#include "pipeline/memory_estimate.hpp"
#include "pipeline/render_plan.hpp"
#include "scene/output_kinds.hpp"
#include "scene/output_path.hpp"
#include "scene/scene.hpp"
#include "scene/scene_motion.hpp"
#include "scene/units.hpp"
#include "toptrace/version.hpp"
#include "util/angles.hpp"
#include "util/available_memory.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"
#include "util/interrupt.hpp"
#include "util/same_file.hpp"

namespace toptrace::app {
namespace {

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
  const double deg = *q.value * kDegPerRad;
  refuse("--shutter", options::check_range("shutter", deg, options::kShutter));
  return deg;
}

// "theta,energy_error" (or "none"): each name and the list checked like [animation].plot.
std::vector<std::string> parse_plot(const std::string& text) {
  std::vector<std::string> strips;
  if (text == "none") return strips;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string name = text.substr(from, comma - from);
    refuse("--plot", options::check_plot_name(name));
    strips.push_back(name);
    refuse("--plot", options::check_plot_list(strips));
    from = comma + 1;
  }
  return strips;
}

// "1280x720": the rule and the words of a scene's size = "..." (options/image_size.hpp).
void parse_size(const std::string& text, int& width, int& height) {
  options::ImageSize size;
  refuse("--size", options::parse_image_size(text, size));
  width = size.width;
  height = size.height;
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
    r.animation.speed_written = true;
  }
  if (!f.length.empty()) {
    const double length = parse_time(f.length, "--length");
    refuse("--length", options::check_range("length", length, options::kLength));
    r.animation.length = length;
  }
  if (!f.duration.empty()) {
    const double d = parse_time(f.duration, "--duration");
    refuse("--duration", options::check_range("duration", d, options::kDuration));
    r.animation.duration = d;
    r.animation.duration_derived = false;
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
  // Duration, speed and length related again, with the flags' values (resolve_length).
  if (const auto problem = options::resolve_length(r.animation, s.simulation.duration)) {
    const std::string flag = !f.length.empty()     ? "--length"
                             : f.speed             ? "--speed"
                             : !f.duration.empty() ? "--duration"
                             : f.fps               ? "--fps"
                                                   : "--length";
    throw InputError(flag + ": " + problem->message);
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
  std::string text = read_input_file(s.source, kMaxTextInputBytes, "scene file");
  text += fmt::format("\n--size {} --fps {} --duration {} --speed {} --backend {} --msaa {} {}",
                      f.size, f.fps ? fmt::format("{:.17g}", *f.fps) : "", f.duration,
                      f.speed ? fmt::format("{:.17g}", *f.speed) : "", f.backend,
                      f.msaa ? std::to_string(*f.msaa) : "", kVersion);
  if (!f.length.empty()) text += " --length " + f.length;  // absent: the id is as before
  return media::sha256_hex(text).substr(0, 16);
}

// A path from a flag: as written, or with -o DIR inside DIR (made by the writer once a file is
// whole), checked like a scene's output path (relative, no "..").
std::filesystem::path flag_path(const RenderFlags& f, const std::string& p, const char* flag) {
  if (!f.output_dir_given) return p;
  return scene::resolve_output_path(f.output_dir, p, flag);
}

// Before any work: no output of the plan is one of the scene files it reads.
void refuse_outputs_among_inputs(const pipeline::RenderPlan& plan,
                                 const std::vector<std::filesystem::path>& inputs) {
  for (const pipeline::PlannedOutput* o : plan.in_writing_order())
    refuse_output_among_inputs(o->path, inputs, "render");
}

// "--gltf: found \"m.gltf\", expected a file name ending in .glb (binary glTF 2.0)": the rule of
// [[output]] paths (scene::output_path_problem), for a flag.
void refuse_flag_path(const char* flag, const std::string& path, scene::OutputDef::Kind kind) {
  if (const std::optional<std::string> problem = scene::output_path_problem(kind, path))
    throw InputError(fmt::format("{}: found \"{}\", {}", flag, path, *problem));
}

// --max-memory, when given.
std::optional<AvailableMemory> memory_limit(const RenderFlags& f) {
  if (f.max_memory.empty()) return std::nullopt;
  return AvailableMemory{options::parse_byte_size(f.max_memory, "--max-memory"),
                         "--max-memory " + f.max_memory};
}

// From the flags when --png, --mp4, --frames or --gltf is given (paths as the user wrote them, or
// inside -o DIR), else the scene's [[output]] list inside the output folder.
pipeline::RenderPlan make_plan(const RenderFlags& f, const scene::Scene& s) {
  if (f.png.empty() && f.mp4.empty() && f.frames.empty() && f.gltf.empty()) {
    require_input(f.at.empty(), "--at: only with --png");
    require_input(f.segment.empty(),
                  "--segment: only with --mp4 (and without --png, --frames or --gltf)");
    pipeline::RenderPlan plan =
        pipeline::plan_scene_outputs(s, f.output_dir, f.size.empty(), f.quiet);
    plan.memory_limit = memory_limit(f);
    return plan;
  }
  require_input(f.at.empty() || !f.png.empty(), "--at: only with --png");
  pipeline::RenderPlan plan;
  plan.memory_limit = memory_limit(f);
  const bool inside = f.output_dir_given;
  auto path = [&](const std::string& p, const char* flag) { return flag_path(f, p, flag); };
  if (!f.png.empty()) {
    plan.add_still(s, f.at.empty() ? s.simulation.duration : parse_time(f.at, "--at"),
                   path(f.png, "--png"), 0, 0);
    // A still is an instant unless --shutter asks for an exposure.
    if (!f.shutter.empty()) plan.outputs.back().shutter_deg = s.rendering.animation.shutter_deg;
  }
  if (!f.gltf.empty()) {
    refuse_flag_path("--gltf", f.gltf, scene::OutputDef::Kind::Gltf);
    plan.add(s, scene::OutputDef::Kind::Gltf, path(f.gltf, "--gltf"));
  }
  plan.animation.quiet = f.quiet;
  if (!f.mp4.empty()) plan.add(s, scene::OutputDef::Kind::Mp4, path(f.mp4, "--mp4"));
  if (!f.segment.empty()) {
    require_input(!f.mp4.empty() && f.frames.empty() && f.png.empty() && f.gltf.empty(),
                  "--segment: only with --mp4 (and without --png, --frames or --gltf)");
    plan.animation.segment = options::parse_part(f.segment, "--segment");
    plan.animation.render = render_id(f, s);
  }
  if (!f.frames.empty()) plan.add(s, scene::OutputDef::Kind::Frames, path(f.frames, "--frames"));
  if (inside) plan.confine_to(f.output_dir);
  return plan;
}

// --estimate-memory: "scene.toml: needs about 1.2 GiB (...) = 1288490188 bytes; 20 GiB available
// (MemAvailable in /proc/meminfo)" on stdout.
int print_estimate(const scene::Scene& s, const pipeline::RenderPlan& plan,
                   const scene::Scene* beside) {
  const pipeline::MemoryEstimate e = pipeline::estimate_plan_memory(s, plan, beside);
  const std::optional<AvailableMemory> limit = pipeline::memory_limit_of(plan);
  std::cout << fmt::format(
      "{}: needs about {} = {} bytes; {}\n", s.source.string(), e.describe(), e.total(),
      limit ? fmt::format("{} available ({})", options::format_bytes(limit->bytes), limit->source)
            : "the memory available is unknown");
  return kExitSuccess;
}

int report(const pipeline::AnimationResult& r) {
  if (r.interrupted) {
    if (r.frames_planned == 0)  // between stills
      std::cerr << fmt::format("render: interrupted by {}; kept {}\n", interrupt_signal_name(),
                               r.summary);
    else if (r.discarded)
      std::cerr << fmt::format(
          "render: interrupted by {} after {} of {} frames; wrote nothing: "
          "a segment is written whole or not at all\n",
          interrupt_signal_name(), r.frames, r.frames_planned);
    else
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
  if (plan.animates() && !s.rendering.animation.beside.empty())
    right = load_right(f, s.rendering.animation.beside, s);
  if (f.estimate_memory) return print_estimate(s, plan, right ? &*right : nullptr);
  std::vector<std::filesystem::path> inputs = {s.source};
  if (right) inputs.push_back(right->source);
  refuse_outputs_among_inputs(plan, inputs);
  return report(pipeline::run_plan(s, plan, say, right ? &*right : nullptr));
}

// toptrace render A.toml B.toml --side-by-side out.mp4 [--frames DIR]
int run_side_by_side(const RenderFlags& f) {
  require_input(f.scenes.size() == 2,
                fmt::format("--side-by-side: found {} scene{}, expected two scenes (left and "
                            "right)",
                            f.scenes.size(), f.scenes.size() == 1 ? "" : "s"));
  require_input(f.png.empty() && f.mp4.empty() && f.gltf.empty(),
                "--side-by-side: expected no --png, --mp4 or --gltf with it (it is the video)");
  refuse_flag_path("--side-by-side", f.side_by_side, scene::OutputDef::Kind::Mp4);
  scene::Scene left = scene::load_scene(f.scenes[0]);
  apply_overrides(f, left);
  left.rendering.animation.beside.clear();
  const scene::Scene right = load_right(f, f.scenes[1], left);
  auto path = [&](const std::string& p, const char* flag) { return flag_path(f, p, flag); };
  pipeline::RenderPlan plan;
  plan.memory_limit = memory_limit(f);
  plan.animation.quiet = f.quiet;
  plan.add(left, scene::OutputDef::Kind::Mp4, path(f.side_by_side, "--side-by-side"));
  if (!f.frames.empty()) plan.add(left, scene::OutputDef::Kind::Frames, path(f.frames, "--frames"));
  if (f.output_dir_given) plan.confine_to(f.output_dir);
  if (f.estimate_memory) return print_estimate(left, plan, &right);
  refuse_outputs_among_inputs(plan, {left.source, right.source});
  return report(pipeline::run_plan(left, plan, say, &right));
}

}  // namespace

int RenderCommand::run(const RenderFlags& f) {
  if (!f.side_by_side.empty()) return run_side_by_side(f);
  const bool single = !f.png.empty() || !f.mp4.empty() || !f.frames.empty() || !f.gltf.empty();
  require_input(
      !single || f.scenes.size() == 1,
      fmt::format("--png, --mp4, --frames and --gltf take one scene; found {}", f.scenes.size()));
  for (const std::string& file : f.scenes) {
    const int code = run_one(f, file);
    if (code != kExitSuccess) return code;
  }
  return kExitSuccess;
}

}  // namespace toptrace::app
