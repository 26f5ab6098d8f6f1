#include "golden_render.hpp"

#include <fstream>
#include <utility>

#include "options/names.hpp"
#include "render/renderer.hpp"
#include "scene/scene_motion.hpp"
#include "viz/animation_frames.hpp"

namespace toptrace::golden {
namespace {

std::string trim(std::string s) {
  const auto first = s.find_first_not_of(" \t");
  const auto last = s.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

}  // namespace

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
          scene::animation_span(*scene_), kGoldenHeight)) {}

SceneFrames::~SceneFrames() = default;
SceneFrames::SceneFrames(SceneFrames&&) noexcept = default;
SceneFrames& SceneFrames::operator=(SceneFrames&&) noexcept = default;

viz::FrameScene SceneFrames::still(double t) const {
  return viz::still_frame(*trajectory_, scene_->rendering.view, t);
}

viz::FrameScene SceneFrames::frame(std::int64_t k) const {
  return frames_->frame(k);
}

viz::FrameScene SceneFrames::frame_of(const EntrySpec& entry) const {
  return entry.kind == "frame" ? frame(entry.frame) : still(entry.t);
}

GoldenRenderer::GoldenRenderer(const scene::Scene& scene)
    : renderer_(std::make_unique<render::Renderer>(golden_render_options(scene))),
      environment_(environment_of(renderer_->description(), renderer_->options().backend)) {}

GoldenRenderer::~GoldenRenderer() = default;

Image GoldenRenderer::render(const viz::FrameScene& frame) {
  return renderer_->render(frame);
}

Environment environment_of(const std::string& description, options::Backend backend) {
  Environment env;
  env.backend = std::string(options::backend_name(backend));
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
