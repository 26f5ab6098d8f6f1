#include "util/relative_path.hpp"

#include <algorithm>
#include <filesystem>

namespace toptrace {

std::optional<std::string> relative_path_problem(std::string_view text, std::size_t reserve) {
  if (text.empty()) return "expected a file name relative to the folder (found an empty path)";
  if (text.size() > kMaxRelativePathBytes)
    return "expected a path of at most " + std::to_string(kMaxRelativePathBytes) +
           " bytes (found " + std::to_string(text.size()) + ")";
  if (std::any_of(text.begin(), text.end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
    return std::string("expected a path without control characters");
  const std::filesystem::path p(text);
  if (p.is_absolute() || p.has_root_path())
    return std::string("expected a path relative to the folder (no leading '/')");
  const std::size_t longest = kMaxNameBytes - std::min(reserve, kMaxNameBytes - 1);
  for (const std::filesystem::path& part : p) {
    const std::string name = part.string();
    if (name == "..") return std::string("expected a path inside the folder (no '..' component)");
    if (name.size() > longest)
      return "expected names of at most " + std::to_string(longest) + " bytes (found one of " +
             std::to_string(name.size()) + ")";
  }
  return std::nullopt;
}

}  // namespace toptrace
