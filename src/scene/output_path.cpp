#include "scene/output_path.hpp"

#include <string>

#include "util/error.hpp"
#include "util/relative_path.hpp"

namespace toptrace::scene {

std::filesystem::path resolve_output_path(const std::filesystem::path& output_dir,
                                          std::string_view relative, std::string_view where) {
  const std::string head = std::string(where) + ": ";
  const std::string found = "found \"" + std::string(relative) + "\", ";
  require_input(!relative.empty(), head +
                                       "found an empty path, expected a file name relative to "
                                       "the output folder");
  const std::filesystem::path p(relative);
  require_input(!p.is_absolute() && !p.has_root_path(),
                head + found + "expected a path relative to the output folder (no leading '/')");
  for (const std::filesystem::path& part : p)
    require_input(part != "..",
                  head + found + "expected a path inside the output folder (no '..' component)");
  // The rest of the one rule every path inside a folder keeps (util/relative_path.hpp): names
  // a file system takes, no control characters; refused here, not half-way through a render.
  if (const auto problem = relative_path_problem(relative))
    throw InputError(head + found + *problem);
  return output_dir / p;
}

}  // namespace toptrace::scene
