#pragma once
// `toptrace sweep`: the jobs of a sweep file, listed, run (a shard of them, e.g. one Slurm array
// task) or merged into summary.csv and index.html.
namespace CLI {
class App;
}

namespace toptrace::app {

void add_sweep_command(CLI::App& root);

}  // namespace toptrace::app
