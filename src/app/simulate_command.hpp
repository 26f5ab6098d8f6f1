#pragma once
// `toptrace simulate SCENE`: integrates (hb8, hb9) and writes samples at t = 0, dt, 2dt, ...
namespace CLI {
class App;
}

namespace toptrace::app {

void add_simulate_command(CLI::App& root);

}  // namespace toptrace::app
