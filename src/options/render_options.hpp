#pragma once
// How frames become pictures: size, anti-aliasing, backend, background. Plain data: the scene
// reader fills it, the command line overrides it, the renderer reads it.
#include <filesystem>

namespace toptrace::options {

enum class Backend {
  OSMesa,  // Mesa's off-screen library (llvmpipe); removed upstream in Mesa 25.1
  EGL,     // EGL without a display: surfaceless Mesa platform, else the device platform (GPUs)
};

struct RenderOptions {
  int width = 1280;  // pixels, even, 2..kMaxImageSide (limits.hpp)
  int height = 720;  // pixels, even
  int msaa = 4;      // samples per pixel: one of kMsaaSamples
  Backend backend = Backend::OSMesa;
  bool transparent = false;  // clear to alpha 0: PNGs with a see-through background
  bool labels = true;        // draw FrameScene::labels with Cairo over the image
  // For developers and benchmarks, not in scene files:
  bool measure_phases = false;       // fill Renderer::last_timings() (waits after each phase)
  std::filesystem::path shader_dir;  // empty: shaders/ next to the executable, else built in
};

}  // namespace toptrace::options
