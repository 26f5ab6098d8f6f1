// toptrace-draw.so's entry points (draw_module.hpp): the commands of app/commands.hpp, run in this
// process, and the versions of the libraries they run with.
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstring>
#include <exception>
#include <string>
#include <type_traits>

#include "app/cli.hpp"
#include "app/command_cli.hpp"
#include "app/commands.hpp"
#include "app/draw_module.hpp"
#include "app/exit_codes.hpp"
#include "app/library_versions.hpp"
#include "media/mp4_writer.hpp"

extern "C" __attribute__((visibility("default"))) int toptrace_draw_main(int argc,
                                                                         const char* const* argv) {
  using namespace toptrace;
  // No exception may cross this C boundary: run_cli() turns each into an exit code, the catch
  // below anything thrown while the commands are set up.
  // Blocks of 4 MiB and more (frames, x264's planes) straight from mmap, with that threshold
  // fixed: glibc otherwise raises it after each free of a large block, freed frame and encoder
  // buffers then stay in the heap, and the 1080p60 peak was ~320 MB instead of 288 MB at the same
  // speed (1 MiB: 263 MB but 15 % slower; docs/performance.md).
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 4 << 20);
#endif
  try {
    media::quiet_libav_log();
    CLI::App root;
    app::configure_root(root);
    app::add_commands(root, app::Commands{});
    return app::run_cli(root, argc, argv);
  } catch (...) {
    return app::kExitFailure;
  }
}

extern "C" __attribute__((visibility("default"))) std::size_t toptrace_draw_versions(
    char* buffer, std::size_t size) {
  std::string text;
  try {
    text = toptrace::app::library_versions();
  } catch (const std::exception& e) {
    text = std::string("libraries: unknown: ") + e.what() + "\n";
  } catch (...) {
    text = "libraries: unknown\n";
  }
  if (size > 0) {
    const std::size_t n = std::min(text.size(), size - 1);
    std::memcpy(buffer, text.data(), n);
    buffer[n] = '\0';
  }
  return text.size();
}

// The signatures dlsym() is cast to.
static_assert(std::is_same_v<decltype(&toptrace_draw_main), toptrace::app::DrawEntry>);
static_assert(std::is_same_v<decltype(&toptrace_draw_versions), toptrace::app::DrawVersions>);
