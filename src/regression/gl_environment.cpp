#include "regression/gl_environment.hpp"

#include <utility>

#include "options/render_options.hpp"
#include "render/gl_info.hpp"
#include "toptrace/version.hpp"

namespace toptrace::regression {

Environment current_environment() {
  if (const auto gl = render::probe_gl(options::Backend::OSMesa))
    return environment_from_gl(kVersion, gl->backend, gl->renderer, gl->version);
  return environment_without_gl(kVersion);
}

Environment renderer_environment(const render::Renderer& renderer, std::string toptrace_version) {
  const render::GlInfo gl = render::gl_info(renderer);
  return environment_from_gl(std::move(toptrace_version), gl.backend, gl.renderer, gl.version);
}

}  // namespace toptrace::regression
