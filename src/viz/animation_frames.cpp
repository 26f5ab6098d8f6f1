#include "viz/animation_frames.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>

#include "physics/invariants.hpp"
#include "physics/nutation_bounds.hpp"
#include "physics/sampling.hpp"
#include "util/angles.hpp"
#include "viz/build_frame.hpp"
#include "viz/hud.hpp"
#include "viz/image_scale.hpp"
#include "viz/inset_chart.hpp"
#include "viz/shutter.hpp"

namespace toptrace::viz {
namespace {

// v turned by `deg` degrees about the axis `axis` (Rodrigues' formula).
glm::dvec3 turned_about(const glm::dvec3& v, const glm::dvec3& axis, double deg) {
  const glm::dvec3 u = glm::normalize(axis);
  const double a = deg * kRadPerDeg, c = std::cos(a), s = std::sin(a);
  return v * c + glm::cross(u, v) * s + u * glm::dot(u, v) * (1 - c);
}

glm::dvec3 k_of(const physics::Trajectory& trajectory) {
  const auto& k = trajectory.model().k;
  return {k.x(), k.y(), k.z()};
}

// The view of frame k: the camera turned about its up axis by orbit · k / fps (about the target,
// also for an explicit eye position).
options::ViewOptions frame_view(options::ViewOptions view, const options::AnimationOptions& a,
                                std::int64_t k) {
  const double turn_deg = a.orbit_deg_per_s * static_cast<double>(k) / a.fps;
  if (view.camera.position) {
    *view.camera.position =
        view.camera.target +
        turned_about(*view.camera.position - view.camera.target, view.camera.up, turn_deg);
  } else {
    view.camera.azimuth_deg += turn_deg;
  }
  return view;
}

// The angle the sectors are averaged over in a frame at this state (viz/shutter.hpp): the
// body's turn (Ω, a) · exposure about its drawn axis, or whole periods where the spin would
// strobe. Only this part of the motion turns the body-fixed sectors in place; the rest moves
// the axis itself.
double sweep_of(const physics::State& s, const TracedAxis& axis, const Exposure& exposure,
                const options::StyleOptions& style) {
  if (style.cone_sectors <= 0 || style.cone_colors.size() < 2) return 0;
  const double spin =
      s.omega.x() * axis.drawn.x + s.omega.y() * axis.drawn.y + s.omega.z() * axis.drawn.z;
  const double period_rad =
      sector_period(style.cone_sectors, style.cone_colors.size()) * kRadPerRev / style.cone_sectors;
  return shown_sweep_rad(spin, exposure, period_rad);
}

}  // namespace

AxisView traced_axis_view(const TracedAxis& axis, double sweep_rad, std::vector<double> bounds) {
  AxisView v;
  v.body = axis.drawn;
  if (axis.body != axis.drawn) v.traced = axis.body;
  // The tip is named where it is not the drawn body's own axis R3.
  v.tip_label = axis.along_center_of_mass || v.traced ? axis_name(axis) : "";
  v.caption = axis_caption(axis);
  v.spin_sweep_rad = sweep_rad;
  v.bound_angles = std::move(bounds);
  return v;
}

std::vector<double> bound_angles(const physics::Trajectory& trajectory, const TracedAxis& axis,
                                 const options::TraceOptions& trace) {
  if (!trace.bounds) return {};
  const physics::NutationBounds b =
      physics::nutation_bounds(trajectory, Eigen::Vector3d(axis.body.x, axis.body.y, axis.body.z));
  if (b.range.min == b.range.max) return {b.range.min};
  return {b.range.min, b.range.max};
}

FrameScene still_frame(const physics::Trajectory& trajectory, const options::ViewOptions& view,
                       double t, int image_height, const Exposure& exposure) {
  const TracedAxis axis = traced_axis(trajectory.model(), view.trace.axis);
  const TracePoints trace = trace_points(trajectory, 0, t, 0.5, axis.body);
  const physics::State state = trajectory.at(t);
  return build_frame(rotation_of(state), k_of(trajectory), trace.points,
                     scaled_for_image(view, image_height), trace.times,
                     traced_axis_view(axis, sweep_of(state, axis, exposure, view.style),
                                      bound_angles(trajectory, axis, view.trace)));
}

std::vector<double> sample_energy_errors(const physics::Trajectory& trajectory) {
  const physics::InvariantTracker energy(trajectory.model(), trajectory.states().front());
  std::vector<double> errors;
  errors.reserve(trajectory.states().size());
  for (const physics::State& s : trajectory.states())
    errors.push_back(energy.relative_energy_error(s));
  return errors;
}

double energy_error_at(const physics::Trajectory& trajectory, const std::vector<double>& errors,
                       double t) {
  const std::vector<double>& times = trajectory.times();
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  if (it == times.begin()) return errors.front();
  if (it == times.end()) return errors.back();
  const std::size_t i = static_cast<std::size_t>(it - times.begin()) - 1;
  const double s = (t - times[i]) / (times[i + 1] - times[i]);
  return errors[i] + s * (errors[i + 1] - errors[i]);
}

AnimationFrames::AnimationFrames(const physics::Trajectory& trajectory,
                                 const options::ViewOptions& view,
                                 const options::AnimationOptions& animation, double duration,
                                 int image_width, int image_height)
    : trajectory_(trajectory),
      view_(scaled_for_image(view, image_height)),
      animation_(animation),
      duration_(duration),
      axis_(traced_axis(trajectory.model(), view.trace.axis)),
      bounds_(bound_angles(trajectory, axis_, view.trace)),
      energy_errors_(sample_energy_errors(trajectory)) {
  if (!animation_.plot.empty())
    inset_ = std::make_unique<InsetChart>(trajectory, axis_, energy_errors_, animation_.plot,
                                          duration_, image_width, image_height, view_.style);
}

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
    const TracePoints more = trace_points(trajectory_, from, time(j), 0.5, axis_.body);
    const std::size_t skip = trace_.points.empty() ? 0 : 1;  // the first repeats our last point
    for (std::size_t i = skip; i < more.points.size(); ++i) {
      trace_.points.push_back(more.points[i]);
      trace_.times.push_back(more.times[i]);
    }
    trace_frame_ = j;
  }
}

std::string AnimationFrames::hud(std::int64_t k) const {
  const double t = time(k);
  // |ΔE|/E of the integrator's own states around t, not of the interpolated state drawn: the
  // interpolation's error in E (~1e-9) would hide the integrator's drift (1e-12 and less).
  return hud_text(trajectory_.model(), trajectory_.at(t), t,
                  energy_error_at(trajectory_, energy_errors_, t), axis_.body,
                  axis_.key == "R3" ? "" : axis_name(axis_));
}

double AnimationFrames::spin_sweep(std::int64_t k) const {
  return sweep_of(trajectory_.at(time(k)), axis_, exposure_of(animation_), view_.style);
}

FrameScene AnimationFrames::frame(std::int64_t k) {
  grow_trace_to(k);
  const double t = time(k);
  const physics::State state = trajectory_.at(t);
  const options::ViewOptions view = frame_view(view_, animation_, k);
  FrameScene frame = build_frame(
      rotation_of(state), k_of(trajectory_), trace_.points, view, trace_.times,
      traced_axis_view(axis_, sweep_of(state, axis_, exposure_of(animation_), view_.style),
                       bounds_));
  if (inset_) frame.charts.push_back(inset_->at(t));
  if (animation_.hud) add_hud(frame, hud(k), view);
  return frame;
}

}  // namespace toptrace::viz
