# cmake -DOUTPUT=<file.cpp> -DSHADER_DIR=<dir> -DNAMES=<a,b,...> -P embed_shaders.cmake
# Writes a .cpp with each shader as a raw string literal, so binaries work from any directory.
string(REPLACE "," ";" NAMES "${NAMES}")
set(body "")
foreach(name IN LISTS NAMES)
  file(READ "${SHADER_DIR}/${name}" text)
  string(APPEND body "    {\"${name}\", R\"toptrace_glsl(${text})toptrace_glsl\"},\n")
endforeach()
set(content "// Generated from shaders/ by src/render/embed_shaders.cmake. Do not edit.
#include \"render/embedded_shaders.hpp\"

#include <array>
#include <utility>

namespace toptrace::render {

std::string_view embedded_shader(std::string_view name) {
  static constexpr std::pair<std::string_view, std::string_view> kShaders[] = {
${body}  };
  for (const auto& [key, text] : kShaders)
    if (key == name) return text;
  return {};
}

}  // namespace toptrace::render
")
# Only touch the output when it changes, so dependants do not rebuild for nothing.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
  if(old STREQUAL content)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}" "${content}")
