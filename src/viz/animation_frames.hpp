#pragma once
// What every frame of an animation draws (DESIGN: the abstract frames of an animation are built
// in viz, like the still frame): the trace grown frame by frame up to the frame's time, the
// camera turned about its up axis by the orbit, the HUD and labels sized for the image, the
// spin averaged over the shutter, and the inset chart. The renderer only draws what this
// returns, so the video, its PNG frames and the golden tests share it.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "options/animation_options.hpp"
#include "options/view_options.hpp"
#include "viz/build_frame.hpp"
#include "viz/frame_scene.hpp"
#include "viz/shutter.hpp"
#include "viz/traced_axis.hpp"
#include "viz/trajectory_trace.hpp"

namespace toptrace::physics {
class Trajectory;
}  // namespace toptrace::physics

namespace toptrace::viz {

class InsetChart;

// A still at simulated time t: the trace from 0 to t, the view as given (labels sized for
// `image_height`), no HUD; with an exposure (exposure_of an animation) the spin is averaged as
// in a frame of that animation (viz/shutter.hpp), else it is an instant.
FrameScene still_frame(const physics::Trajectory& trajectory, const options::ViewOptions& view,
                       double t, int image_height, const Exposure& exposure = {});

// The angles from k of the circles θ1, θ2 a picture draws with [view.trace].bounds (one where
// they coincide; none without): physics::nutation_bounds of the traced axis.
std::vector<double> bound_angles(const physics::Trajectory& trajectory, const TracedAxis& axis,
                                 const options::TraceOptions& trace);

// How every picture of a motion shows its traced axis (the still, the video, the glTF and the
// page's 3D view: one definition): the body drawn along axis.drawn, the traced axis' rod and tip
// where it is another, its name at the tip and in the caption where the picture must say it, the
// sectors averaged over `sweep_rad`, the circles at `bounds` (bound_angles).
AxisView traced_axis_view(const TracedAxis& axis, double sweep_rad = 0,
                          std::vector<double> bounds = {});

// |ΔE|/E of each of the trajectory's samples: the integrator's own states (not interpolated).
std::vector<double> sample_energy_errors(const physics::Trajectory& trajectory);
// Those errors at time t: linear in t between the two samples around it.
double energy_error_at(const physics::Trajectory& trajectory, const std::vector<double>& errors,
                       double t);

class AnimationFrames {
 public:
  // `duration`: the simulated span shown (options::shown_duration), within the trajectory's.
  // `image_width`, `image_height`: px of the frames, for the HUD, labels and inset (their sizes
  // are given for 720 px of height).
  AnimationFrames(const physics::Trajectory& trajectory, const options::ViewOptions& view,
                  const options::AnimationOptions& animation, double duration, int image_width,
                  int image_height);
  ~AnimationFrames();
  AnimationFrames(const AnimationFrames&) = delete;
  AnimationFrames& operator=(const AnimationFrames&) = delete;

  // options::frame_count and options::frame_time of this animation.
  std::int64_t count() const;
  double time(std::int64_t k) const;

  // Frame k. In order (k, k + 1, …) the trace grows by the samples since the previous frame;
  // any other k rebuilds it from frame 0, so frame k is the same however it is reached.
  FrameScene frame(std::int64_t k);
  // The HUD text of frame k (what frame(k) shows when [animation].hud is on).
  std::string hud(std::int64_t k) const;
  // The angle frame k averages the sectors over (viz/shutter.hpp), rad.
  double spin_sweep(std::int64_t k) const;

  const TracedAxis& axis() const { return axis_; }

 private:
  void grow_trace_to(std::int64_t k);

  const physics::Trajectory& trajectory_;
  options::ViewOptions view_;  // labels and HUD scaled for the image height
  options::AnimationOptions animation_;
  double duration_ = 0;
  TracedAxis axis_;
  std::vector<double> bounds_;         // bound_angles, rad
  std::vector<double> energy_errors_;  // per trajectory sample, for the HUD and the inset
  std::unique_ptr<InsetChart> inset_;  // [animation].plot; null without
  TracePoints trace_;                  // grown up to frame trace_frame_
  std::int64_t trace_frame_ = -1;
};

}  // namespace toptrace::viz
