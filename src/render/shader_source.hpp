#pragma once
// Where shader text comes from: an explicit folder, else shaders/ next to the executable (lets a
// developer edit GLSL without rebuilding), else the copy built into the binary.
#include <filesystem>
#include <string>
#include <string_view>

namespace toptrace::render {

// Throws RuntimeError when `name` is in none of those places.
std::string shader_source(std::string_view name, const std::filesystem::path& folder = {});

}  // namespace toptrace::render
