#pragma once
// What `toptrace --version` prints, what a bug report needs: this toptrace's version and the git
// commit it was built from, then the drawing module's libraries as they run here (Mesa,
// libavcodec, x264, PLplot; library_versions.hpp), which only the module links: --version loads
// it, as the drawing commands do, and takes tens of milliseconds more than the light commands.
#include <filesystem>
#include <string>

namespace toptrace::app {

// "toptrace 0.1.0\ncommit 9e3df4a1b2c3\n"; the commit line says "(with local changes)" when
// tracked files differed from it, "unknown (...)" when the build had no git checkout.
std::string build_version_text();

// build_version_text(), then "drawing module PATH" and its library_versions() — or, when the
// module cannot be loaded, why (the libraries' versions then stay unknown).
std::string version_text(const std::filesystem::path& executable);

}  // namespace toptrace::app
