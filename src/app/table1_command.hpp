#pragma once
// `toptrace table1`: the paper's Table 1, from the closed forms and from integration.
namespace CLI {
class App;
}

namespace toptrace::app {

// Registers the `table1` subcommand on `root`.
void add_table1_command(CLI::App& root);

}  // namespace toptrace::app
