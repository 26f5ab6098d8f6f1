#pragma once
// How a drawing command's definition meets its work. The definition (the subcommand, its options
// and help, in the `toptrace` executable) hands the parsed flags to a Runner; the executable's
// runner passes the command line on to the drawing module (draw_module.hpp), the module's and the
// tests' runner does the work in this process (drawing_commands.hpp).
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>

namespace toptrace::app {

// Does the command's work; returns its exit code (app/exit_codes.hpp).
template <class Flags>
using Runner = std::function<int(const Flags&)>;

// The callback of `cmd`: runs `run` on the parsed flags; a non-zero exit code leaves the parse
// as CLI::RuntimeError, which run_cli() returns as the exit code.
template <class Flags>
void run_on_parse(CLI::App& cmd, std::shared_ptr<const Flags> flags, Runner<Flags> run) {
  cmd.callback([flags = std::move(flags), run = std::move(run)] {
    if (const int code = run(*flags); code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace toptrace::app
