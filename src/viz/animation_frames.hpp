#pragma once
// What every frame of an animation draws (DESIGN: the abstract frames of an animation are built
// in viz, like the still frame): the trace grown frame by frame up to the frame's time, the
// camera turned about its up axis by the orbit, and the HUD sized for the image. The renderer
// only draws what this returns, so the video, its PNG frames and the golden tests share it.
#include <cstdint>
#include <memory>

#include "options/animation_options.hpp"
#include "options/view_options.hpp"
#include "viz/frame_scene.hpp"
#include "viz/trajectory_trace.hpp"

namespace toptrace::physics {
class Trajectory;
class InvariantTracker;
}  // namespace toptrace::physics

namespace toptrace::viz {

// A still at simulated time t: the trace from 0 to t, the view as given, no HUD.
FrameScene still_frame(const physics::Trajectory& trajectory, const options::ViewOptions& view,
                       double t);

class AnimationFrames {
 public:
  // `duration`: the simulated span shown (options::shown_duration), within the trajectory's.
  // `image_height`: px of the frames, for the HUD (its size is given for 720 px).
  AnimationFrames(const physics::Trajectory& trajectory, const options::ViewOptions& view,
                  const options::AnimationOptions& animation, double duration, int image_height);
  ~AnimationFrames();
  AnimationFrames(const AnimationFrames&) = delete;
  AnimationFrames& operator=(const AnimationFrames&) = delete;

  // options::frame_count and options::frame_time of this animation.
  std::int64_t count() const;
  double time(std::int64_t k) const;

  // Frame k. In order (k, k + 1, …) the trace grows by the samples since the previous frame;
  // any other k rebuilds it from frame 0, so frame k is the same however it is reached.
  FrameScene frame(std::int64_t k);

 private:
  void grow_trace_to(std::int64_t k);

  const physics::Trajectory& trajectory_;
  options::ViewOptions view_;
  options::AnimationOptions animation_;
  double duration_ = 0;
  int image_height_ = 0;
  std::unique_ptr<physics::InvariantTracker> energy_;  // for the HUD's |ΔE|/E (no Eigen here)
  TracePoints trace_;                                  // grown up to frame trace_frame_
  std::int64_t trace_frame_ = -1;
};

}  // namespace toptrace::viz
