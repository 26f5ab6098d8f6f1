// OSMesa backend: OSMesaCreateContextAttribs with a core profile; a 2x2 colour buffer satisfies
// OSMesaMakeCurrent, the pictures go into the renderer's FBOs.
#include <GL/osmesa.h>

#include <array>
#include <memory>

#include "render/gl_context.hpp"
#include "util/error.hpp"

namespace toptrace::render {

namespace {

struct OSMesaContextDeleter {
  void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};
using OSMesaContextPtr = std::unique_ptr<osmesa_context, OSMesaContextDeleter>;

class OSMesaGlContext final : public GlContext {
 public:
  OSMesaGlContext() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_.reset(OSMesaCreateContextAttribs(attributes, nullptr));
    if (!context_)
      throw RuntimeError(
          "OSMesa: cannot create an OpenGL 3.3 core context "
          "(OSMesaCreateContextAttribs failed)");
    make_current();
  }
  void make_current() override {
    if (!OSMesaMakeCurrent(context_.get(), dummy_.data(), GL_UNSIGNED_BYTE, 2, 2))
      throw RuntimeError("OSMesa: OSMesaMakeCurrent failed");
  }
  GlProc get_proc(const char* name) const override {
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
  }
  std::string description() const override { return "osmesa"; }

 private:
  OSMesaContextPtr context_;
  std::array<unsigned char, 2 * 2 * 4> dummy_{};
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context() {
  return std::make_unique<OSMesaGlContext>();
}

}  // namespace toptrace::render
