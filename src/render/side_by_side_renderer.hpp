#pragma once
// Two frames drawn side by side into one image (viz::SideBySideFrames): each half by its own
// renderer, with its own scene's background and label settings, then pasted beside each other.
#include "options/render_options.hpp"
#include "render/renderer.hpp"
#include "util/image.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::render {

class SideBySideRenderer {
 public:
  // `left` and `right`: the two halves' options (their widths add up to the image's, the
  // heights are equal; InputError otherwise).
  SideBySideRenderer(const options::RenderOptions& left, const options::RenderOptions& right);

  Image render(const viz::FrameScene& left, const viz::FrameScene& right);
  // The same into `image` (resized if needed).
  void render_into(const viz::FrameScene& left, const viz::FrameScene& right, Image& image);

  const Renderer& left_renderer() const { return left_; }

 private:
  Renderer left_, right_;
  Image left_half_, right_half_;
};

}  // namespace toptrace::render
