#pragma once
// Renders golden entries: the frames `toptrace render` draws (viz::still_frame and
// viz::AnimationFrames of the trajectory scene::trajectory_for_pictures gives) drawn by
// render::Renderer at the golden size into memory, and the environment they were drawn in.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "golden_entries.hpp"
#include "options/render_options.hpp"
#include "options/view_options.hpp"
#include "regression/hash_environment.hpp"
#include "scene/scene.hpp"
#include "util/image.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::render {
class Renderer;
class SideBySideRenderer;
}  // namespace toptrace::render
namespace toptrace::physics {
class Trajectory;
}
namespace toptrace::viz {
class AnimationFrames;
class SideBySideFrames;
}  // namespace toptrace::viz

namespace toptrace::golden {

// Golden pictures are small so the suite stays fast: 320x240, 4 samples, OSMesa (llvmpipe).
inline constexpr int kGoldenWidth = 320;
inline constexpr int kGoldenHeight = 240;
inline constexpr int kGoldenMsaa = 4;

// The scene's [render] options (background, labels) at the golden size, msaa and backend.
options::RenderOptions golden_render_options(const scene::Scene& scene);

// One scene, simulated as `toptrace render` does (up to simulated_until(scene)), and its frames
// as viz composes them for the app, so golden pictures are the app's pictures. A scene with
// [animation].beside makes its frames side by side with that scene (viz::SideBySideFrames).
class SceneFrames {
 public:
  explicit SceneFrames(scene::Scene scene);
  ~SceneFrames();
  SceneFrames(SceneFrames&&) noexcept;
  SceneFrames& operator=(SceneFrames&&) noexcept;

  const scene::Scene& scene() const { return *scene_; }
  // viz::still_frame at time t (the trace from 0 to t, no HUD).
  viz::FrameScene still(double t) const;
  // viz::AnimationFrames' frame k at the golden height (trace grown frame by frame, orbit, HUD).
  viz::FrameScene frame(std::int64_t k) const;
  viz::FrameScene frame_of(const EntrySpec& entry) const;
  // Every text the entry's picture draws (picture_text; a side-by-side frame: the left half's,
  // a line "||", the right half's); nothing for a figure. The library checks it exactly.
  std::optional<std::string> text_of(const EntrySpec& entry) const;

  // The scene drawn beside this one ([animation].beside), or null.
  const scene::Scene* right_scene() const { return right_scene_.get(); }
  // Side by side: frame k's right half (frame(k) is its left half).
  viz::FrameScene right_frame(std::int64_t k) const;

 private:
  std::unique_ptr<scene::Scene> scene_;
  std::unique_ptr<physics::Trajectory> trajectory_;
  std::unique_ptr<viz::AnimationFrames> frames_;  // grows its trace: frames asked in order are fast
  std::unique_ptr<scene::Scene> right_scene_;
  std::unique_ptr<physics::Trajectory> right_trajectory_;
  std::unique_ptr<viz::SideBySideFrames> beside_;
};

// The texts a frame draws, one per line: "label <text>" for each label, then each screen text
// (HUD, caption, title) line by line.
std::string picture_text(const viz::FrameScene& frame);

// A renderer at golden_render_options(scene) plus the environment it runs in
// (golden_environment); with `right`, also the halves of a side-by-side picture.
class GoldenRenderer {
 public:
  explicit GoldenRenderer(const scene::Scene& scene, const scene::Scene* right = nullptr);
  ~GoldenRenderer();
  Image render(const viz::FrameScene& frame);
  Image render(const viz::FrameScene& left, const viz::FrameScene& right);
  const regression::Environment& environment() const { return environment_; }

 private:
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::SideBySideRenderer> beside_;
  regression::Environment environment_;
};

// The camera turned by `deg` about its up direction through the target: the orbit azimuth, or
// an explicit eye position rotated (Rodrigues) about `up`. For the sensitivity tests.
void turn_camera(options::CameraOptions& camera, double deg);

// Figures of the paper's set (kind "figure") are guarded this wide (their height follows).
inline constexpr int kGoldenFigureWidth = 480;

// The picture of entry `spec`: a scene's still or animation frame through SceneFrames and a
// GoldenRenderer, or a figure through figures::figure_picture (the code that writes its file).
// `renderer` is the scene's (its environment is the entry's).
Image render_entry(const EntrySpec& spec, const SceneFrames& frames, GoldenRenderer& renderer,
                   const std::filesystem::path& source_dir);

// The environment of a golden renderer: its GL (render::gl_info) and CPU vendor; no toptrace
// version, since the library belongs to the source tree it sits in.
regression::Environment golden_environment(const render::Renderer& renderer);

}  // namespace toptrace::golden
