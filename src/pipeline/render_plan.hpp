#pragma once
// What a render writes and how far it simulates: the scene's [[output]] list in a folder (what
// `toptrace render SCENE -o DIR` and each job of `toptrace sweep` write), or any stills and
// animation given directly; and running such a plan.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/render_job.hpp"
#include "scene/scene.hpp"
#include "util/available_memory.hpp"

namespace toptrace::pipeline {

struct RenderPlan {
  std::vector<StillJob> stills;
  std::optional<GltfJob> gltf;
  std::optional<AnimationJob> animation;
  double t_end = 0;  // s: how far the scene is simulated
  // The memory the render may use (--max-memory); none: what the machine has left
  // (available_memory()). run_plan refuses, before simulating, a plan estimated to need more.
  std::optional<AvailableMemory> memory_limit;

  // A still at t (InputError unless 0 ≤ t ≤ the scene's duration); the animation job, made on
  // first use (the plan then simulates to the animation's span).
  void add_still(const scene::Scene& s, double t, std::filesystem::path path, int w, int h);
  AnimationJob& animation_job(const scene::Scene& s, bool quiet);
  // The glTF file of the motion (the plan then simulates to the animation's span); InputError
  // when the plan has one already.
  GltfJob& gltf_job(const scene::Scene& s, std::filesystem::path path);
  // Every job's files stay inside `root`: no symbolic link inside it is followed (AtomicFile).
  void confine_to(const std::filesystem::path& root);
};

// The scene's [[output]] list, paths inside `dir` (made by the writer when a file is whole;
// paths are checked relative, without "..", and confined to `dir`), or without outputs one still
// at the duration named after the scene.
// `keep_sizes`: per-output sizes apply (false when the command line set the size).
RenderPlan plan_scene_outputs(const scene::Scene& s, const std::filesystem::path& dir,
                              bool keep_sizes, bool quiet);

// Two scenes side by side ([animation].beside, --side-by-side): InputError unless `right` draws
// nothing beside itself in turn and both run on one clock (options::check_same_clock), the
// message naming both files.
void check_beside(const scene::Scene& left, const scene::Scene& right);

struct MemoryEstimate;
// What run_plan(s, plan, ., beside) is estimated to need at its peak, on this machine.
MemoryEstimate estimate_plan_memory(const scene::Scene& s, const RenderPlan& plan,
                                    const scene::Scene* beside = nullptr);

// The memory the plan may use: plan.memory_limit, else what the machine has left; none when
// that cannot be read.
std::optional<AvailableMemory> memory_limit_of(const RenderPlan& plan);

// InputError (memory_estimate.hpp's check_memory) when the plan is estimated to need more
// memory than plan.memory_limit or, without one, than the machine has left; nothing when that
// cannot be read. run_plan calls it before simulating.
void check_plan_memory(const scene::Scene& s, const RenderPlan& plan,
                       const scene::Scene* beside = nullptr);

// Runs a plan: its memory checked (memory_estimate.hpp), one simulation, the stills, the glTF
// file, then the animation; SIGINT/SIGTERM (with an InterruptGuard installed) stops it between
// stills or frames, with the result interrupted. `say` gets a line per file
// written; returns the animation's result (frames 0 when there is none). The animation shows
// `beside` to the right of `s` when given, else the scene `s`'s [animation].beside names (loaded
// and checked by check_beside), else `s` alone.
AnimationResult run_plan(const scene::Scene& s, const RenderPlan& plan,
                         const std::function<void(const std::string&)>& say,
                         const scene::Scene* beside = nullptr);

}  // namespace toptrace::pipeline
