#include "app/draw_module.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <array>
#include <system_error>

#include "util/error.hpp"

#ifndef TOPTRACE_DRAW_MODULE_RELDIR
#define TOPTRACE_DRAW_MODULE_RELDIR "../lib/toptrace"
#endif

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;

// The libraries the module needs (directly, or through libOSMesa and libavcodec) that a machine
// may lack, by the start of their file name: what toptrace uses each for, and its Debian 12
// package (deps/debian-packages.txt has the -dev packages that pull them in).
struct KnownLibrary {
  std::string_view prefix;
  std::string_view purpose;
  std::string_view package;
};
constexpr std::array kKnownLibraries = {
    KnownLibrary{"libOSMesa.so", "the OSMesa OpenGL backend (--backend osmesa, the default)",
                 "libosmesa6"},
    KnownLibrary{"libLLVM-", "LLVM, with which the OSMesa backend compiles its shaders",
                 "libllvm15"},
    KnownLibrary{"libglapi.so", "Mesa's GL dispatch, for the OSMesa backend", "libglapi-mesa"},
    KnownLibrary{"libEGL.so", "the EGL OpenGL backend (--backend egl)", "libegl1"},
    KnownLibrary{"libcairo.so", "Cairo, which draws the labels and the 2D figures", "libcairo2"},
    KnownLibrary{"libplplot.so", "PLplot, which lays out the 2D figures", "libplplot17"},
    KnownLibrary{"libavformat.so", "libav (FFmpeg), which writes and reads MP4 files",
                 "libavformat59"},
    KnownLibrary{"libavcodec.so", "libav's codecs, for the H.264 video", "libavcodec59"},
    KnownLibrary{"libavutil.so", "libav's utilities, for the MP4 files", "libavutil57"},
    KnownLibrary{"libswscale.so", "libav's pixel conversion, for reading MP4 frames back",
                 "libswscale6"},
    KnownLibrary{"libx264.so", "x264, the H.264 encoder", "libx264-164"},
    KnownLibrary{"libdeflate.so", "libdeflate, which compresses the PNG files", "libdeflate0"},
    KnownLibrary{"libcrypto.so", "OpenSSL, for the SHA-256 of image hashes", "libssl3"},
    KnownLibrary{"libtinygltf.so", "tinygltf, which writes the glTF files (--gltf)",
                 "libtinygltf2d"},
};

// dlerror() reads "FILE: cannot open shared object file: ..." (or "FILE: file too short", ...):
// the file name is what comes before the first ": ", without its folder.
std::string_view failing_file(std::string_view text) {
  const std::size_t colon = text.find(": ");
  std::string_view file = text.substr(0, colon == std::string_view::npos ? 0 : colon);
  if (const std::size_t slash = file.rfind('/'); slash != std::string_view::npos)
    file.remove_prefix(slash + 1);
  return file;
}

}  // namespace

std::vector<fs::path> draw_module_paths(const fs::path& executable) {
  const fs::path dir = executable.parent_path();
  return {dir / kDrawModuleFile,
          (dir / TOPTRACE_DRAW_MODULE_RELDIR / kDrawModuleFile).lexically_normal()};
}

std::string missing_library_advice(std::string_view dlerror_text) {
  const std::string_view file = failing_file(dlerror_text);
  for (const KnownLibrary& lib : kKnownLibraries)
    if (file.starts_with(lib.prefix))
      return fmt::format("{} is {}; install the Debian package {} (apt-get install {})", file,
                         lib.purpose, lib.package, lib.package);
  return "";
}

void DrawModule::Close::operator()(void* handle) const {
  dlclose(handle);
}

DrawModule DrawModule::load(const fs::path& executable, std::string_view command) {
  const std::vector<fs::path> paths = draw_module_paths(executable);
  for (const fs::path& path : paths) {
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    // RTLD_LOCAL: the module's libraries (LLVM, libav, ...) stay out of the executable's scope.
    // RTLD_NODELETE: they stay mapped until the process ends, for what outlives a command (a
    // library's worker threads, exit handlers, the leak checker naming them at exit).
    std::unique_ptr<void, Close> handle(
        dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE));
    if (!handle) {
      const std::string reason = dlerror();
      std::string advice = missing_library_advice(reason);
      if (!advice.empty())
        advice = "\n" + advice;
      else if (failing_file(reason) == kDrawModuleFile)
        advice =
            "; rebuild it (cmake --build build --target toptrace_draw_module) or reinstall "
            "toptrace";
      else
        advice = "; scripts/install-deps.sh installs every library toptrace needs";
      throw RuntimeError(
          fmt::format("{}: cannot load the drawing module {} (OpenGL, Cairo, PLplot, libav): {}{}",
                      command, path.string(), reason, advice));
    }
    const auto entry = reinterpret_cast<DrawEntry>(dlsym(handle.get(), kDrawEntryName));
    if (!entry)
      throw RuntimeError(
          fmt::format("{}: the drawing module {} has no entry point {}: {}; it is "
                      "not this toptrace's, rebuild or reinstall toptrace",
                      command, path.string(), kDrawEntryName, dlerror()));
    return DrawModule(std::move(handle), entry, path);
  }
  throw RuntimeError(fmt::format(
      "{}: needs the drawing module {} (OpenGL, Cairo, PLplot, libav), which is neither beside "
      "this toptrace ({}) nor installed ({}); build it with `cmake --build build --target "
      "toptrace_draw_module`, or reinstall toptrace",
      command, kDrawModuleFile, paths.at(0).string(), paths.at(1).string()));
}

std::string DrawModule::versions() const {
  const auto versions = reinterpret_cast<DrawVersions>(dlsym(handle_.get(), kDrawVersionsName));
  if (!versions)
    throw RuntimeError(
        fmt::format("the drawing module {} has no entry point {}: it is not this "
                    "toptrace's, rebuild or reinstall toptrace",
                    path_.string(), kDrawVersionsName));
  std::string text(256, '\0');
  for (;;) {
    const std::size_t length = versions(text.data(), text.size() + 1);  // + 1: the NUL
    if (length <= text.size()) {
      text.resize(length);
      return text;
    }
    text.resize(length);
  }
}

int run_in_draw_module(std::string_view command, int argc, const char* const* argv) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw RuntimeError(fmt::format("{}: cannot find this toptrace: {}", command, ec.message()));
  return DrawModule::load(self, command).run(argc, argv);
}

}  // namespace toptrace::app
