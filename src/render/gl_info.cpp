#include "render/gl_info.hpp"

#include <GL/glcorearb.h>

#include <exception>
#include <memory>

#include "options/names.hpp"
#include "render/gl_context.hpp"
#include "render/renderer.hpp"
#include "util/error.hpp"

namespace toptrace::render {

GlInfo parse_gl_description(const std::string& description, options::Backend backend) {
  GlInfo info;
  info.backend = std::string(options::backend_name(backend));
  const auto colon = description.find(": ");
  const auto gl = description.rfind(", OpenGL ");
  if (colon == std::string::npos || gl == std::string::npos || gl < colon) {
    info.renderer = description;
    return info;
  }
  info.renderer = description.substr(colon + 2, gl - colon - 2);
  info.version = description.substr(gl + 9);
  return info;
}

GlInfo gl_info(const Renderer& renderer) {
  return parse_gl_description(renderer.description(), renderer.options().backend);
}

std::optional<GlInfo> probe_gl(options::Backend backend) {
  options::RenderOptions o;
  o.width = 2;
  o.height = 2;
  o.msaa = 1;
  o.backend = backend;
  o.measure_phases = false;
  try {
    return gl_info(Renderer(o));
  } catch (const std::exception&) {
    return std::nullopt;  // no context here: the caller records "unknown"
  }
}

GlInfo query_gl_context(options::Backend backend) {
  const std::unique_ptr<GlContext> context = make_context(backend);  // and current
  const auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(context->get_proc("glGetString"));
  if (!get_string) throw RuntimeError(context->description() + ": no glGetString");
  const auto text = [&](GLenum what) {
    const GLubyte* s = get_string(what);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  GlInfo info;
  info.backend = std::string(options::backend_name(backend));
  info.renderer = text(GL_RENDERER);
  info.version = text(GL_VERSION);
  return info;
}

}  // namespace toptrace::render
