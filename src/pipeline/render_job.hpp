#pragma once
// Wires the stages for pictures: scene → trajectory → frames (viz) → renderer → PNG / MP4.
// No physics, frame composition or GL of its own: it samples, asks viz for frames, renders and
// hands the images on.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "gltf/motion_glb.hpp"
#include "options/part.hpp"
#include "options/render_options.hpp"
#include "physics/sampling.hpp"
#include "scene/scene.hpp"

namespace toptrace::pipeline {

struct StillJob {
  double t = 0;                // simulated time, s
  std::filesystem::path path;  // the PNG to write
  int width = 0;               // px (0: the scene's [render].size)
  int height = 0;
  double shutter_deg = 0;  // exposure as an angle of [animation]'s frame interval (0: an instant)
  // The output folder `path` must stay inside (no symbolic link in it followed); empty: none.
  std::filesystem::path confined_to;
};

struct AnimationJob {
  std::filesystem::path mp4;         // empty: no MP4
  std::filesystem::path frames_dir;  // empty: no PNG sequence
  int width = 0;                     // px (0: the scene's [render].size)
  int height = 0;
  bool quiet = false;  // no progress on stderr
  // The output folder the MP4 and the frames must stay inside (see StillJob); empty: none.
  std::filesystem::path confined_to;
  // Only this segment of the MP4's frames (media/mp4_segments.hpp), tagged with `render` so
  // `toptrace merge` joins only segments of one render; needs an MP4 and no frame folder.
  std::optional<options::Part> segment;
  std::string render;
  // The outputs are whole or absent: SIGINT/SIGTERM discards them instead of finishing them
  // with the frames so far (a segment, always; a sweep job's and a figure set's videos: what a
  // later step takes as complete). A plain render keeps its shorter, playable video.
  bool whole_or_nothing = false;
};

struct GltfJob {
  std::filesystem::path path;  // the .glb to write: the motion over the animation's span
  // The output folder `path` must stay inside (see StillJob); empty: none.
  std::filesystem::path confined_to;
};

struct AnimationResult {
  std::int64_t frames = 0;          // frames written
  std::int64_t frames_planned = 0;  // of this job (a segment's own)
  bool interrupted = false;         // SIGINT/SIGTERM stopped it early (outputs hold what was done)
  bool discarded = false;           // interrupted, and the outputs were whole_or_nothing: none
  std::string summary;              // what was written, for the user
};

// The scene's [render] options, with width/height replaced where > 0.
options::RenderOptions sized_render_options(const scene::Scene& s, int width, int height);

// Simulates the scene once, up to the latest time any job needs, and renders from that.
class SceneRenderer {
 public:
  // `t_end`: the last simulated time that will be asked for, s.
  SceneRenderer(const scene::Scene& scene, double t_end);

  // Renders viz::still_frame at job.t and writes it (atomically). Returns what was written.
  std::string still(const StillJob& job) const;
  // Writes the motion over the animation's span as a binary glTF (gltf/motion_glb.hpp,
  // atomically) and returns the file's bytes and numbers.
  gltf::Glb gltf(const GltfJob& job) const;
  // Renders the frames of viz::AnimationFrames; rendering and encoding overlap. SIGINT/SIGTERM
  // finish the outputs with the frames so far.
  AnimationResult animate(const AnimationJob& job) const;
  // The same with `right` beside this scene (viz::SideBySideFrames), at this scene's size,
  // codec settings and title metadata. InputError when the two clocks differ.
  AnimationResult animate_beside(const SceneRenderer& right, const AnimationJob& job) const;

  const scene::Scene& scene() const { return scene_; }

  // The scene's [render] options, with width/height replaced where > 0.
  options::RenderOptions render_options(int width, int height) const;
  const physics::Trajectory& trajectory() const { return trajectory_; }

 private:
  const scene::Scene& scene_;
  physics::Trajectory trajectory_;
};

}  // namespace toptrace::pipeline
