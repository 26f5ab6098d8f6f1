#pragma once
// `toptrace check SCENE...`: validates scene files, runs nothing.
namespace CLI {
class App;
}

namespace toptrace::app {

// Registers `check`. It reports every file (ok, or its error) and throws InputError at the end
// when any file was refused, so the exit code is 2.
void add_check_command(CLI::App& root);

}  // namespace toptrace::app
