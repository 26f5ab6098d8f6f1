#pragma once
// How each output kind (scene/output_kinds.hpp) is written and what memory that needs: one row
// per kind, indexed by scene::OutputDef::Kind and checked against the scene layer's table at
// compile time. run_plan writes a plan's outputs through these rows and estimate_memory adds up
// their memory; nothing else knows a kind's writer. How to add a kind: docs/style.md, "Add an
// output kind".
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "gltf/motion_glb.hpp"
#include "options/render_options.hpp"
#include "pipeline/memory_estimate.hpp"
#include "pipeline/render_job.hpp"
#include "pipeline/render_plan.hpp"
#include "scene/output_kinds.hpp"

namespace toptrace::pipeline {

// What an output's memory is estimated from.
struct OutputMemoryContext {
  const scene::Scene& scene;
  const MotionBound& motion;           // the scene's, to the plan's end
  options::RenderOptions frames_size;  // the animation's size (Frames kinds)
  int cores = 1;
};

struct OutputWriter {
  scene::OutputDef::Kind kind;
  // Instant and Motion kinds: writes the output from the simulated motion (atomically, inside
  // `confined_to` when not empty) and returns the line for the user; a glTF file also hands back
  // its bytes and numbers in `glb`. Frames kinds: nullptr.
  std::string (*write)(const SceneRenderer& renderer, const PlannedOutput& output,
                       const std::filesystem::path& confined_to, std::optional<gltf::Glb>& glb);
  // Frames kinds: the output's part of the one animation job (its path; its size when it sets
  // the animation's). Others: nullptr.
  void (*into_animation)(AnimationJob& job, const PlannedOutput& output);
  // Instant and Motion kinds: the whole job's peak (what is drawn or held while it is written);
  // Frames kinds: what its encoder adds to the animation's frames, its `what` appended to
  // "WxH animation".
  MemoryPart (*memory)(const OutputMemoryContext& context, const PlannedOutput& output);
};

// The row of `kind`.
const OutputWriter& output_writer(scene::OutputDef::Kind kind);

}  // namespace toptrace::pipeline
