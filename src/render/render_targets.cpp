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
    : gl_(gl), width_(width), height_(height), samples_(samples) {
  GLint max_samples = 1;
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (samples > max_samples)
    throw RuntimeError("OpenGL: " + std::to_string(samples) + "x MSAA asked, the context allows " +
                       std::to_string(max_samples));
  const auto make = [&](GLenum format, int n) {
    GlRenderbuffer rb(gl);
    gl.BindRenderbuffer(GL_RENDERBUFFER, rb.get());
    if (n > 1)
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, format, width, height);
    else
      gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    return rb;
  };
  const auto attach = [&](const GlFramebuffer& fbo, const GlRenderbuffer& color,
                          const GlRenderbuffer& depth, const char* what) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.get());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.get());
    check_complete(gl, what);
  };
  color_ = make(GL_RGBA8, 1);
  depth_ = make(GL_DEPTH_COMPONENT24, 1);
  single_fbo_ = GlFramebuffer(gl);
  attach(single_fbo_, color_, depth_, "single-sample");
  if (samples > 1) {
    ms_color_ = make(GL_RGBA8, samples);
    ms_depth_ = make(GL_DEPTH_COMPONENT24, samples);
    ms_fbo_ = GlFramebuffer(gl);
    attach(ms_fbo_, ms_color_, ms_depth_, "multisampled");
  }
}

void RenderTargets::bind_single() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, single_fbo_.get());
  gl_.Viewport(0, 0, width_, height_);
}

void RenderTargets::bind_multisampled() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, ms_fbo_.get());
  gl_.Viewport(0, 0, width_, height_);
}

void RenderTargets::resolve(const PixelRect& r) const {
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_.get());
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, single_fbo_.get());
  gl_.BlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
}

void RenderTargets::read_back(std::vector<std::uint8_t>& rgba) const {
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, single_fbo_.get());
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
}

}  // namespace toptrace::render
