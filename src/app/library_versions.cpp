#include "app/library_versions.hpp"

#include <exception>

#include "media/codec_versions.hpp"
#include "plot/plplot_version.hpp"
#include "render/gl_info.hpp"

namespace toptrace::app {
namespace {

// "Mesa 22.3.6 (osmesa: RENDERER, OpenGL VERSION)": Mesa's release is the word after "Mesa " in
// GL_VERSION ("4.5 (Core Profile) Mesa 22.3.6").
std::string mesa_line() {
  try {
    const render::GlInfo gl = render::query_gl_context(options::Backend::OSMesa);
    std::string mesa = "Mesa";
    if (const auto at = gl.version.find("Mesa "); at != std::string::npos)
      mesa = gl.version.substr(at, gl.version.find(' ', at + 5) - at);
    return mesa + " (" + gl.backend + ": " + gl.renderer + ", OpenGL " + gl.version + ")";
  } catch (const std::exception& e) {
    return std::string("Mesa: no OSMesa context: ") + e.what();
  }
}

}  // namespace

std::string library_versions() {
  return mesa_line() + "\n" + media::libavcodec_version() + "\n" + media::x264_version() + "\n" +
         plot::plplot_version() + "\n";
}

}  // namespace toptrace::app
