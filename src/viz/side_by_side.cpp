#include "viz/side_by_side.hpp"

#include <algorithm>

#include "options/checks.hpp"
#include "util/error.hpp"
#include "viz/image_scale.hpp"
#include "viz/text_box.hpp"

namespace toptrace::viz {
namespace {

const SideInput& checked(const SideInput& left, const SideInput& right) {
  if (const options::Problem p =
          options::check_same_clock(left.animation, left.title, right.animation, right.title))
    throw InputError("side by side: " + *p);
  return left;
}

// The title of a side, in its bottom-left corner (the HUD is top left, the inset bottom right),
// above a caption already there (the traced axis of an unusual body).
void add_title(FrameScene& frame, const std::string& title, const options::ViewOptions& view) {
  if (title.empty()) return;
  const options::StyleOptions& s = view.style;
  ScreenText t = text_box(s, ScreenText::Anchor::BottomLeft, title, 0.85f * s.label_size_px,
                          0.3f * s.label_size_px);
  t.stack_gap_px = 0.5f * s.hud_margin_px;
  frame.screen_texts.push_back(std::move(t));
}

}  // namespace

SideBySideLayout side_by_side_layout(int width, int height) {
  const int left = std::max(2, width / 4 * 2);  // even
  return {left, std::max(2, width - left), height};
}

HalfOptions side_by_side_options(const options::RenderOptions& whole, options::RenderOptions right,
                                 const SideBySideLayout& layout) {
  options::RenderOptions left = whole;
  left.width = layout.left_width;
  left.height = layout.height;
  right.width = layout.right_width;
  right.height = layout.height;
  right.msaa = whole.msaa;
  right.backend = whole.backend;
  right.measure_phases = whole.measure_phases;
  return {left, right};
}

SideBySideFrames::SideBySideFrames(const SideInput& left, const SideInput& right, int width,
                                   int height)
    : layout_(side_by_side_layout(width, height)),
      left_input_(checked(left, right)),
      right_input_(right),
      left_(*left.trajectory, left.view, left.animation, left.duration, layout_.left_width, height),
      right_(*right.trajectory, right.view, right.animation, right.duration, layout_.right_width,
             height) {}

std::int64_t SideBySideFrames::count() const {
  return std::max(left_.count(), right_.count());
}

double SideBySideFrames::time(std::int64_t k) const {
  return static_cast<double>(k) * left_input_.animation.speed / left_input_.animation.fps;
}

FrameScene SideBySideFrames::side(AnimationFrames& frames, const std::string& title,
                                  const options::ViewOptions& view, std::int64_t k) {
  FrameScene f = frames.frame(std::min(k, frames.count() - 1));
  add_title(f, title, scaled_for_image(view, layout_.height));
  return f;
}

FrameScene SideBySideFrames::left(std::int64_t k) {
  return side(left_, left_input_.title, left_input_.view, k);
}

FrameScene SideBySideFrames::right(std::int64_t k) {
  return side(right_, right_input_.title, right_input_.view, k);
}

}  // namespace toptrace::viz
