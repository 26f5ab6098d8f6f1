#include "pipeline/memory_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "gltf/motion_glb.hpp"
#include "gltf/rotation_keys.hpp"
#include "media/frame_sink.hpp"
#include "media/png.hpp"
#include "media/x264_tuning.hpp"
#include "options/animation_options.hpp"
#include "options/byte_size.hpp"
#include "physics/body.hpp"
#include "physics/sampling.hpp"
#include "pipeline/render_job.hpp"
#include "render/renderer.hpp"
#include "scene/scene_motion.hpp"
#include "util/error.hpp"
#include "viz/traced_axis.hpp"
#include "viz/trajectory_trace.hpp"

namespace toptrace::pipeline {
namespace {

std::uint64_t bytes(double x) {
  return static_cast<std::uint64_t>(std::max(x, 0.0));
}

// One scene's motion: how many trajectory samples it may take and how fast its traced axis
// may move (physics::speed_bound).
struct MotionBound {
  double samples = 0;
  double axis_speed = 0;  // rad/s
  double omega = 0;       // rad/s: how fast the body may turn
};

// A trajectory never holds more than kMaxTrajectorySamples (it refuses a motion that would,
// naming the sample count), so neither does the estimate.
MotionBound motion_bound(const scene::Scene& s, double t_end) {
  const physics::Model model = physics::make_model(s.body, s.gravity);
  const glm::dvec3 a = viz::traced_axis(model, s.rendering.view.trace.axis).body;
  const double end = std::clamp(t_end, 0.0, s.simulation.duration);
  const physics::SpeedBound speed = physics::speed_bound(model, s.initial, {a.x, a.y, a.z});
  return {std::min(physics::trajectory_samples_bound(model, s.initial, end),
                   static_cast<double>(physics::kMaxTrajectorySamples)),
          speed.axis, speed.omega};
}

// The trace over `seconds` of the motion: bounded by the axis' speed, and by the trajectory it
// is drawn from (the axis turns at most as fast as the body: 0.02 rad a sample against 0.8 of
// 0.5° a point, ≤ 2.9 points a sample), one more point a frame.
double trace_points(const MotionBound& m, double seconds) {
  return std::min(viz::trace_points_bound(seconds, m.axis_speed), 2.9 * m.samples + 2);
}

double trace_bytes(const MotionBound& m, double seconds, std::int64_t frames) {
  return (trace_points(m, seconds) + static_cast<double>(frames)) * viz::kTracePointBytes;
}

}  // namespace

std::uint64_t MemoryEstimate::total() const {
  std::uint64_t sum = 0;
  for (const MemoryPart& p : parts) sum += p.bytes;
  return sum;
}

std::string MemoryEstimate::describe() const {
  std::string list;
  for (const MemoryPart& p : parts) {
    if (!list.empty()) list += ", ";
    list += p.what + " " + options::format_bytes(p.bytes);
  }
  return options::format_bytes(total()) + " (" + list + ")";
}

MemoryEstimate estimate_memory(const scene::Scene& s, const RenderPlan& plan,
                               const scene::Scene* beside, int cores) {
  MemoryEstimate e;
  e.parts.push_back({"program", kProgramBytes});
  const MotionBound motion = motion_bound(s, plan.t_end);
  double samples = motion.samples;
  std::optional<MotionBound> right;
  if (plan.animation && beside) {
    right = motion_bound(*beside, scene::animation_span(*beside));
    samples += right->samples;
  }
  e.parts.push_back({fmt::format("trajectory ({:.2g} samples)", samples),
                     bytes(samples * physics::kTrajectorySampleBytes)});

  // The largest job: the stills are drawn one after the other, then the animation.
  MemoryPart job{"", 0};
  for (const StillJob& still : plan.stills) {
    const options::RenderOptions o = sized_render_options(s, still.width, still.height);
    const std::uint64_t b = render::renderer_memory_bytes(o) +
                            media::png_memory_bytes(o.width, o.height) +
                            bytes(trace_bytes(motion, still.t, 0));
    if (b > job.bytes) job = {fmt::format("{}x{} still", o.width, o.height), b};
  }
  if (plan.gltf) {  // the whole trace and the rotation keys, and the file's bytes
    const double span = scene::animation_span(s);
    const std::uint64_t b = bytes(gltf::glb_memory_bytes(
        gltf::rotation_keys_bound(span, motion.omega), trace_points(motion, span)));
    if (b > job.bytes) job = {"glTF file", b};
  }
  if (plan.animation) {
    const AnimationJob& a = *plan.animation;
    const options::RenderOptions o = sized_render_options(s, a.width, a.height);
    const options::AnimationOptions& anim = s.rendering.animation;
    const double span = scene::animation_span(s);
    const std::int64_t frames = options::frame_count(span, anim.fps, anim.speed);
    double b =
        static_cast<double>(render::renderer_memory_bytes(o)) + trace_bytes(motion, span, frames);
    if (right) b += trace_bytes(*right, scene::animation_span(*beside), frames);
    std::string what = fmt::format("{}x{} animation", o.width, o.height);
    if (!a.mp4.empty()) {
      b += static_cast<double>(media::x264_memory_bytes(o.width, o.height, anim.preset, cores));
      what += ", MP4 preset " + anim.preset;
    }
    if (!a.frames_dir.empty()) {
      b += static_cast<double>(
          media::png_sequence_memory_bytes(o.width, o.height, media::PngSequenceOptions{}, cores));
      what += ", PNG frames";
    }
    if (b > static_cast<double>(job.bytes)) job = {what, bytes(b)};
  }
  if (job.bytes > 0) e.parts.push_back(job);
  return e;
}

void check_memory(const scene::Scene& s, const MemoryEstimate& estimate,
                  const AvailableMemory& limit) {
  if (estimate.total() <= limit.bytes) return;
  throw InputError(fmt::format(
      "{}: this render needs about {} of memory, more than the {} available ({}); make "
      "[render].size or the duration smaller, the top slower, or the x264 preset faster",
      s.source.string(), estimate.describe(), options::format_bytes(limit.bytes), limit.source));
}

}  // namespace toptrace::pipeline
