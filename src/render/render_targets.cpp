#include "render/render_targets.hpp"

#include <string>

#include "util/error.hpp"

namespace toptrace::render {

namespace {

void check_complete(const GlApi& gl, const char* what) {
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw RuntimeError(std::string("OpenGL: ") + what + " framebuffer incomplete (status " +
                       std::to_string(status) + ")");
}

}  // namespace

RenderTargets::RenderTargets(const GlApi& gl, int width, int height, int samples)
    : gl_(gl),
      width_(width),
      height_(height),
      samples_(samples),
      color_(gl),
      depth_(gl),
      draw_fbo_(gl) {
  GLint max_samples = 1;
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (samples > max_samples)
    throw RuntimeError("OpenGL: " + std::to_string(samples) + "x MSAA asked, the context allows " +
                       std::to_string(max_samples));
  const auto storage = [&](const GlRenderbuffer& rb, GLenum format, int n) {
    gl.BindRenderbuffer(GL_RENDERBUFFER, rb.get());
    if (n > 1)
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, format, width, height);
    else
      gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  };
  storage(color_, GL_RGBA8, samples);
  storage(depth_, GL_DEPTH_COMPONENT24, samples);
  gl.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.get());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.get());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.get());
  check_complete(gl, "drawing");
  if (samples > 1) {
    resolved_ = GlRenderbuffer(gl);
    resolve_fbo_ = GlFramebuffer(gl);
    storage(resolved_, GL_RGBA8, 1);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.get());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               resolved_.get());
    check_complete(gl, "resolve");
  }
}

void RenderTargets::bind_for_drawing() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.get());
  gl_.Viewport(0, 0, width_, height_);
}

void RenderTargets::read_back(std::vector<std::uint8_t>& rgba) const {
  GLuint source = draw_fbo_.get();
  if (samples_ > 1) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.get());
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.get());
    gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                        GL_NEAREST);
    source = resolve_fbo_.get();
  }
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, source);
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
}

}  // namespace toptrace::render
