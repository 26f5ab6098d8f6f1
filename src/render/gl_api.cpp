#include "render/gl_api.hpp"

#include <string>

#include "util/error.hpp"

namespace toptrace::render {

GlApi GlApi::load(const ProcLoader& get_proc) {
  GlApi gl;
  const auto one = [&](const char* name) {
    AnyProc p = get_proc(name);
    if (!p) throw RuntimeError(std::string("OpenGL: the context has no entry point ") + name);
    return p;
  };
#define TOPTRACE_GL_LOAD(suffix, name) \
  gl.name = reinterpret_cast<PFNGL##suffix##PROC>(one("gl" #name));
  TOPTRACE_GL_FUNCTIONS(TOPTRACE_GL_LOAD)
#undef TOPTRACE_GL_LOAD
  return gl;
}

}  // namespace toptrace::render
