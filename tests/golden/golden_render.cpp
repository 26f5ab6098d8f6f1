#include "golden_render.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <utility>

#include "figures/figure_input.hpp"
#include "figures/figure_picture.hpp"
#include "pipeline/render_plan.hpp"
#include "regression/gl_environment.hpp"
#include "render/renderer.hpp"
#include "render/side_by_side_renderer.hpp"
#include "scene/scene_motion.hpp"
#include "util/error.hpp"
#include "viz/animation_frames.hpp"
#include "viz/side_by_side.hpp"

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
          scene::trajectory_for_pictures(*scene_, simulated_until(*scene_)))) {
  const options::AnimationOptions& a = scene_->rendering.animation;
  if (a.beside.empty()) {
    frames_ = std::make_unique<viz::AnimationFrames>(*trajectory_, scene_->rendering.view, a,
                                                     scene::animation_span(*scene_), kGoldenWidth,
                                                     kGoldenHeight);
    return;
  }
  // As `toptrace render` draws it (pipeline::run_plan): the scene beside, checked, on one clock.
  right_scene_ = std::make_unique<scene::Scene>(scene::load_scene(a.beside));
  pipeline::check_beside(*scene_, *right_scene_);
  right_trajectory_ = std::make_unique<physics::Trajectory>(
      scene::trajectory_for_pictures(*right_scene_, scene::animation_span(*right_scene_)));
  const auto side = [](const scene::Scene& s, const physics::Trajectory& t) {
    return viz::SideInput{&t, s.rendering.view, s.rendering.animation, scene::animation_span(s),
                          s.title};
  };
  beside_ = std::make_unique<viz::SideBySideFrames>(side(*scene_, *trajectory_),
                                                    side(*right_scene_, *right_trajectory_),
                                                    kGoldenWidth, kGoldenHeight);
}

SceneFrames::~SceneFrames() = default;
SceneFrames::SceneFrames(SceneFrames&&) noexcept = default;
SceneFrames& SceneFrames::operator=(SceneFrames&&) noexcept = default;

viz::FrameScene SceneFrames::still(double t) const {
  return viz::still_frame(*trajectory_, scene_->rendering.view, t, kGoldenHeight);
}

viz::FrameScene SceneFrames::frame(std::int64_t k) const {
  return beside_ ? beside_->left(k) : frames_->frame(k);
}

viz::FrameScene SceneFrames::right_frame(std::int64_t k) const {
  if (!beside_) throw RuntimeError(scene_->source.string() + ": no scene beside it");
  return beside_->right(k);
}

viz::FrameScene SceneFrames::frame_of(const EntrySpec& entry) const {
  return entry.kind == "frame" ? frame(entry.frame) : still(entry.t);
}

std::optional<std::string> SceneFrames::text_of(const EntrySpec& entry) const {
  if (entry.kind == "figure") return std::nullopt;
  if (entry.kind == "frame" && beside_)
    return picture_text(frame(entry.frame)) + "\n||\n" + picture_text(right_frame(entry.frame));
  return picture_text(frame_of(entry));
}

std::string picture_text(const viz::FrameScene& frame) {
  std::string text;
  const auto line = [&text](const std::string& l) { text += (text.empty() ? "" : "\n") + l; };
  for (const viz::Label& label : frame.labels) line("label " + label.text);
  for (const viz::ScreenText& screen : frame.screen_texts) line(screen.text);
  return text;
}

GoldenRenderer::GoldenRenderer(const scene::Scene& scene, const scene::Scene* right)
    : renderer_(std::make_unique<render::Renderer>(golden_render_options(scene))),
      environment_(golden_environment(*renderer_)) {
  if (!right) return;
  const viz::HalfOptions halves =
      viz::side_by_side_options(golden_render_options(scene), golden_render_options(*right),
                                viz::side_by_side_layout(kGoldenWidth, kGoldenHeight));
  beside_ = std::make_unique<render::SideBySideRenderer>(halves.left, halves.right);
}

GoldenRenderer::~GoldenRenderer() = default;

Image GoldenRenderer::render(const viz::FrameScene& frame) {
  return renderer_->render(frame);
}

Image GoldenRenderer::render(const viz::FrameScene& left, const viz::FrameScene& right) {
  if (!beside_) throw RuntimeError("GoldenRenderer: made without a scene beside");
  return beside_->render(left, right);
}

Image render_entry(const EntrySpec& spec, const SceneFrames& frames, GoldenRenderer& renderer,
                   const std::filesystem::path& source_dir) {
  if (spec.kind == "frame" && frames.right_scene())
    return renderer.render(frames.frame(spec.frame), frames.right_frame(spec.frame));
  if (spec.kind != "figure") return renderer.render(frames.frame_of(spec));
  const figures::FigureInput in = figures::read_figure_input(source_dir / spec.scene, spec.scene);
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

regression::Environment golden_environment(const render::Renderer& renderer) {
  return regression::renderer_environment(renderer, "");
}

}  // namespace toptrace::golden
