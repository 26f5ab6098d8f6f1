#include "render/render_options.hpp"

#include <string>

#include "util/error.hpp"

namespace toptrace::render {

Backend backend_from_name(std::string_view name) {
  if (name == "osmesa") return Backend::OSMesa;
  if (name == "egl") return Backend::EGL;
  throw InputError("render backend: found '" + std::string(name) + "', expected 'osmesa' or 'egl'");
}

std::string_view backend_name(Backend backend) {
  return backend == Backend::OSMesa ? "osmesa" : "egl";
}

void validate(const RenderOptions& o) {
  const auto size = std::to_string(o.width) + "x" + std::to_string(o.height);
  require_input(o.width > 0 && o.height > 0 && o.width <= 8192 && o.height <= 8192,
                "image size: found " + size + ", expected width and height in 2..8192");
  require_input(
      o.width % 2 == 0 && o.height % 2 == 0,
      "image size: found " + size + ", expected even width and height (H.264 yuv420p needs them)");
  require_input(o.msaa == 1 || o.msaa == 2 || o.msaa == 4 || o.msaa == 8,
                "msaa: found " + std::to_string(o.msaa) + ", expected 1, 2, 4 or 8");
}

}  // namespace toptrace::render
