#pragma once
// The framebuffers a frame is drawn into: multisampled colour + depth, resolved by a blit into a
// single-sample colour buffer that is read back. With 1 sample there is no resolve step.
#include <cstdint>
#include <vector>

#include "render/gl_objects.hpp"

namespace toptrace::render {

class RenderTargets {
 public:
  // Throws RuntimeError when the framebuffer is incomplete or `samples` exceeds GL_MAX_SAMPLES.
  RenderTargets(const GlApi& gl, int width, int height, int samples);
  void bind_for_drawing() const;
  // Resolves (if multisampled) and reads RGBA8 rows bottom-up into `rgba`.
  void read_back(std::vector<std::uint8_t>& rgba) const;

 private:
  const GlApi& gl_;
  int width_;
  int height_;
  int samples_;
  GlRenderbuffer color_, depth_, resolved_;
  GlFramebuffer draw_fbo_, resolve_fbo_;
};

}  // namespace toptrace::render
