#include "pipeline/render_job.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "media/encode_pipeline.hpp"
#include "media/frame_sink.hpp"
#include "media/png.hpp"
#include "render/renderer.hpp"
#include "scene/scene_motion.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"
#include "util/progress.hpp"
#include "viz/animation_frames.hpp"
#include "viz/side_by_side.hpp"

namespace toptrace::pipeline {
namespace {

// The frame rate as a fraction with millisecond precision (30 → 30/1, 29.97 → 29970/1000).
media::FrameRate frame_rate(double fps) {
  const long num = std::lround(fps * 1000);
  const long g = std::gcd(num, 1000L);
  return {static_cast<int>(num / g), static_cast<int>(1000 / g)};
}

// The MP4 and/or PNG-sequence sinks of a job, behind the encoder's queue.
std::unique_ptr<media::AsyncSink> make_sink(const AnimationJob& job, const scene::Scene& scene,
                                            const options::RenderOptions& options) {
  const options::AnimationOptions& a = scene.rendering.animation;
  std::vector<std::unique_ptr<media::FrameSink>> sinks;
  if (!job.mp4.empty()) {
    media::Mp4Options mp4;
    mp4.width = options.width;
    mp4.height = options.height;
    mp4.fps = frame_rate(a.fps);
    mp4.crf = a.crf;
    mp4.preset = a.preset;
    mp4.title = scene.title;
    sinks.push_back(std::make_unique<media::Mp4Sink>(job.mp4, mp4));
  }
  if (!job.frames_dir.empty())
    sinks.push_back(std::make_unique<media::PngSequenceSink>(job.frames_dir));
  if (sinks.empty())
    throw InputError("render: nothing to write (no MP4 and no frame folder given)");
  std::unique_ptr<media::FrameSink> tee = sinks.size() == 1
                                              ? std::move(sinks.front())
                                              : std::make_unique<media::TeeSink>(std::move(sinks));
  return std::make_unique<media::AsyncSink>(std::move(tee), 4);
}

// Writes `count` frames, frame k made by `make(k)`, stopping early on SIGINT/SIGTERM.
template <typename MakeFrame>
AnimationResult write_frames(media::AsyncSink& sink, std::int64_t count, bool quiet,
                             MakeFrame make) {
  AnimationResult result;
  result.frames_planned = count;
  InterruptGuard guard;
  Progress progress(result.frames_planned, "render", quiet);
  for (std::int64_t k = 0; k < result.frames_planned; ++k) {
    if (interrupted()) {
      result.interrupted = true;
      break;
    }
    sink.write(make(k));
    progress.update(k + 1);
  }
  sink.finish();
  progress.finish();
  result.frames = sink.frames_written();
  result.summary = sink.summary();
  return result;
}

// `part` copied into `whole` with its top-left corner at column x.
void paste(Image& whole, const Image& part, int x) {
  const std::size_t row = static_cast<std::size_t>(part.width) * 4;
  for (int y = 0; y < part.height && y < whole.height; ++y)
    std::copy_n(part.pixel(0, y), row, whole.pixel(x, y));
}

}  // namespace

SceneRenderer::SceneRenderer(const scene::Scene& scene, double t_end)
    : scene_(scene), trajectory_(scene::trajectory_for_pictures(scene, t_end)) {}

options::RenderOptions SceneRenderer::render_options(int width, int height) const {
  options::RenderOptions o = scene_.rendering.render;
  if (width > 0) o.width = width;
  if (height > 0) o.height = height;
  return o;
}

std::string SceneRenderer::still(const StillJob& job) const {
  render::Renderer renderer(render_options(job.width, job.height));
  options::AnimationOptions exposure = scene_.rendering.animation;
  exposure.shutter_deg = job.shutter_deg;
  const Image image =
      renderer.render(viz::still_frame(trajectory_, scene_.rendering.view, job.t,
                                       renderer.options().height, options::exposure_seconds(exposure)));
  media::write_png(job.path, image);
  return fmt::format("wrote {} ({}x{}, t = {:.4g} s)", job.path.string(), image.width, image.height,
                     job.t);
}

AnimationResult SceneRenderer::animate(const AnimationJob& job) const {
  const options::AnimationOptions& a = scene_.rendering.animation;
  const options::RenderOptions options = render_options(job.width, job.height);
  render::Renderer renderer(options);
  viz::AnimationFrames frames(trajectory_, scene_.rendering.view, a, scene::animation_span(scene_),
                              options.width, options.height);
  const std::unique_ptr<media::AsyncSink> sink = make_sink(job, scene_, options);
  return write_frames(*sink, frames.count(), job.quiet,
                      [&](std::int64_t k) { return renderer.render(frames.frame(k)); });
}

AnimationResult SceneRenderer::animate_beside(const SceneRenderer& right,
                                              const AnimationJob& job) const {
  const options::RenderOptions options = render_options(job.width, job.height);
  const auto side = [](const SceneRenderer& r) {
    const scene::Scene& s = r.scene_;
    return viz::SideInput{&r.trajectory_, s.rendering.view, s.rendering.animation,
                          scene::animation_span(s), s.title};
  };
  viz::SideBySideFrames frames(side(*this), side(right), options.width, options.height);
  const viz::SideBySideLayout& layout = frames.layout();
  options::RenderOptions left_options = options, right_options = right.render_options(0, 0);
  left_options.width = layout.left_width;
  right_options.width = layout.right_width;
  right_options.height = layout.height;
  right_options.msaa = options.msaa;
  right_options.backend = options.backend;
  render::Renderer left_renderer(left_options), right_renderer(right_options);
  scene::Scene titled = scene_;
  titled.title = scene_.title + " | " + right.scene_.title;
  const std::unique_ptr<media::AsyncSink> sink = make_sink(job, titled, options);
  Image left_half, right_half;
  return write_frames(*sink, frames.count(), job.quiet, [&](std::int64_t k) {
    left_renderer.render_into(frames.left(k), left_half);
    right_renderer.render_into(frames.right(k), right_half);
    Image whole(options.width, options.height);
    paste(whole, left_half, 0);
    paste(whole, right_half, layout.left_width);
    return whole;
  });
}

}  // namespace toptrace::pipeline
