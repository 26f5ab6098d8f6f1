#include "app/data_dir.hpp"

#include <fmt/format.h>

#include <system_error>

#include "util/error.hpp"

#ifndef TOPTRACE_DATA_RELDIR
#define TOPTRACE_DATA_RELDIR "../share/toptrace"
#endif

namespace toptrace::app {

namespace fs = std::filesystem;

fs::path installed_data_dir(const fs::path& executable) {
  return (executable.parent_path() / TOPTRACE_DATA_RELDIR).lexically_normal();
}

fs::path default_figure_scenes(const fs::path& executable) {
  const fs::path installed = installed_data_dir(executable) / "scenes" / "paper";
  const fs::path here = fs::path("scenes") / "paper";
  std::error_code ec;
  if (fs::is_directory(installed, ec)) return installed;
  if (fs::is_directory(here, ec)) return here;
  throw InputError(fmt::format(
      "figures: no --scenes given, and the paper's scenes are neither installed with this "
      "toptrace ({}) nor in the current folder ({}): give --scenes DIR, or run from the "
      "repository root",
      installed.string(), (fs::current_path(ec) / here).string()));
}

}  // namespace toptrace::app
