#pragma once
// An off-screen OpenGL 3.3 core context from one backend. The renderer draws into its own
// framebuffer objects, so a context needs no window or pbuffer of its own.
#include <memory>
#include <string>

#include "options/render_options.hpp"

namespace toptrace::render {

// Any entry point, cast to its real type by GlApi::load. No GL header here: osmesa.h brings the
// old GL/gl.h, which must not meet glcorearb.h in one file.
using GlProc = void (*)();

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes this context current on the calling thread. Throws RuntimeError on failure.
  virtual void make_current() = 0;
  // Entry points of this context (valid while it lives).
  virtual GlProc get_proc(const char* name) const = 0;
  // "osmesa" / "egl surfaceless" / "egl device N".
  virtual std::string description() const = 0;
};

// Creates and makes current a core-profile 3.3 context. Throws RuntimeError with the backend's
// reason when it cannot (no libOSMesa, no EGL platform, no GL 3.3).
std::unique_ptr<GlContext> make_osmesa_context();
std::unique_ptr<GlContext> make_egl_context();
std::unique_ptr<GlContext> make_context(options::Backend backend);

}  // namespace toptrace::render
