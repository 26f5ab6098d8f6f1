#include "pipeline/output_writers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>

#include "gltf/rotation_keys.hpp"
#include "media/frame_sink.hpp"
#include "media/png.hpp"
#include "media/x264_tuning.hpp"
#include "render/renderer.hpp"
#include "scene/scene_motion.hpp"

namespace toptrace::pipeline {
namespace {

std::uint64_t memory_bytes(double x) {
  return static_cast<std::uint64_t>(std::max(x, 0.0));
}

std::string write_still(const SceneRenderer& renderer, const PlannedOutput& o,
                        const std::filesystem::path& confined_to, std::optional<gltf::Glb>&) {
  return renderer.still({o.t, o.path, o.width, o.height, o.shutter_deg, confined_to});
}

// The still's image buffers and the trace up to its time.
MemoryPart still_memory(const OutputMemoryContext& c, const PlannedOutput& o) {
  const options::RenderOptions r = sized_render_options(c.scene, o.width, o.height);
  return {fmt::format("{}x{} still", r.width, r.height),
          render::renderer_memory_bytes(r) + media::png_memory_bytes(r.width, r.height) +
              memory_bytes(trace_bytes(c.motion, o.t, 0))};
}

void mp4_into_animation(AnimationJob& job, const PlannedOutput& o) {
  job.mp4 = o.path;
  job.width = o.width;
  job.height = o.height;
}

// The encoder's buffers at the animation's size.
MemoryPart mp4_memory(const OutputMemoryContext& c, const PlannedOutput&) {
  const std::string& preset = c.scene.rendering.animation.preset;
  return {"MP4 preset " + preset,
          media::x264_memory_bytes(c.frames_size.width, c.frames_size.height, preset, c.cores)};
}

void frames_into_animation(AnimationJob& job, const PlannedOutput& o) {
  job.frames_dir = o.path;
  if (job.mp4.empty()) {  // the MP4's size is the animation's when there is one
    job.width = o.width;
    job.height = o.height;
  }
}

MemoryPart frames_memory(const OutputMemoryContext& c, const PlannedOutput&) {
  return {"PNG frames", media::png_sequence_memory_bytes(c.frames_size.width, c.frames_size.height,
                                                         media::PngSequenceOptions{}, c.cores)};
}

std::string write_gltf(const SceneRenderer& renderer, const PlannedOutput& o,
                       const std::filesystem::path& confined_to, std::optional<gltf::Glb>& glb) {
  glb = renderer.gltf({o.path, confined_to});
  return "wrote " + o.path.string() + ": " + gltf::describe(glb->stats);
}

// The whole trace and the rotation keys, and the file's bytes.
MemoryPart gltf_memory(const OutputMemoryContext& c, const PlannedOutput&) {
  const double span = scene::animation_span(c.scene);
  return {"glTF file",
          memory_bytes(gltf::glb_memory_bytes(gltf::rotation_keys_bound(span, c.motion.omega),
                                              trace_points(c.motion, span)))};
}

// One row per kind, in the order of scene::OutputDef::Kind.
constexpr std::array<OutputWriter, scene::kOutputKindCount> kOutputWriters = {{
    {scene::OutputDef::Kind::Png, write_still, nullptr, still_memory},
    {scene::OutputDef::Kind::Mp4, nullptr, mp4_into_animation, mp4_memory},
    {scene::OutputDef::Kind::Frames, nullptr, frames_into_animation, frames_memory},
    {scene::OutputDef::Kind::Gltf, write_gltf, nullptr, gltf_memory},
}};

// Each row is the scene layer's row of the same index, and writes as its kind shows: a file of
// its own (Instant, Motion) or a part of the animation (Frames).
constexpr bool writers_follow_the_kinds() {
  for (std::size_t i = 0; i < kOutputWriters.size(); ++i) {
    const OutputWriter& w = kOutputWriters[i];
    if (static_cast<std::size_t>(w.kind) != i || !w.memory) return false;
    const bool frames = scene::kOutputKinds[i].shows == scene::OutputShows::Frames;
    if (frames != (w.into_animation != nullptr) || frames == (w.write != nullptr)) return false;
  }
  return true;
}
static_assert(writers_follow_the_kinds(),
              "kOutputWriters[i] must write scene::OutputDef::Kind i as it shows");

}  // namespace

const OutputWriter& output_writer(scene::OutputDef::Kind kind) {
  return kOutputWriters.at(static_cast<std::size_t>(kind));
}

}  // namespace toptrace::pipeline
