#pragma once
// Wires the stages for pictures: scene → trajectory → frames → renderer → PNG / MP4.
// No physics or GL of its own: it samples, builds frames, renders and hands images on.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "physics/invariants.hpp"
#include "physics/sampling.hpp"
#include "render/render_options.hpp"
#include "scene/scene.hpp"
#include "viz/frame_scene.hpp"
#include "viz/trajectory_trace.hpp"

namespace toptrace::app {

struct StillJob {
  double t = 0;                // simulated time, s
  std::filesystem::path path;  // the PNG to write
  int width = 0;               // px (0: the scene's [render].size)
  int height = 0;
};

struct AnimationJob {
  std::filesystem::path mp4;         // empty: no MP4
  std::filesystem::path frames_dir;  // empty: no PNG sequence
  int width = 0;                     // px (0: the scene's [render].size)
  int height = 0;
  bool quiet = false;  // no progress on stderr
};

struct AnimationResult {
  std::int64_t frames = 0;  // frames written
  std::int64_t frames_planned = 0;
  bool interrupted = false;  // SIGINT/SIGTERM stopped it early (outputs hold what was done)
  std::string summary;       // what was written, for the user
};

// Simulates the scene once, up to the latest time any job needs, and renders from that.
class SceneRenderer {
 public:
  // `t_end`: the last simulated time that will be asked for, s.
  SceneRenderer(const scene::Scene& scene, double t_end);
  ~SceneRenderer();

  // Renders one still and writes it (atomically). Returns a line saying what was written.
  std::string still(const StillJob& job) const;
  // Frames at t_k = k · speed / fps, k = 0 … N − 1 with N = round(duration · fps / speed) + 1,
  // so the last frame shows t = duration and the video lasts N / fps s. Rendering and encoding
  // overlap; SIGINT/SIGTERM finish the outputs with the frames so far.
  AnimationResult animate(const AnimationJob& job) const;

  // Number of frames an animation of this scene has.
  std::int64_t frame_count() const;
  // The simulated time of frame k.
  double frame_time(std::int64_t k) const;

  // What still() draws at time t: the trace from 0 to t, the scene's view, no HUD.
  viz::FrameScene still_frame(double t) const;
  // Exactly what animate() draws as frame k of an image `height` px high (0: the scene's
  // [render] height): the trace grown frame by frame up to t_k, the camera turned about its up
  // axis by [animation].orbit · k / fps, the HUD when [animation].hud, sized for the height.
  viz::FrameScene animation_frame(std::int64_t k, int height = 0) const;
  // The scene's [render] options, with width/height replaced where > 0.
  render::RenderOptions render_options(int width, int height) const;

  const physics::Trajectory& trajectory() const { return trajectory_; }

 private:
  class GrowingTrace;
  viz::FrameScene compose(std::int64_t k, const viz::TracePoints& trace, int height) const;

  const scene::Scene& scene_;
  physics::Model model_;
  physics::Trajectory trajectory_;
  physics::InvariantTracker energy_;  // for the HUD's |ΔE|/E
};

// The simulated time span an animation of `scene` shows, s.
double animation_duration(const scene::Scene& scene);

// The HUD text of a frame: t, θ (about k), φ̇, ψ̇ and the relative energy error.
// One line per quantity.
std::string hud_text(const physics::Model& model, const physics::State& state, double t,
                     double relative_energy_error);

}  // namespace toptrace::app
