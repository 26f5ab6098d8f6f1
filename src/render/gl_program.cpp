#include <string>
#include <vector>

#include "render/gl_objects.hpp"
#include "util/error.hpp"

namespace toptrace::render {

namespace {

GlShader compile(const GlApi& gl, GLenum type, const char* name, const std::string& text) {
  GlShader shader(gl, gl.CreateShader(type));
  const char* source = text.c_str();
  gl.ShaderSource(shader.get(), 1, &source, nullptr);
  gl.CompileShader(shader.get());
  GLint ok = 0;
  gl.GetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetShaderiv(shader.get(), GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    gl.GetShaderInfoLog(shader.get(), length, nullptr, log.data());
    throw RuntimeError(std::string("shader ") + name + " does not compile: " + log.data());
  }
  return shader;
}

}  // namespace

GlProgram link_program(const GlApi& gl, const char* vertex_name, const std::string& vertex_text,
                       const char* fragment_name, const std::string& fragment_text) {
  const GlShader vs = compile(gl, GL_VERTEX_SHADER, vertex_name, vertex_text);
  const GlShader fs = compile(gl, GL_FRAGMENT_SHADER, fragment_name, fragment_text);
  GlProgram program(gl);
  gl.AttachShader(program.get(), vs.get());
  gl.AttachShader(program.get(), fs.get());
  gl.LinkProgram(program.get());
  GLint ok = 0;
  gl.GetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetProgramiv(program.get(), GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    gl.GetProgramInfoLog(program.get(), length, nullptr, log.data());
    throw RuntimeError(std::string("shaders ") + vertex_name + " + " + fragment_name +
                       " do not link: " + log.data());
  }
  return program;
}

}  // namespace toptrace::render
