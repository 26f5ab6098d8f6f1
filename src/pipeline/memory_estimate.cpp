#include "pipeline/memory_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "options/animation_options.hpp"
#include "options/byte_size.hpp"
#include "physics/body.hpp"
#include "physics/sampling.hpp"
#include "pipeline/output_writers.hpp"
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

}  // namespace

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
  if (plan.animates() && beside) {
    right = motion_bound(*beside, scene::animation_span(*beside));
    samples += right->samples;
  }
  e.parts.push_back({fmt::format("trajectory ({:.2g} samples)", samples),
                     bytes(samples * physics::kTrajectorySampleBytes)});

  // The largest job: the stills are drawn one after the other, then the files of the whole
  // motion, then the animation, whose frames are drawn once for all of its outputs.
  MemoryPart job{"", 0};
  const OutputMemoryContext context{s, motion, {}, cores};
  for (const PlannedOutput* o : plan.in_writing_order()) {
    if (scene::output_kind_spec(o->kind).shows == scene::OutputShows::Frames) continue;
    const MemoryPart part = output_writer(o->kind).memory(context, *o);
    if (part.bytes > job.bytes) job = part;
  }
  if (plan.animates()) {
    const AnimationJob a = plan.animation_job();
    const OutputMemoryContext frames{s, motion, sized_render_options(s, a.width, a.height), cores};
    const options::AnimationOptions& anim = s.rendering.animation;
    const double span = scene::animation_span(s);
    const std::int64_t count = options::frame_count(span, anim.fps, anim.speed);
    double b = static_cast<double>(render::renderer_memory_bytes(frames.frames_size)) +
               trace_bytes(motion, span, count);
    if (right) b += trace_bytes(*right, scene::animation_span(*beside), count);
    std::string what =
        fmt::format("{}x{} animation", frames.frames_size.width, frames.frames_size.height);
    for (const PlannedOutput* o : plan.in_writing_order()) {
      if (scene::output_kind_spec(o->kind).shows != scene::OutputShows::Frames) continue;
      const MemoryPart part = output_writer(o->kind).memory(frames, *o);
      b += static_cast<double>(part.bytes);
      what += ", " + part.what;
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
