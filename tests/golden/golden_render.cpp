#include "golden_render.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <utility>

#include "figures/figure_input.hpp"
#include "figures/figure_picture.hpp"
#include "render/gl_info.hpp"
#include "render/renderer.hpp"
#include "scene/scene_motion.hpp"
#include "util/error.hpp"
#include "viz/animation_frames.hpp"

namespace toptrace::golden {

options::RenderOptions golden_render_options(const scene::Scene& scene) {
  options::RenderOptions o = scene.rendering.render;
  o.width = kGoldenWidth;
  o.height = kGoldenHeight;
  o.msaa = kGoldenMsaa;
  o.backend = options::Backend::OSMesa;
  o.measure_phases = false;
  return o;
}

SceneFrames::SceneFrames(scene::Scene scene)
    : scene_(std::make_unique<scene::Scene>(std::move(scene))),
      trajectory_(std::make_unique<physics::Trajectory>(
          scene::trajectory_for_pictures(*scene_, simulated_until(*scene_)))),
      frames_(std::make_unique<viz::AnimationFrames>(
          *trajectory_, scene_->rendering.view, scene_->rendering.animation,
          scene::animation_span(*scene_), kGoldenWidth, kGoldenHeight)) {}

SceneFrames::~SceneFrames() = default;
SceneFrames::SceneFrames(SceneFrames&&) noexcept = default;
SceneFrames& SceneFrames::operator=(SceneFrames&&) noexcept = default;

viz::FrameScene SceneFrames::still(double t) const {
  return viz::still_frame(*trajectory_, scene_->rendering.view, t, kGoldenHeight);
}

viz::FrameScene SceneFrames::frame(std::int64_t k) const {
  return frames_->frame(k);
}

viz::FrameScene SceneFrames::frame_of(const EntrySpec& entry) const {
  return entry.kind == "frame" ? frame(entry.frame) : still(entry.t);
}

GoldenRenderer::GoldenRenderer(const scene::Scene& scene)
    : renderer_(std::make_unique<render::Renderer>(golden_render_options(scene))),
      environment_(golden_environment(*renderer_)) {}

GoldenRenderer::~GoldenRenderer() = default;

Image GoldenRenderer::render(const viz::FrameScene& frame) {
  return renderer_->render(frame);
}

Image render_entry(const EntrySpec& spec, const SceneFrames& frames, GoldenRenderer& renderer,
                   const std::filesystem::path& source_dir) {
  if (spec.kind != "figure") return renderer.render(frames.frame_of(spec));
  const figures::FigureInput in =
      figures::read_figure_input(source_dir / spec.scene, spec.scene);
  std::optional<Image> picture = figures::figure_picture(in, kGoldenFigureWidth);
  if (!picture) throw RuntimeError(spec.id + ": the figure has no picture");
  return std::move(*picture);
}

void turn_camera(options::CameraOptions& camera, double deg) {
  if (!camera.position) {
    camera.azimuth_deg += deg;
    return;
  }
  const double a = glm::radians(deg);
  const glm::dvec3 u = glm::normalize(camera.up);
  const glm::dvec3 r = *camera.position - camera.target;
  const glm::dvec3 turned =
      r * std::cos(a) + glm::cross(u, r) * std::sin(a) + u * glm::dot(u, r) * (1 - std::cos(a));
  camera.position = camera.target + turned;
}

media::Environment golden_environment(const render::Renderer& renderer) {
  const render::GlInfo gl = render::gl_info(renderer);
  return media::environment_from_gl("", gl.backend, gl.renderer, gl.version);
}

}  // namespace toptrace::golden
