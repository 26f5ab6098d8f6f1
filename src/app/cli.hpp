#pragma once
// The root of the `toptrace` command line and the mapping from exceptions to exit codes.
namespace CLI {
class App;
}

namespace toptrace::app {

// Description, --version, the footer with examples; a subcommand is required.
void configure_root(CLI::App& root);

// Parses argv and runs the chosen subcommand. Returns the exit code: 0 success (also --help,
// --version), 2 InputError or a command-line parse error, 1 any other exception. Messages go
// to stderr as "toptrace: error: ...".
int run_cli(CLI::App& root, int argc, const char* const* argv);

}  // namespace toptrace::app
