#include "pipeline/render_job.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "media/encode_pipeline.hpp"
#include "media/frame_sink.hpp"
#include "media/mp4_segments.hpp"
#include "media/png.hpp"
#include "options/limits.hpp"
#include "render/renderer.hpp"
#include "render/side_by_side_renderer.hpp"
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

// What a job writes, and which of the animation's frames: all, or its segment's.
struct Sink {
  std::unique_ptr<media::FrameSink> sink;
  media::FrameRange range;
};

// The MP4 and/or PNG-sequence sinks of a job for an animation of `frames` frames. The PNG
// sequence encodes on its own threads; the MP4 encoder gets one behind a queue.
Sink make_sink(const AnimationJob& job, const scene::Scene& scene,
               const options::RenderOptions& options, std::int64_t frames) {
  const options::AnimationOptions& a = scene.rendering.animation;
  require_input(!job.segment || (!job.mp4.empty() && job.frames_dir.empty()),
                "--segment: only with --mp4 (and without --frames)");
  static_assert(media::kMaxSegmentTotalFrames >= options::kMaxVideoFrames,
                "a segment's tag must hold any animation's frame count");
  Sink out{nullptr, {0, frames}};
  std::vector<std::unique_ptr<media::FrameSink>> sinks;
  if (!job.mp4.empty()) {
    media::Mp4Options mp4;
    mp4.width = options.width;
    mp4.height = options.height;
    mp4.fps = frame_rate(a.fps);
    mp4.crf = a.crf;
    mp4.preset = a.preset;
    mp4.title = scene.title;
    mp4.gop_frames = media::default_gop_frames(mp4.fps);
    mp4.confined_to = job.confined_to;
    if (job.segment) {
      const media::FrameRange r = out.range =
          media::segment_frames(frames, mp4.gop_frames, job.segment->index, job.segment->count);
      const media::SegmentTag tag{
          job.segment->index, job.segment->count, r.first, r.end - r.first, frames, job.render};
      mp4.description = media::format_segment_tag(tag);
      // Read back and checked against its tag before it gets its final name: a present segment
      // is a whole one (docs/cluster.md resubmits on that).
      mp4.verify = [tag](const std::filesystem::path& temp) { media::verify_segment(temp, tag); };
    }
    sinks.push_back(std::make_unique<media::Mp4Sink>(job.mp4, mp4));
  }
  if (!job.frames_dir.empty())
    sinks.push_back(std::make_unique<media::PngSequenceSink>(
        job.frames_dir, media::PngSequenceOptions{}, job.confined_to));
  if (sinks.empty())
    throw InputError("render: nothing to write (no MP4 and no frame folder given)");
  std::unique_ptr<media::FrameSink> tee = sinks.size() == 1
                                              ? std::move(sinks.front())
                                              : std::make_unique<media::TeeSink>(std::move(sinks));
  out.sink = job.mp4.empty() ? std::move(tee) : std::make_unique<media::AsyncSink>(std::move(tee));
  return out;
}

// Writes the frames of `out.range`, frame k drawn by `draw(k, image)` into a buffer the sinks are
// done with, stopping early on SIGINT/SIGTERM.
template <typename DrawFrame>
AnimationResult write_frames(const Sink& out, const AnimationJob& job, DrawFrame draw) {
  const bool quiet = job.quiet;
  media::FrameSink& sink = *out.sink;
  const media::FrameRange range = out.range;
  AnimationResult result;
  result.frames_planned = range.end - range.first;
  InterruptGuard guard;
  Progress progress(result.frames_planned, "render", quiet);
  for (std::int64_t k = range.first; k < range.end; ++k) {
    if (interrupted()) {
      result.interrupted = true;
      break;
    }
    Image image = sink.take_spent_frame();  // reused
    draw(k, image);
    sink.write(std::move(image));
    progress.update(k - range.first + 1);
  }
  if (result.interrupted && (job.whole_or_nothing || job.segment)) {
    sink.abort();  // nothing incomplete at a final path, not even a playable part
    progress.finish();
    result.discarded = true;
    result.frames = 0;
    result.summary = "nothing (these outputs are written whole or not at all)";
    return result;
  }
  sink.finish();
  progress.finish();
  result.frames = sink.frames_written();
  result.summary = sink.summary();
  return result;
}

}  // namespace

SceneRenderer::SceneRenderer(const scene::Scene& scene, double t_end)
    : scene_(scene), trajectory_(scene::trajectory_for_pictures(scene, t_end)) {}

options::RenderOptions sized_render_options(const scene::Scene& s, int width, int height) {
  options::RenderOptions o = s.rendering.render;
  if (width > 0) o.width = width;
  if (height > 0) o.height = height;
  return o;
}

options::RenderOptions SceneRenderer::render_options(int width, int height) const {
  return sized_render_options(scene_, width, height);
}

std::string SceneRenderer::still(const StillJob& job) const {
  render::Renderer renderer(render_options(job.width, job.height));
  options::AnimationOptions exposure = scene_.rendering.animation;
  exposure.shutter_deg = job.shutter_deg;
  const Image image =
      renderer.render(viz::still_frame(trajectory_, scene_.rendering.view, job.t,
                                       renderer.options().height, viz::exposure_of(exposure)));
  media::write_png(job.path, image, job.confined_to);
  return fmt::format("wrote {} ({}x{}, t = {:.4g} s)", job.path.string(), image.width, image.height,
                     job.t);
}

AnimationResult SceneRenderer::animate(const AnimationJob& job) const {
  const options::AnimationOptions& a = scene_.rendering.animation;
  const options::RenderOptions options = render_options(job.width, job.height);
  render::Renderer renderer(options);
  viz::AnimationFrames frames(trajectory_, scene_.rendering.view, a, scene::animation_span(scene_),
                              options.width, options.height);
  return write_frames(
      make_sink(job, scene_, options, frames.count()), job,
      [&](std::int64_t k, Image& image) { renderer.render_into(frames.frame(k), image); });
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
  const auto [left_options, right_options] =
      viz::side_by_side_options(options, right.render_options(0, 0), frames.layout());
  render::SideBySideRenderer renderer(left_options, right_options);
  scene::Scene titled = scene_;
  titled.title = scene_.title + " | " + right.scene_.title;
  return write_frames(make_sink(job, titled, options, frames.count()), job,
                      [&](std::int64_t k, Image& whole) {
                        renderer.render_into(frames.left(k), frames.right(k), whole);
                      });
}

}  // namespace toptrace::pipeline
