#include "golden_render.hpp"

#include <algorithm>
#include <fstream>
#include <utility>

#include "app/render_job.hpp"
#include "physics/body.hpp"
#include "physics/invariants.hpp"
#include "render/renderer.hpp"
#include "viz/build_frame.hpp"
#include "viz/trajectory_trace.hpp"

namespace toptrace::golden {
namespace {

glm::dvec3 k_of(const scene::Scene& s) {
  return {s.gravity.k.x(), s.gravity.k.y(), s.gravity.k.z()};
}

std::string trim(std::string s) {
  const auto first = s.find_first_not_of(" \t");
  const auto last = s.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

}  // namespace

render::RenderOptions golden_render_options(const scene::Scene& scene) {
  render::RenderOptions o = scene.rendering.render;
  o.width = kGoldenWidth;
  o.height = kGoldenHeight;
  o.msaa = kGoldenMsaa;
  o.backend = render::Backend::OSMesa;
  o.measure_phases = false;
  return o;
}

SceneFrames::SceneFrames(scene::Scene scene)
    : scene_(std::move(scene)),
      trajectory_(physics::make_model(scene_.body, scene_.gravity), scene_.initial,
                  scene_.simulation.integrator, simulated_until(scene_)),
      model_(physics::make_model(scene_.body, scene_.gravity)) {}

viz::FrameScene SceneFrames::build(const viz::ViewOptions& view, double t) const {
  const viz::TracePoints trace = viz::trace_points(trajectory_, 0, t);
  return viz::build_frame(trajectory_.at(t), k_of(scene_), trace.points, view, trace.times);
}

viz::FrameScene SceneFrames::still(double t) const {
  return build(scene_.rendering.view, t);
}

viz::FrameScene SceneFrames::frame(std::int64_t k, double t) const {
  const scene::AnimationSettings& a = scene_.rendering.animation;
  viz::ViewOptions view = scene_.rendering.view;
  view.camera.azimuth_deg += a.orbit_deg_per_s * static_cast<double>(k) / a.fps;
  // The animation appends the samples since the previous frame's time, so its trace points
  // differ from one sampling of [0, t]; grow it the same way.
  viz::TracePoints trace;
  double end = 0;
  for (std::int64_t j = 0; j <= k; ++j) {
    const double tj = j == k ? t : animation_frame_time(scene_, j);
    const viz::TracePoints more = viz::trace_points(trajectory_, end, tj);
    for (std::size_t i = trace.points.empty() ? 0 : 1; i < more.points.size(); ++i) {
      trace.points.push_back(more.points[i]);
      trace.times.push_back(more.times[i]);
    }
    end = std::max(end, tj);
  }
  const physics::State state = trajectory_.at(t);
  viz::FrameScene f = viz::build_frame(state, k_of(scene_), trace.points, view, trace.times);
  if (a.hud) {
    const physics::InvariantTracker energy(model_, scene_.initial);
    viz::add_hud(f, app::hud_text(model_, state, t, energy.relative_energy_error(state)), view);
  }
  return f;
}

viz::FrameScene SceneFrames::frame_of(const EntrySpec& entry) const {
  return entry.kind == "frame" ? frame(entry.frame, entry.t) : still(entry.t);
}

GoldenRenderer::GoldenRenderer(const scene::Scene& scene)
    : renderer_(std::make_unique<render::Renderer>(golden_render_options(scene))),
      environment_(environment_of(renderer_->description(), renderer_->options().backend)) {}

GoldenRenderer::~GoldenRenderer() = default;

Image GoldenRenderer::render(const viz::FrameScene& frame) {
  return renderer_->render(frame);
}

Environment environment_of(const std::string& description, render::Backend backend) {
  Environment env;
  env.backend = std::string(render::backend_name(backend));
  env.cpu_vendor = cpu_vendor();
  const auto colon = description.find(": ");
  const auto gl = description.rfind(", OpenGL ");
  if (colon == std::string::npos || gl == std::string::npos || gl < colon) {
    env.gl_renderer = description;  // unknown layout: keep it whole, so it still must match
    return env;
  }
  env.gl_renderer = description.substr(colon + 2, gl - colon - 2);
  env.gl_version = description.substr(gl + 9);
  if (const auto mesa = env.gl_version.find("Mesa "); mesa != std::string::npos)
    env.mesa = trim(env.gl_version.substr(mesa + 5));
  return env;
}

std::string cpu_vendor() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("vendor_id", 0) == 0)
      if (const auto colon = line.find(':'); colon != std::string::npos)
        return trim(line.substr(colon + 1));
  return "unknown";
}

}  // namespace toptrace::golden
