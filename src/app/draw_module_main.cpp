// toptrace-draw.so's entry point (draw_module.hpp): the drawing commands, run in this process.
#include <CLI/CLI.hpp>
#include <type_traits>

#include "app/cli.hpp"
#include "app/draw_module.hpp"
#include "app/drawing_commands.hpp"
#include "app/exit_codes.hpp"
#include "media/mp4_writer.hpp"

extern "C" __attribute__((visibility("default"))) int toptrace_draw_main(int argc,
                                                                         const char* const* argv) {
  using namespace toptrace;
  // No exception may cross this C boundary: run_cli() turns each into an exit code, the catch
  // below anything thrown while the commands are set up.
  try {
    media::quiet_libav_log();
    CLI::App root;
    app::configure_root(root);
    app::add_drawing_commands(root, app::run_here);
    return app::run_cli(root, argc, argv);
  } catch (...) {
    return app::kExitFailure;
  }
}

// The signature dlsym() is cast to.
static_assert(std::is_same_v<decltype(&toptrace_draw_main), toptrace::app::DrawEntry>);
