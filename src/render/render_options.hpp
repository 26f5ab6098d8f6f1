#pragma once
// How the renderer makes pictures: size, anti-aliasing, backend, background.
#include <filesystem>
#include <string_view>

namespace toptrace::render {

enum class Backend {
  OSMesa,  // Mesa's off-screen library (llvmpipe); removed upstream in Mesa 25.1
  EGL,     // EGL without a display: surfaceless Mesa platform, else the device platform (GPUs)
};

// "osmesa" or "egl"; throws InputError naming what was found and what is expected.
Backend backend_from_name(std::string_view name);
std::string_view backend_name(Backend backend);

struct RenderOptions {
  int width = 1280;  // pixels, even
  int height = 720;  // pixels, even
  int msaa = 4;      // samples per pixel: 1 (off), 2, 4 or 8
  Backend backend = Backend::OSMesa;
  bool transparent = false;          // clear to alpha 0: PNGs with a see-through background
  bool labels = true;                // draw FrameScene::labels with Cairo over the image
  bool measure_phases = false;       // fill Renderer::last_timings() (waits after each phase)
  std::filesystem::path shader_dir;  // empty: shaders/ next to the executable, else built in
};

// Throws InputError unless the size is even and positive (≤ 8192) and msaa ∈ {1, 2, 4, 8}.
void validate(const RenderOptions& options);

}  // namespace toptrace::render
