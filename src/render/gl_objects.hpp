#pragma once
// RAII owners of GL object names. Each keeps a pointer to the GlApi of its context; the renderer
// destroys them before the context and with the context current.
#include <string>
#include <utility>

#include "render/gl_api.hpp"

namespace toptrace::render {

template <class Traits>
class GlObject {
 public:
  GlObject() = default;
  explicit GlObject(const GlApi& gl) : gl_(&gl), id_(Traits::create(gl)) {}
  GlObject(const GlApi& gl, GLuint adopted) : gl_(&gl), id_(adopted) {}
  ~GlObject() { reset(); }
  GlObject(GlObject&& o) noexcept : gl_(o.gl_), id_(std::exchange(o.id_, 0)) {}
  GlObject& operator=(GlObject&& o) noexcept {
    if (this != &o) {
      reset();
      gl_ = o.gl_;
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  GLuint get() const { return id_; }
  void reset() {
    if (id_) Traits::destroy(*gl_, id_);
    id_ = 0;
  }

 private:
  const GlApi* gl_ = nullptr;
  GLuint id_ = 0;
};

struct BufferTraits {
  static GLuint create(const GlApi& gl) {
    GLuint id = 0;
    gl.GenBuffers(1, &id);
    return id;
  }
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
  static GLuint create(const GlApi& gl) {
    GLuint id = 0;
    gl.GenVertexArrays(1, &id);
    return id;
  }
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteVertexArrays(1, &id); }
};
struct FramebufferTraits {
  static GLuint create(const GlApi& gl) {
    GLuint id = 0;
    gl.GenFramebuffers(1, &id);
    return id;
  }
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteFramebuffers(1, &id); }
};
struct RenderbufferTraits {
  static GLuint create(const GlApi& gl) {
    GLuint id = 0;
    gl.GenRenderbuffers(1, &id);
    return id;
  }
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteRenderbuffers(1, &id); }
};
struct ShaderTraits {
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteShader(id); }
};
struct ProgramTraits {
  static GLuint create(const GlApi& gl) { return gl.CreateProgram(); }
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteProgram(id); }
};

using GlBuffer = GlObject<BufferTraits>;
using GlVertexArray = GlObject<VertexArrayTraits>;
using GlFramebuffer = GlObject<FramebufferTraits>;
using GlRenderbuffer = GlObject<RenderbufferTraits>;
using GlShader = GlObject<ShaderTraits>;
using GlProgram = GlObject<ProgramTraits>;

// Compiles and links a vertex + fragment program. Throws RuntimeError with the info log.
GlProgram link_program(const GlApi& gl, const char* vertex_name, const std::string& vertex_text,
                       const char* fragment_name, const std::string& fragment_text);

}  // namespace toptrace::render
