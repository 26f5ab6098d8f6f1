#pragma once
// What a render writes and how far it simulates: the scene's [[output]] list in a folder (what
// `toptrace render SCENE -o DIR` and each job of `toptrace sweep` write), or any outputs given
// directly (render's flags, a figure set's video); and running such a plan. A plan is one list of
// outputs, each of a kind of scene/output_kinds.hpp written by its row of
// pipeline/output_writers.hpp: confinement, the check that no output is an input, the memory
// estimate, running and the sweep's listing all walk that list.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gltf/motion_glb.hpp"
#include "options/part.hpp"
#include "pipeline/render_job.hpp"
#include "scene/output_kinds.hpp"
#include "scene/scene.hpp"
#include "util/available_memory.hpp"

namespace toptrace::pipeline {

// One file (or folder) a plan writes.
struct PlannedOutput {
  scene::OutputDef::Kind kind = scene::OutputDef::Kind::Png;
  std::filesystem::path path;
  int width = 0;  // px (0: the scene's [render].size); Frames kinds: the animation's size
  int height = 0;
  double t = 0;            // Instant kinds: the simulated time shown, s
  double shutter_deg = 0;  // Instant kinds: exposure as an angle of [animation]'s frame interval
};

// How the scene's one animation (the outputs of the Frames kinds) is made.
struct AnimationSettings {
  bool quiet = false;  // no progress on stderr
  // Only this segment of the MP4's frames (media/mp4_segments.hpp), tagged with `render`.
  std::optional<options::Part> segment;
  std::string render;
  // Whole or absent under SIGINT/SIGTERM (AnimationJob::whole_or_nothing).
  bool whole_or_nothing = false;
};

struct RenderPlan {
  // What the plan writes, in the order it was asked for.
  std::vector<PlannedOutput> outputs;
  double t_end = 0;  // s: how far the scene is simulated
  // The memory the render may use (--max-memory); none: what the machine has left
  // (available_memory()). run_plan refuses, before simulating, a plan estimated to need more.
  std::optional<AvailableMemory> memory_limit;
  // The folder every output must stay inside: no symbolic link inside it is followed
  // (AtomicFile); empty: none.
  std::filesystem::path confined_to;
  AnimationSettings animation;

  // An output of `kind` at `path`: of a Motion or Frames kind, the plan then simulates to the
  // animation's span (an instant's time is add_still's, or plan_scene_outputs'); InputError for a
  // second one of a kind a scene has at most one of.
  PlannedOutput& add(const scene::Scene& s, scene::OutputDef::Kind kind, std::filesystem::path path,
                     int w = 0, int h = 0);
  // A still at t (InputError unless 0 ≤ t ≤ the scene's duration).
  PlannedOutput& add_still(const scene::Scene& s, double t, std::filesystem::path path, int w,
                           int h);
  // Every output stays inside `root`.
  void confine_to(const std::filesystem::path& root) { confined_to = root; }
  // Whether an output is of a Frames kind: the plan draws the scene's animation.
  bool animates() const;
  // The outputs in the order run_plan writes them (scene::OutputShows, then the kinds' order,
  // then as asked): the stills, the files of the whole motion, the animation's.
  std::vector<const PlannedOutput*> in_writing_order() const;
  // The animation's job: the Frames outputs' paths and size, the settings, the confinement.
  AnimationJob animation_job() const;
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

// Told, by run_plan, of each output of an Instant or Motion kind once it is written, with the
// renderer holding the simulated motion and, for a glTF file, its bytes and numbers (else null):
// what a figure set's video writes beside its files (the page's viewer data, its record).
using OutputWritten =
    std::function<void(const SceneRenderer&, const PlannedOutput&, const gltf::Glb*)>;

// Runs a plan: its memory checked (memory_estimate.hpp), one simulation, the stills, the files
// of the whole motion (glTF), then the animation; SIGINT/SIGTERM (with an InterruptGuard
// installed) stops it between stills or frames, with the result interrupted. `say` gets a line
// per file written; returns the animation's result (frames 0 when there is none). The animation
// shows `beside` to the right of `s` when given, else the scene `s`'s [animation].beside names
// (loaded and checked by check_beside), else `s` alone.
AnimationResult run_plan(const scene::Scene& s, const RenderPlan& plan,
                         const std::function<void(const std::string&)>& say,
                         const scene::Scene* beside = nullptr, const OutputWritten& written = {});

}  // namespace toptrace::pipeline
