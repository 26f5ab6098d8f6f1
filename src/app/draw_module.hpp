#pragma once
// The drawing module, toptrace-draw.so: render, figures, sweep, merge and hash do their work there
// (GL, Cairo, PLplot, libav, OpenSSL), and the `toptrace` executable loads it with dlopen() only
// when one of them runs, so that the other commands start in a few milliseconds
// (docs/performance.md).
//
// Its two entry points have C linkage, so that dlsym() finds them by name:
//   int toptrace_draw_main(int argc, const char* const* argv);
// parses argv as `toptrace` does, from the same list of commands (app/commands.hpp; the
// executable has already checked it), runs the command, prints its errors as
// "toptrace: error: ..." and returns the exit code (app/exit_codes.hpp);
//   size_t toptrace_draw_versions(char* buffer, size_t size);
// writes the versions of the libraries it runs with (library_versions.hpp) into buffer, at most
// size - 1 characters and a NUL, as snprintf does, and returns the whole text's length (call
// again with a larger buffer when that is >= size). No exception leaves either.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace toptrace::app {

inline constexpr const char* kDrawModuleFile = "toptrace-draw.so";
inline constexpr const char* kDrawEntryName = "toptrace_draw_main";
inline constexpr const char* kDrawVersionsName = "toptrace_draw_versions";
using DrawEntry = int (*)(int argc, const char* const* argv);
using DrawVersions = std::size_t (*)(char* buffer, std::size_t size);

// Where the module is looked for, in order: beside the executable (the build folder), then where
// the install rule puts it relative to the installed executable (TOPTRACE_DRAW_MODULE_RELDIR, e.g.
// ../lib/toptrace).
std::vector<std::filesystem::path> draw_module_paths(const std::filesystem::path& executable);

// What a dlopen() failure means for the user: the library that dlerror() names, what toptrace
// needs it for and the Debian package that has it. Empty when it names none that we know.
std::string missing_library_advice(std::string_view dlerror_text);

// The loaded module; dlclose() when it goes (the code stays mapped: RTLD_NODELETE).
class DrawModule {
 public:
  // Loads the first of draw_module_paths(executable) that exists. Throws RuntimeError naming the
  // command that needs it, the module and the paths looked at, or, when the module is there but
  // does not load, dlerror()'s reason and the package to install.
  static DrawModule load(const std::filesystem::path& executable, std::string_view command);

  int run(int argc, const char* const* argv) const { return entry_(argc, argv); }

  // The module's library_versions(). Throws RuntimeError when it has no toptrace_draw_versions
  // (a module of an older toptrace).
  std::string versions() const;

  const std::filesystem::path& path() const { return path_; }

 private:
  struct Close {
    void operator()(void* handle) const;
  };
  DrawModule(std::unique_ptr<void, Close> handle, DrawEntry entry, std::filesystem::path path)
      : handle_(std::move(handle)), entry_(entry), path_(std::move(path)) {}

  std::unique_ptr<void, Close> handle_;
  DrawEntry entry_;
  std::filesystem::path path_;
};

// What the `toptrace` executable does for a command that runs in the module: loads the module
// beside /proc/self/exe (or installed) and runs the whole command line there, in this process.
// Returns its exit code.
int run_in_draw_module(std::string_view command, int argc, const char* const* argv);

}  // namespace toptrace::app
