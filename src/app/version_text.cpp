#include "app/version_text.hpp"

#include <exception>

#include "app/draw_module.hpp"
#include "toptrace/build_commit.hpp"
#include "toptrace/version.hpp"

namespace toptrace::app {

std::string build_version_text() {
  std::string commit = kBuildCommit;
  if (commit == "unknown")
    commit += " (not built from a git checkout; cmake -DTOPTRACE_GIT_COMMIT=... names it)";
  else if (kBuildModified)
    commit += " (with local changes)";
  return std::string("toptrace ") + kVersion + "\ncommit " + commit + "\n";
}

std::string version_text(const std::filesystem::path& executable) {
  std::string text = build_version_text();
  try {
    const DrawModule module = DrawModule::load(executable, "--version");
    text += "drawing module " + module.path().string() + "\n" + module.versions();
  } catch (const std::exception& e) {
    text += std::string("libraries: unknown: ") + e.what() + "\n";
  }
  return text;
}

}  // namespace toptrace::app
