// EGL backend without any display server: the Mesa surfaceless platform first (llvmpipe here),
// then each device of EGL_EXT_platform_device (GPUs). Desktop GL via eglBindAPI, no surface:
// the renderer draws into FBOs, so EGL_KHR_surfaceless_context is all that is needed.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "render/gl_context.hpp"
#include "util/error.hpp"

namespace toptrace::render {

namespace {

std::string egl_error_text() {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "0x%04x", static_cast<unsigned>(eglGetError()));
  return buffer;
}

// Owns an initialised display and a context on it.
class EglGlContext final : public GlContext {
 public:
  EglGlContext(EGLDisplay display, std::string description)
      : display_(display), description_(std::move(description)) {}
  ~EglGlContext() override {
    if (context_ != EGL_NO_CONTEXT) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display_, context_);
    }
    // No eglTerminate: a platform's display is one per process and not reference counted, so
    // terminating it would kill the contexts of other renderers alive on it.
  }
  EglGlContext(const EglGlContext&) = delete;
  EglGlContext& operator=(const EglGlContext&) = delete;

  // Returns an empty string on success, else why not.
  std::string create() {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) return "eglInitialize " + egl_error_text();
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    const std::string ext = extensions ? extensions : "";
    if (ext.find("EGL_KHR_surfaceless_context") == std::string::npos)
      return "no EGL_KHR_surfaceless_context";
    if (!eglBindAPI(EGL_OPENGL_API)) return "eglBindAPI(EGL_OPENGL_API) " + egl_error_text();
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (ext.find("EGL_KHR_no_config_context") == std::string::npos &&
        ext.find("EGL_MESA_configless_context") == std::string::npos) {
      const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint count = 0;
      if (!eglChooseConfig(display_, want, &config, 1, &count) || count < 1)
        return "no EGL config for OpenGL";
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 3,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) return "eglCreateContext (GL 3.3 core) " + egl_error_text();
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      return "eglMakeCurrent " + egl_error_text();
    return {};
  }

  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw RuntimeError("EGL: eglMakeCurrent failed " + egl_error_text());
  }
  GlProc get_proc(const char* name) const override {
    return reinterpret_cast<GlProc>(eglGetProcAddress(name));
  }
  std::string description() const override { return description_; }

 private:
  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string description_;
};

bool has_client_extension(const char* name) {
  const char* all = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  return all && std::string(all).find(name) != std::string::npos;
}

}  // namespace

std::unique_ptr<GlContext> make_egl_context() {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display)
    throw RuntimeError(
        "EGL: no eglGetPlatformDisplayEXT (EGL_EXT_platform_base); install the Debian packages "
        "libegl1 and libegl-mesa0 (Mesa's EGL), or try --backend osmesa");
  std::string why;
  if (has_client_extension("EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) {
      auto context = std::make_unique<EglGlContext>(d, "egl surfaceless");
      why = context->create();
      if (why.empty()) return context;
      why = "surfaceless: " + why;
    }
  }
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (query_devices && has_client_extension("EGL_EXT_platform_device")) {
    EGLint count = 0;
    query_devices(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    query_devices(count, devices.data(), &count);
    for (EGLint i = 0; i < count; ++i) {
      EGLDisplay d =
          get_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr);
      if (d == EGL_NO_DISPLAY) continue;
      auto context = std::make_unique<EglGlContext>(d, "egl device " + std::to_string(i));
      const std::string reason = context->create();
      if (reason.empty()) return context;
      why += "; device " + std::to_string(i) + ": " + reason;
    }
  }
  throw RuntimeError(
      "EGL: no display-less OpenGL 3.3 core context (" +
      (why.empty() ? std::string("no surfaceless or device platform") : why) +
      "); install the Debian packages libegl1 and libegl-mesa0 (Mesa's EGL) and libgl1-mesa-dri "
      "(its llvmpipe driver), or try --backend osmesa");
}

std::unique_ptr<GlContext> make_context(options::Backend backend) {
  return backend == options::Backend::OSMesa ? make_osmesa_context() : make_egl_context();
}

}  // namespace toptrace::render
