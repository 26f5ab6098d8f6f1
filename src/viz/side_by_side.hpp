#pragma once
// Two animations in one video, on one clock: the left scene in the left half of each frame, the
// right one in the right half, each with its own title, HUD, labels and inset. Frame k shows
// both at t_k = k · speed / fps (the same fps and speed: options::check_same_clock); the
// shorter one holds its last frame until the longer one ends.
#include <cstdint>
#include <string>

#include "options/render_options.hpp"
#include "viz/animation_frames.hpp"

namespace toptrace::viz {

// One side: its trajectory, view, animation, span shown and title.
struct SideInput {
  const physics::Trajectory* trajectory = nullptr;
  options::ViewOptions view;
  options::AnimationOptions animation;
  double duration = 0;  // simulated span shown, s
  std::string title;
};

// The halves of a width × height frame: both even, left first, together the whole width.
struct SideBySideLayout {
  int left_width = 0;
  int right_width = 0;
  int height = 0;
};
SideBySideLayout side_by_side_layout(int width, int height);

// The two halves' render options: `whole` (the left scene's, at the video's size) narrowed to the
// left half; the right scene's own `right` (its background, labels) at the right half's size
// with the left's samples and backend.
struct HalfOptions {
  options::RenderOptions left, right;
};
HalfOptions side_by_side_options(const options::RenderOptions& whole, options::RenderOptions right,
                                 const SideBySideLayout& layout);

class SideBySideFrames {
 public:
  // Throws InputError when the two clocks differ (options::check_same_clock, naming the titles).
  SideBySideFrames(const SideInput& left, const SideInput& right, int width, int height);

  std::int64_t count() const;  // the longer animation's frame count
  double time(std::int64_t k) const;
  const SideBySideLayout& layout() const { return layout_; }

  // Frame k of each side (the side's last frame once it has ended), titled.
  FrameScene left(std::int64_t k);
  FrameScene right(std::int64_t k);
  AnimationFrames& left_frames() { return left_; }
  AnimationFrames& right_frames() { return right_; }

 private:
  FrameScene side(AnimationFrames& frames, const std::string& title,
                  const options::ViewOptions& view, std::int64_t k);

  SideBySideLayout layout_;
  SideInput left_input_, right_input_;
  AnimationFrames left_, right_;
};

}  // namespace toptrace::viz
