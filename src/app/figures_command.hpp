#pragma once
// `toptrace figures`: the paper's figure set, from scenes/paper/ into one folder with index.html.
namespace CLI {
class App;
}

namespace toptrace::app {

void add_figures_command(CLI::App& root);

}  // namespace toptrace::app
