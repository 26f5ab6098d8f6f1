#pragma once
// The framebuffers of a frame: a single-sample colour + depth buffer that receives everything
// and is read back, and (with MSAA) a multisampled colour + depth buffer in which the meshes are
// drawn inside their screen rectangles and resolved into the first by blits.
#include <cstdint>
#include <vector>

#include "render/gl_objects.hpp"
#include "render/screen_rects.hpp"

namespace toptrace::render {

class RenderTargets {
 public:
  // Throws RuntimeError when a framebuffer is incomplete or `samples` exceeds GL_MAX_SAMPLES.
  RenderTargets(const GlApi& gl, int width, int height, int samples);
  bool multisampled() const { return samples_ > 1; }
  void bind_single() const;
  void bind_multisampled() const;  // only when multisampled()
  // Resolves the multisampled colour inside `rect` into the single-sample buffer. The scissor
  // test must be off (it applies to blits).
  void resolve(const PixelRect& rect) const;
  // Reads the single-sample colour, RGBA8 rows bottom-up, into `rgba`.
  void read_back(std::vector<std::uint8_t>& rgba) const;

 private:
  const GlApi& gl_;
  int width_;
  int height_;
  int samples_;
  GlRenderbuffer color_, depth_, ms_color_, ms_depth_;
  GlFramebuffer single_fbo_, ms_fbo_;
};

}  // namespace toptrace::render
