#include "pipeline/render_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <thread>
#include <utility>

#include "options/checks.hpp"
#include "physics/integrator.hpp"
#include "pipeline/memory_estimate.hpp"
#include "pipeline/output_writers.hpp"
#include "scene/output_path.hpp"
#include "scene/scene_motion.hpp"
#include "scene/work_estimate.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::pipeline {

PlannedOutput& RenderPlan::add(const scene::Scene& s, scene::OutputDef::Kind kind,
                               std::filesystem::path path, int w, int h) {
  const scene::OutputKindSpec& spec = scene::output_kind_spec(kind);
  if (!spec.at_most_one.empty())
    for (const PlannedOutput& o : outputs)
      require_input(o.kind != kind, fmt::format("{}: found a second output of kind = \"{}\", {}",
                                                s.source.string(), spec.name, spec.at_most_one));
  PlannedOutput o{kind, std::move(path), w, h, s.simulation.duration, 0};
  if (spec.shows != scene::OutputShows::Instant) t_end = std::max(t_end, scene::animation_span(s));
  outputs.push_back(std::move(o));
  return outputs.back();
}

PlannedOutput& RenderPlan::add_still(const scene::Scene& s, double t, std::filesystem::path path,
                                     int w, int h) {
  const double end = s.simulation.duration;
  require_input(
      t >= 0 && t <= end,
      fmt::format("still at t = {} s: expected 0 <= t <= the scene's duration ({} s)", t, end));
  PlannedOutput& o = add(s, scene::OutputDef::Kind::Png, std::move(path), w, h);
  o.t = t;
  t_end = std::max(t_end, t);
  return o;
}

bool RenderPlan::animates() const {
  return std::any_of(outputs.begin(), outputs.end(), [](const PlannedOutput& o) {
    return scene::output_kind_spec(o.kind).shows == scene::OutputShows::Frames;
  });
}

std::vector<const PlannedOutput*> RenderPlan::in_writing_order() const {
  std::vector<const PlannedOutput*> order;
  for (const PlannedOutput& o : outputs) order.push_back(&o);
  std::stable_sort(order.begin(), order.end(), [](const PlannedOutput* a, const PlannedOutput* b) {
    const auto rank = [](const PlannedOutput* o) {
      return std::pair(scene::output_kind_spec(o->kind).shows, o->kind);
    };
    return rank(a) < rank(b);
  });
  return order;
}

AnimationJob RenderPlan::animation_job() const {
  AnimationJob job;
  for (const PlannedOutput* o : in_writing_order())
    if (const auto into = output_writer(o->kind).into_animation) into(job, *o);
  job.quiet = animation.quiet;
  job.confined_to = confined_to;
  job.segment = animation.segment;
  job.render = animation.render;
  job.whole_or_nothing = animation.whole_or_nothing;
  return job;
}

RenderPlan plan_scene_outputs(const scene::Scene& s, const std::filesystem::path& dir,
                              bool keep_sizes, bool quiet) {
  RenderPlan plan;  // the folders are made by the writer, when a file is whole
  plan.animation.quiet = quiet;
  const std::string where = s.source.string() + ": output";
  if (s.rendering.outputs.empty()) {
    plan.add_still(s, s.simulation.duration, dir / (s.source.stem().string() + ".png"), 0, 0);
    plan.confine_to(dir);
    return plan;
  }
  for (const scene::OutputDef& o : s.rendering.outputs) {
    const std::filesystem::path path = scene::resolve_output_path(dir, o.path.string(), where);
    const int w = keep_sizes ? o.width.value_or(0) : 0, h = keep_sizes ? o.height.value_or(0) : 0;
    PlannedOutput& out = plan.add(s, o.kind, path, w, h);
    out.t = o.at;
    out.shutter_deg = o.shutter_deg;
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
  if (!plan.animates()) return nullptr;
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
  if (plan.animates() && beside)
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
                         const scene::Scene* beside, const OutputWritten& written) {
  std::optional<scene::Scene> loaded;
  beside = beside_of(s, plan, beside, loaded);
  check_plan_memory(s, plan, beside);
  const SceneRenderer renderer = simulated_renderer(s, plan.t_end);
  // The stills, then the files of the whole motion, each through its kind's writer.
  const std::vector<const PlannedOutput*> order = plan.in_writing_order();
  const auto stills = static_cast<std::size_t>(
      std::count_if(order.begin(), order.end(), [](const PlannedOutput* o) {
        return scene::output_kind_spec(o->kind).shows == scene::OutputShows::Instant;
      }));
  std::size_t written_stills = 0;
  for (const PlannedOutput* o : order) {
    const OutputWriter& writer = output_writer(o->kind);
    if (!writer.write) continue;  // a part of the animation, below
    const bool instant = scene::output_kind_spec(o->kind).shows == scene::OutputShows::Instant;
    if (instant && interrupted()) {  // what is written stays whole; the rest is not begun
      AnimationResult r;
      r.interrupted = true;
      r.summary = fmt::format("the {} of {} stills written before it", written_stills, stills);
      return r;
    }
    std::optional<gltf::Glb> glb;
    say(writer.write(renderer, *o, plan.confined_to, glb));
    if (written) written(renderer, *o, glb ? &*glb : nullptr);
    if (instant) ++written_stills;
  }
  if (!plan.animates()) return {};
  const AnimationJob job = plan.animation_job();
  AnimationResult r;
  if (beside) {
    const SceneRenderer right = simulated_renderer(*beside, scene::animation_span(*beside));
    r = renderer.animate_beside(right, job);
  } else {
    r = renderer.animate(job);
  }
  if (!r.interrupted) say("wrote " + r.summary);
  return r;
}

}  // namespace toptrace::pipeline
