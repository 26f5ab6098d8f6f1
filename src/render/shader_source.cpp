#include "render/shader_source.hpp"

#include <system_error>

#include "render/embedded_shaders.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"

namespace toptrace::render {

namespace {

bool read_text(const std::filesystem::path& path, std::string& out) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return false;
  out = read_input_file(path, std::size_t{1} << 20, "shader");
  return true;
}

std::filesystem::path executable_folder() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

std::string shader_source(std::string_view name, const std::filesystem::path& folder) {
  std::string text;
  if (!folder.empty()) {
    if (read_text(folder / name, text)) return text;
    throw RuntimeError("shader " + std::string(name) + ": not found in " + folder.string());
  }
  if (const auto beside = executable_folder(); !beside.empty()) {
    if (read_text(beside / "shaders" / name, text)) return text;
  }
  const std::string_view built_in = embedded_shader(name);
  if (built_in.empty()) throw RuntimeError("shader " + std::string(name) + ": not built in");
  return std::string(built_in);
}

}  // namespace toptrace::render
