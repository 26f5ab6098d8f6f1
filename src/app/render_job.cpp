#include "app/render_job.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <numeric>
#include <vector>

#include "media/encode_pipeline.hpp"
#include "media/frame_sink.hpp"
#include "media/png.hpp"
#include "physics/invariants.hpp"
#include "physics/observables.hpp"
#include "render/renderer.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"
#include "util/progress.hpp"
#include "viz/build_frame.hpp"
#include "viz/trajectory_trace.hpp"

namespace toptrace::app {
namespace {

constexpr double kRevPerRad = 1 / (2 * std::numbers::pi);

// v turned by `deg` degrees about the axis `axis` (Rodrigues' formula).
glm::dvec3 turned_about(const glm::dvec3& v, const glm::dvec3& axis, double deg) {
  const glm::dvec3 u = glm::normalize(axis);
  const double a = deg * std::numbers::pi / 180, c = std::cos(a), s = std::sin(a);
  return v * c + glm::cross(u, v) * s + u * glm::dot(u, v) * (1 - c);
}

glm::dvec3 k_of(const scene::Scene& s) {
  return {s.gravity.k.x(), s.gravity.k.y(), s.gravity.k.z()};
}

}  // namespace

// A trace that grows frame by frame: each frame appends the samples since the previous one.
class SceneRenderer::GrowingTrace {
 public:
  explicit GrowingTrace(const physics::Trajectory& trajectory) : trajectory_(trajectory) {}
  void extend_to(double t) {
    viz::TracePoints more = viz::trace_points(trajectory_, end_, t);
    const std::size_t skip = points_.points.empty() ? 0 : 1;  // the first repeats our last point
    for (std::size_t i = skip; i < more.points.size(); ++i) {
      points_.points.push_back(more.points[i]);
      points_.times.push_back(more.times[i]);
    }
    end_ = std::max(end_, t);
  }
  const viz::TracePoints& points() const { return points_; }

 private:
  const physics::Trajectory& trajectory_;
  viz::TracePoints points_;
  double end_ = 0;
};

double animation_duration(const scene::Scene& scene) {
  return scene.rendering.animation.duration.value_or(scene.simulation.duration);
}

std::string hud_text(const physics::Model& model, const physics::State& state, double t,
                     double relative_energy_error) {
  const double theta = physics::nutation_angle(model, state);
  const bool near_pole = std::sin(theta) < 1e-6;
  const double phi_dot = near_pole ? physics::precession_rate_at_pole(model, state)
                                   : physics::precession_rate(model, state);
  const double psi_dot = physics::spin_rate(model, state);
  // For the monospaced HUD font: names padded to 6 cells, numbers right-aligned at the
  // decimal point. φ̇, ψ̇ are φ, ψ + U+0307 (combining dot above), centred by the overlay.
  return fmt::format(
      "t      = {:7.3f} s\nθ      = {:6.2f}°\nφ̇      = {:7.3f} rev/s\nψ̇      = {:7.3f} rev/s\n"
      "|ΔE|/E = {:7.1e}",
      t, theta * 180 / std::numbers::pi, std::isfinite(phi_dot) ? phi_dot * kRevPerRad : 0.0,
      psi_dot * kRevPerRad, relative_energy_error);
}

SceneRenderer::SceneRenderer(const scene::Scene& scene, double t_end)
    : scene_(scene),
      model_(physics::make_model(scene.body, scene.gravity)),
      trajectory_(model_, scene.initial, scene.simulation.integrator,
                  std::clamp(t_end, 0.0, scene.simulation.duration)),
      energy_(model_, scene.initial) {}

SceneRenderer::~SceneRenderer() = default;

render::RenderOptions SceneRenderer::render_options(int width, int height) const {
  render::RenderOptions o = scene_.rendering.render;
  if (width > 0) o.width = width;
  if (height > 0) o.height = height;
  return o;
}

viz::FrameScene SceneRenderer::still_frame(double t) const {
  const viz::TracePoints trace = viz::trace_points(trajectory_, 0, t);
  return viz::build_frame(trajectory_.at(t), k_of(scene_), trace.points, scene_.rendering.view,
                          trace.times);
}

viz::FrameScene SceneRenderer::compose(std::int64_t k, const viz::TracePoints& trace,
                                       int height) const {
  const scene::AnimationSettings& a = scene_.rendering.animation;
  const double t = frame_time(k);
  const physics::State state = trajectory_.at(t);
  viz::ViewOptions view = scene_.rendering.view;
  const double turn_deg = a.orbit_deg_per_s * static_cast<double>(k) / a.fps;
  if (view.camera.position) {
    *view.camera.position =
        view.camera.target +
        turned_about(*view.camera.position - view.camera.target, view.camera.up, turn_deg);
  } else {
    view.camera.azimuth_deg += turn_deg;
  }
  // The HUD's size is given for 720 px; it follows the image so it covers the same share of it.
  const int h = height > 0 ? height : scene_.rendering.render.height;
  view.style.hud_size_px = std::max(9.0f, view.style.hud_size_px * static_cast<float>(h) / 720.0f);
  viz::FrameScene frame = viz::build_frame(state, k_of(scene_), trace.points, view, trace.times);
  if (a.hud)
    viz::add_hud(frame, hud_text(model_, state, t, energy_.relative_energy_error(state)), view);
  return frame;
}

viz::FrameScene SceneRenderer::animation_frame(std::int64_t k, int height) const {
  GrowingTrace trace(trajectory_);
  for (std::int64_t j = 0; j <= k; ++j) trace.extend_to(frame_time(j));
  return compose(k, trace.points(), height);
}

std::string SceneRenderer::still(const StillJob& job) const {
  render::Renderer renderer(render_options(job.width, job.height));
  const Image image = renderer.render(still_frame(job.t));
  media::write_png(job.path, image);
  return fmt::format("wrote {} ({}x{}, t = {:.4g} s)", job.path.string(), image.width, image.height,
                     job.t);
}

std::int64_t SceneRenderer::frame_count() const {
  const scene::AnimationSettings& a = scene_.rendering.animation;
  return static_cast<std::int64_t>(std::llround(animation_duration(scene_) * a.fps / a.speed)) + 1;
}

double SceneRenderer::frame_time(std::int64_t k) const {
  const scene::AnimationSettings& a = scene_.rendering.animation;
  return std::min(static_cast<double>(k) * a.speed / a.fps, animation_duration(scene_));
}

AnimationResult SceneRenderer::animate(const AnimationJob& job) const {
  const scene::AnimationSettings& a = scene_.rendering.animation;
  const render::RenderOptions options = render_options(job.width, job.height);
  render::Renderer renderer(options);

  std::vector<std::unique_ptr<media::FrameSink>> sinks;
  if (!job.mp4.empty()) {
    media::Mp4Options mp4;
    mp4.width = options.width;
    mp4.height = options.height;
    // The frame rate as a fraction with millisecond precision (30 → 30/1, 29.97 → 29970/1000).
    const long num = std::lround(a.fps * 1000);
    const long g = std::gcd(num, 1000L);
    mp4.fps = {static_cast<int>(num / g), static_cast<int>(1000 / g)};
    mp4.crf = a.crf;
    mp4.preset = a.preset;
    mp4.title = scene_.title;
    sinks.push_back(std::make_unique<media::Mp4Sink>(job.mp4, mp4));
  }
  if (!job.frames_dir.empty())
    sinks.push_back(std::make_unique<media::PngSequenceSink>(job.frames_dir));
  if (sinks.empty())
    throw InputError("render: nothing to write (no MP4 and no frame folder given)");
  std::unique_ptr<media::FrameSink> tee = sinks.size() == 1
                                              ? std::move(sinks.front())
                                              : std::make_unique<media::TeeSink>(std::move(sinks));
  media::AsyncSink sink(std::move(tee), 4);

  AnimationResult result;
  result.frames_planned = frame_count();
  GrowingTrace trace(trajectory_);

  InterruptGuard guard;
  Progress progress(result.frames_planned, "render", job.quiet);
  for (std::int64_t k = 0; k < result.frames_planned; ++k) {
    if (interrupted()) {
      result.interrupted = true;
      break;
    }
    trace.extend_to(frame_time(k));
    sink.write(renderer.render(compose(k, trace.points(), options.height)));
    progress.update(k + 1);
  }
  sink.finish();
  progress.finish();
  result.frames = sink.frames_written();
  result.summary = sink.summary();
  return result;
}

}  // namespace toptrace::app
