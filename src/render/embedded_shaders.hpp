#pragma once
// Shader sources compiled into the binary (generated from shaders/ at build time).
#include <string_view>

namespace toptrace::render {

// The text of shaders/<name>, or empty when there is no such shader.
std::string_view embedded_shader(std::string_view name);

}  // namespace toptrace::render
