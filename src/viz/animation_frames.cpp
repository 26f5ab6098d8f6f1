#include "viz/animation_frames.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "physics/invariants.hpp"
#include "physics/sampling.hpp"
#include "viz/build_frame.hpp"
#include "viz/hud.hpp"

namespace toptrace::viz {
namespace {

// v turned by `deg` degrees about the axis `axis` (Rodrigues' formula).
glm::dvec3 turned_about(const glm::dvec3& v, const glm::dvec3& axis, double deg) {
  const glm::dvec3 u = glm::normalize(axis);
  const double a = deg * std::numbers::pi / 180, c = std::cos(a), s = std::sin(a);
  return v * c + glm::cross(u, v) * s + u * glm::dot(u, v) * (1 - c);
}

glm::dvec3 k_of(const physics::Trajectory& trajectory) {
  const auto& k = trajectory.model().k;
  return {k.x(), k.y(), k.z()};
}

// The view of frame k: the camera turned about its up axis by orbit · k / fps (about the target,
// also for an explicit eye position), the HUD sized for the image height.
options::ViewOptions frame_view(options::ViewOptions view, const options::AnimationOptions& a,
                                std::int64_t k, int image_height) {
  const double turn_deg = a.orbit_deg_per_s * static_cast<double>(k) / a.fps;
  if (view.camera.position) {
    *view.camera.position =
        view.camera.target +
        turned_about(*view.camera.position - view.camera.target, view.camera.up, turn_deg);
  } else {
    view.camera.azimuth_deg += turn_deg;
  }
  // The HUD's size is given for 720 px; it follows the image so it covers the same share of it.
  view.style.hud_size_px =
      std::max(9.0f, view.style.hud_size_px * static_cast<float>(image_height) / 720.0f);
  return view;
}

}  // namespace

FrameScene still_frame(const physics::Trajectory& trajectory, const options::ViewOptions& view,
                       double t) {
  const TracePoints trace = trace_points(trajectory, 0, t);
  return build_frame(rotation_of(trajectory.at(t)), k_of(trajectory), trace.points, view,
                     trace.times);
}

AnimationFrames::AnimationFrames(const physics::Trajectory& trajectory,
                                 const options::ViewOptions& view,
                                 const options::AnimationOptions& animation, double duration,
                                 int image_height)
    : trajectory_(trajectory),
      view_(view),
      animation_(animation),
      duration_(duration),
      image_height_(image_height),
      energy_(std::make_unique<physics::InvariantTracker>(trajectory.model(),
                                                          trajectory.states().front())) {}

AnimationFrames::~AnimationFrames() = default;

std::int64_t AnimationFrames::count() const {
  return options::frame_count(duration_, animation_.fps, animation_.speed);
}

double AnimationFrames::time(std::int64_t k) const {
  return options::frame_time(k, duration_, animation_.fps, animation_.speed);
}

void AnimationFrames::grow_trace_to(std::int64_t k) {
  if (k < trace_frame_) {
    trace_ = {};
    trace_frame_ = -1;
  }
  for (std::int64_t j = trace_frame_ + 1; j <= k; ++j) {
    const double from = trace_frame_ < 0 ? 0.0 : time(trace_frame_);
    const TracePoints more = trace_points(trajectory_, from, time(j));
    const std::size_t skip = trace_.points.empty() ? 0 : 1;  // the first repeats our last point
    for (std::size_t i = skip; i < more.points.size(); ++i) {
      trace_.points.push_back(more.points[i]);
      trace_.times.push_back(more.times[i]);
    }
    trace_frame_ = j;
  }
}

FrameScene AnimationFrames::frame(std::int64_t k) {
  grow_trace_to(k);
  const double t = time(k);
  const physics::State state = trajectory_.at(t);
  const options::ViewOptions view = frame_view(view_, animation_, k, image_height_);
  FrameScene frame =
      build_frame(rotation_of(state), k_of(trajectory_), trace_.points, view, trace_.times);
  if (animation_.hud)
    add_hud(frame, hud_text(trajectory_.model(), state, t, energy_->relative_energy_error(state)),
            view);
  return frame;
}

}  // namespace toptrace::viz
