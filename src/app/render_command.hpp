#pragma once
// `toptrace render`: stills and animations of a scene, from its [[output]] list or the flags.
namespace CLI {
class App;
}

namespace toptrace::app {

void add_render_command(CLI::App& root);

}  // namespace toptrace::app
