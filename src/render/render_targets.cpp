#include "render/render_targets.hpp"

#include <algorithm>
#include <string>
#include <string_view>

#include "util/error.hpp"

namespace toptrace::render {

namespace {

constexpr int kFirstTilePx = 64;  // multisampled buffer before the first frame asks for more
constexpr int kTileStepPx = 128;  // the multisampled buffer grows in steps of this
constexpr GLenum kPackInvertMesa = 0x8758;  // GL_PACK_INVERT_MESA (GL_MESA_pack_invert)

void check_complete(const GlApi& gl, const char* what) {
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw RuntimeError(std::string("OpenGL: ") + what + " framebuffer incomplete (status " +
                       std::to_string(status) + ")");
}

void allocate(const GlApi& gl, const GlRenderbuffer& rb, GLenum format, int samples, int width,
              int height) {
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb.get());
  if (samples > 1)
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else
    gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
}

void attach(const GlApi& gl, const GlFramebuffer& fbo, const GlRenderbuffer& color,
            const GlRenderbuffer& depth, const char* what) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo.get());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.get());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.get());
  check_complete(gl, what);
}

bool has_extension(const GlApi& gl, const char* name) {
  GLint count = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* ext = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, i));
    if (ext && std::string_view(ext) == name) return true;
  }
  return false;
}

}  // namespace

RenderTargets::RenderTargets(const GlApi& gl, int width, int height, int samples)
    : gl_(gl), width_(width), height_(height), samples_(samples) {
  GLint max_samples = 1;
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (samples > max_samples)
    throw RuntimeError("OpenGL: " + std::to_string(samples) + "x MSAA asked, the context allows " +
                       std::to_string(max_samples));
  // Rows top-down straight from the copy: a 4K frame's flip was ~2 ms on the renderer's thread.
  pack_invert_ = has_extension(gl, "GL_MESA_pack_invert");
  color_ = GlRenderbuffer(gl);
  depth_ = GlRenderbuffer(gl);
  allocate(gl, color_, GL_RGBA8, 1, width, height);
  allocate(gl, depth_, GL_DEPTH_COMPONENT24, 1, width, height);
  single_fbo_ = GlFramebuffer(gl);
  attach(gl, single_fbo_, color_, depth_, "single-sample");
  if (samples > 1) {
    ms_color_ = GlRenderbuffer(gl);
    ms_depth_ = GlRenderbuffer(gl);
    ms_fbo_ = GlFramebuffer(gl);
    reserve_tile(std::min(width, kFirstTilePx), std::min(height, kFirstTilePx));
  }
}

void RenderTargets::reserve_tile(int w, int h) {
  if (w <= tile_width_ && h <= tile_height_) return;
  // Grown in steps of kTileStepPx, not to the pixel: an animation's rectangles grow a little
  // from frame to frame, and each new buffer is filled (and its memory first touched) anew.
  const auto step = [](int v, int limit) {
    return std::min((v + kTileStepPx - 1) / kTileStepPx * kTileStepPx, std::max(v, limit));
  };
  tile_width_ = std::max(step(w, width_), tile_width_);
  tile_height_ = std::max(step(h, height_), tile_height_);
  allocate(gl_, ms_color_, GL_RGBA8, samples_, tile_width_, tile_height_);
  allocate(gl_, ms_depth_, GL_DEPTH_COMPONENT24, samples_, tile_width_, tile_height_);
  attach(gl_, ms_fbo_, ms_color_, ms_depth_, "multisampled");
}

void RenderTargets::bind_single() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, single_fbo_.get());
  gl_.Viewport(0, 0, width_, height_);
}

void RenderTargets::begin_batch() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, ms_fbo_.get());
  gl_.Disable(GL_SCISSOR_TEST);  // a whole-buffer clear: llvmpipe's fast path
  gl_.Viewport(0, 0, tile_width_, tile_height_);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void RenderTargets::begin_tile(const PixelRect& t, TilePlace at) const {
  // Whole-image viewport moved by whole pixels: the tile's pixels land at `at`.
  gl_.Viewport(at.x - t.x0, at.y - t.y0, width_, height_);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Scissor(at.x, at.y, t.x1 - t.x0, t.y1 - t.y0);
}

void RenderTargets::resolve_tile(const PixelRect& t, TilePlace at) const {
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_.get());
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, single_fbo_.get());
  gl_.BlitFramebuffer(at.x, at.y, at.x + t.x1 - t.x0, at.y + t.y1 - t.y0, t.x0, t.y0, t.x1, t.y1,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

bool RenderTargets::read_back(Image& image) const {
  if (image.width != width_ || image.height != height_) image = Image(width_, height_);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, single_fbo_.get());
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  if (pack_invert_) gl_.PixelStorei(kPackInvertMesa, GL_TRUE);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  if (pack_invert_) gl_.PixelStorei(kPackInvertMesa, GL_FALSE);
  return pack_invert_;
}

void RenderTargets::read_depth(std::vector<float>& depth) const {
  const std::size_t w = static_cast<std::size_t>(width_), h = static_cast<std::size_t>(height_);
  std::vector<float> rows(w * h);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, single_fbo_.get());
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl_.ReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, rows.data());
  depth.resize(w * h);
  for (std::size_t y = 0; y < h; ++y)  // GL's rows are bottom-up
    std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * w), w,
                depth.begin() + static_cast<std::ptrdiff_t>(y * w));
}

}  // namespace toptrace::render
