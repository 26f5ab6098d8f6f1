// OSMesa backend: OSMesaCreateContextAttribs with a core profile; a 2x2 colour buffer satisfies
// OSMesaMakeCurrent, the pictures go into the renderer's FBOs.
#include <GL/osmesa.h>

#include <array>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "render/gl_context.hpp"
#include "util/error.hpp"

namespace toptrace::render {

namespace {

struct OSMesaContextDeleter {
  void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};
using OSMesaContextPtr = std::unique_ptr<osmesa_context, OSMesaContextDeleter>;

// What to install, in every refusal: OSMesa comes with Mesa's llvmpipe in one Debian package.
constexpr const char* kInstallHint =
    "install the Debian package libosmesa6 (Mesa's OSMesa with llvmpipe), or try --backend egl";

// Debian 12's libOSMesa (Mesa 22.3) dereferences a null screen inside
// OSMesaCreateContextAttribs when GALLIUM_DRIVER names a driver it cannot start (zink without
// Vulkan, swr, a typo): refuse those before calling it.
void refuse_unusable_gallium_driver() {
  const char* driver = std::getenv("GALLIUM_DRIVER");
  if (!driver || !*driver) return;
  const std::string_view name(driver);
  if (name == "llvmpipe" || name == "softpipe") return;
  throw RuntimeError("OSMesa: GALLIUM_DRIVER=" + std::string(name) +
                     " is set, but OSMesa renders only with llvmpipe or softpipe (Mesa crashes "
                     "on any other driver); unset GALLIUM_DRIVER or set it to llvmpipe");
}

// "; MESA_GL_VERSION_OVERRIDE=3.0 is set and caps the GL version" when it is set.
std::string version_override_note() {
  const char* v = std::getenv("MESA_GL_VERSION_OVERRIDE");
  if (!v || !*v) return "";
  return "; MESA_GL_VERSION_OVERRIDE=" + std::string(v) + " is set and caps the GL version";
}

class OSMesaGlContext final : public GlContext {
 public:
  OSMesaGlContext() {
    refuse_unusable_gallium_driver();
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
          "OSMesa: cannot create an OpenGL 3.3 core context (OSMesaCreateContextAttribs "
          "failed" +
          version_override_note() + "); " + kInstallHint);
    make_current();
  }
  void make_current() override {
    if (!OSMesaMakeCurrent(context_.get(), dummy_.data(), GL_UNSIGNED_BYTE, 2, 2))
      throw RuntimeError(std::string("OSMesa: OSMesaMakeCurrent failed; ") + kInstallHint);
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
