#pragma once
// What GL a renderer runs on, as plain strings: for the environment a hash library records
// (regression::environment_from_gl), since exact pixels repeat only on the same GL.
#include <optional>
#include <string>

#include "options/render_options.hpp"

namespace toptrace::render {

class Renderer;

struct GlInfo {
  std::string backend;   // options::backend_name: "osmesa", "egl"
  std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;   // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
};

// Splits Renderer::description() ("<context>: <GL_RENDERER>, OpenGL <GL_VERSION>"). A text of
// another layout is kept whole as `renderer` (version empty), so it still has to match exactly.
GlInfo parse_gl_description(const std::string& description, options::Backend backend);

GlInfo gl_info(const Renderer& renderer);

// Makes a 2x2 renderer on `backend` only to ask; nullopt when no context can be made.
std::optional<GlInfo> probe_gl(options::Backend backend);

// Makes only a context on `backend` (no renderer, no shaders: a few ms) and asks it, for
// `toptrace --version`. Throws RuntimeError with the backend's reason when there is none.
GlInfo query_gl_context(options::Backend backend);

}  // namespace toptrace::render
