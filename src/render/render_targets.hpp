#pragma once
// The framebuffers of a frame: a single-sample colour + depth buffer that receives everything
// and is read back, and (with MSAA) a multisampled colour + depth buffer in which the meshes are
// drawn, the tiles of their screen rectangles side by side, each tile resolved to its place by a
// blit. The multisampled buffer is only as large as a batch of tiles needs, at most 1024² (a
// full-size one is ~66 MB at 1080p 4×, which llvmpipe fills at allocation).
#include <cstdint>
#include <vector>

#include "render/gl_objects.hpp"
#include "render/screen_rects.hpp"
#include "util/image.hpp"

namespace toptrace::render {

class RenderTargets {
 public:
  // Throws RuntimeError when a framebuffer is incomplete or `samples` exceeds GL_MAX_SAMPLES.
  RenderTargets(const GlApi& gl, int width, int height, int samples);
  bool multisampled() const { return samples_ > 1; }
  void bind_single() const;
  // Grows the multisampled buffer to hold a w × h tile, in steps of 128 pixels up to the image
  // size (never shrinks). Only when multisampled().
  void reserve_tile(int w, int h);
  // Binds the multisampled buffer and clears all of it (to the current clear colour and depth):
  // the start of a batch of tiles (screen_rects.hpp, pack_tiles).
  void begin_batch() const;
  // Draws into the multisampled buffer with the image's `tile` placed at `at` (the viewport
  // shifted by whole pixels) and the scissor test on, limited to it.
  void begin_tile(const PixelRect& tile, TilePlace at) const;
  // Turns the scissor test off (it applies to blits) and resolves the tile drawn at `at` into
  // its place in the single-sample buffer.
  void resolve_tile(const PixelRect& tile, TilePlace at) const;
  // Reads the single-sample colour into `image` (resized if needed): RGBA8 rows top-down when the
  // driver can invert them as it copies (GL_MESA_pack_invert: Mesa's drivers, llvmpipe among
  // them), else bottom-up as GL gives them. Returns whether they are top-down; if not, the caller
  // flips them.
  bool read_back(Image& image) const;
  // Reads the single-sample depth into `depth` (resized): window depths, rows top-down.
  void read_depth(std::vector<float>& depth) const;

 private:
  const GlApi& gl_;
  int width_;
  int height_;
  int samples_;
  bool pack_invert_ = false;  // GL_MESA_pack_invert is available
  int tile_width_ = 0;        // size of the multisampled buffer
  int tile_height_ = 0;
  GlRenderbuffer color_, depth_, ms_color_, ms_depth_;
  GlFramebuffer single_fbo_, ms_fbo_;
};

}  // namespace toptrace::render
