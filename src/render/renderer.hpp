#pragma once
// Draws a viz::FrameScene off-screen with OpenGL 3.3 core and returns the picture.
// Made once per animation: contexts, shaders, meshes and framebuffers are created in the
// constructor and reused; per frame only the line vertices are streamed into a buffer that
// grows when it must. Not thread-safe; one renderer per thread.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "options/render_options.hpp"
#include "util/image.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::render {

// Where the last frame's time went, ms (zeros unless options::RenderOptions::measure_phases, which
// waits for the GL work after each phase and so costs a little itself).
struct FrameTimings {
  double clear_ms = 0;    // clear of the single-sample buffer
  double meshes_ms = 0;   // opaque meshes (multisampled rectangles) and translucent ones
  double resolve_ms = 0;  // the multisampled rectangles' resolve blits
  double lines_ms = 0;    // arrow shafts, sphere circles, trace
  double read_ms = 0;     // glReadPixels
  double copy_ms = 0;     // row flip (and un-premultiply when transparent)
  double labels_ms = 0;   // Cairo labels over the image
};

// The most memory a Renderer of these options holds at once, for estimating a render before it
// starts: its colour and depth targets (8 bytes a pixel, in the GL driver), the image read back
// (4), the multisampled tile buffer (at most 1024² pixels × samples × 8), measured with llvmpipe.
std::uint64_t renderer_memory_bytes(const options::RenderOptions& options);

class Renderer {
 public:
  // Throws InputError for bad options (odd size, msaa not 1/2/4/8) and RuntimeError when the
  // backend cannot give a GL 3.3 core context or a shader does not build.
  explicit Renderer(const options::RenderOptions& options);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  Image render(const viz::FrameScene& scene);
  // The same into `image` (resized if needed), so an animation reuses one allocation.
  void render_into(const viz::FrameScene& scene, Image& image);

  // The depth buffer of the last frame: width × height window depths in [0, 1], rows top-down,
  // of its opaque meshes (lines, labels and translucent meshes write none), the depth its lines
  // were tested against (GL_LEQUAL). For vector pages (vector_page.hpp).
  std::vector<float> last_depth() const;

  const options::RenderOptions& options() const;
  const FrameTimings& last_timings() const;
  // GL_RENDERER and GL_VERSION of the context, and the backend's description.
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace toptrace::render
