#include "pipeline/render_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <thread>

#include "options/checks.hpp"
#include "physics/integrator.hpp"
#include "pipeline/memory_estimate.hpp"
#include "scene/output_path.hpp"
#include "scene/scene_motion.hpp"
#include "scene/work_estimate.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::pipeline {

void RenderPlan::add_still(const scene::Scene& s, double t, std::filesystem::path path, int w,
                           int h) {
  const double end = s.simulation.duration;
  require_input(
      t >= 0 && t <= end,
      fmt::format("still at t = {} s: expected 0 <= t <= the scene's duration ({} s)", t, end));
  stills.push_back({t, std::move(path), w, h, 0, {}});
  t_end = std::max(t_end, t);
}

AnimationJob& RenderPlan::animation_job(const scene::Scene& s, bool quiet) {
  if (!animation) animation = AnimationJob{};
  animation->quiet = quiet;
  t_end = std::max(t_end, scene::animation_span(s));
  return *animation;
}

GltfJob& RenderPlan::gltf_job(const scene::Scene& s, std::filesystem::path path) {
  require_input(!gltf, "expected at most one glTF file per scene");
  gltf = GltfJob{std::move(path), {}};
  t_end = std::max(t_end, scene::animation_span(s));
  return *gltf;
}

void RenderPlan::confine_to(const std::filesystem::path& root) {
  for (StillJob& still : stills) still.confined_to = root;
  if (gltf) gltf->confined_to = root;
  if (animation) animation->confined_to = root;
}

RenderPlan plan_scene_outputs(const scene::Scene& s, const std::filesystem::path& dir,
                              bool keep_sizes, bool quiet) {
  RenderPlan plan;  // the folders are made by the writer, when a file is whole
  const std::string where = s.source.string() + ": output";
  if (s.rendering.outputs.empty()) {
    plan.add_still(s, s.simulation.duration, dir / (s.source.stem().string() + ".png"), 0, 0);
    plan.confine_to(dir);
    return plan;
  }
  for (const scene::OutputDef& o : s.rendering.outputs) {
    const std::filesystem::path path = scene::resolve_output_path(dir, o.path.string(), where);
    const int w = keep_sizes ? o.width.value_or(0) : 0, h = keep_sizes ? o.height.value_or(0) : 0;
    switch (o.kind) {
      case scene::OutputDef::Kind::Png:
        plan.add_still(s, o.at, path, w, h);
        plan.stills.back().shutter_deg = o.shutter_deg;
        break;
      case scene::OutputDef::Kind::Mp4: {
        AnimationJob& job = plan.animation_job(s, quiet);
        require_input(job.mp4.empty(), where + ": expected at most one mp4 output per scene");
        job.mp4 = path;
        job.width = w;
        job.height = h;
        break;
      }
      case scene::OutputDef::Kind::Gltf:
        plan.gltf_job(s, path);
        break;
      case scene::OutputDef::Kind::Frames: {
        AnimationJob& job = plan.animation_job(s, quiet);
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
  plan.t_end = scene::latest_output_time(s);  // the rule the golden tests simulate by, too
  plan.confine_to(dir);
  return plan;
}

namespace {

int hardware_cores() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// The trajectory the pictures need, or an error naming the scene and the time reached.
SceneRenderer simulated_renderer(const scene::Scene& s, double t_end) {
  try {
    return SceneRenderer(s, t_end);
  } catch (const physics::IntegrationError& e) {
    throw RuntimeError(fmt::format("{}: {} (of {:g} s)", s.source.string(), e.what(), t_end));
  }
}

// The scene drawn beside `s`: `given`, else the one [animation].beside names (loaded into
// `loaded` and checked), else none; none without an animation.
const scene::Scene* beside_of(const scene::Scene& s, const RenderPlan& plan,
                              const scene::Scene* given, std::optional<scene::Scene>& loaded) {
  if (!plan.animation) return nullptr;
  if (given || s.rendering.animation.beside.empty()) return given;
  loaded = scene::load_scene(s.rendering.animation.beside);
  check_beside(s, *loaded);
  return &*loaded;
}

}  // namespace

MemoryEstimate estimate_plan_memory(const scene::Scene& s, const RenderPlan& plan,
                                    const scene::Scene* beside) {
  std::optional<scene::Scene> loaded;
  return estimate_memory(s, plan, beside_of(s, plan, beside, loaded), hardware_cores());
}

void check_plan_memory(const scene::Scene& s, const RenderPlan& plan, const scene::Scene* beside) {
  // A top too fast for its duration first, in the words of every command (exit code 2).
  scene::check_motion_work(s, plan.t_end, true);
  if (plan.animation && beside)
    scene::check_motion_work(*beside, scene::animation_span(*beside), true);
  if (const std::optional<AvailableMemory> limit = memory_limit_of(plan))
    check_memory(s, estimate_plan_memory(s, plan, beside), *limit);
}

std::optional<AvailableMemory> memory_limit_of(const RenderPlan& plan) {
  return plan.memory_limit ? plan.memory_limit : available_memory();
}

void check_beside(const scene::Scene& left, const scene::Scene& right) {
  require_input(right.rendering.animation.beside.empty(),
                fmt::format("{}: animation.beside: found a scene beside {}, which is itself drawn "
                            "beside {}; expected at most two scenes side by side",
                            right.source.string(), right.source.string(), left.source.string()));
  if (const options::Problem p =
          options::check_same_clock(left.rendering.animation, left.source.string(),
                                    right.rendering.animation, right.source.string()))
    throw InputError("side by side: " + *p);
}

AnimationResult run_plan(const scene::Scene& s, const RenderPlan& plan,
                         const std::function<void(const std::string&)>& say,
                         const scene::Scene* beside) {
  std::optional<scene::Scene> loaded;
  beside = beside_of(s, plan, beside, loaded);
  check_plan_memory(s, plan, beside);
  const SceneRenderer renderer = simulated_renderer(s, plan.t_end);
  std::size_t stills = 0;
  for (const StillJob& job : plan.stills) {
    if (interrupted()) {  // what is written stays whole; the rest is not begun
      AnimationResult r;
      r.interrupted = true;
      r.summary = fmt::format("the {} of {} stills written before it", stills, plan.stills.size());
      return r;
    }
    say(renderer.still(job));
    ++stills;
  }
  if (plan.gltf)
    say("wrote " + plan.gltf->path.string() + ": " +
        gltf::describe(renderer.gltf(*plan.gltf).stats));
  if (!plan.animation) return {};
  AnimationResult r;
  if (beside) {
    const SceneRenderer right = simulated_renderer(*beside, scene::animation_span(*beside));
    r = renderer.animate_beside(right, *plan.animation);
  } else {
    r = renderer.animate(*plan.animation);
  }
  if (!r.interrupted) say("wrote " + r.summary);
  return r;
}

}  // namespace toptrace::pipeline
