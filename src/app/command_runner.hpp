#pragma once
// How a drawing command's definition meets its work. The definition (the subcommand, its options
// and help, in the `toptrace` executable) hands the parsed flags to a Runner; the executable's
// runner passes the command line on to the drawing module (draw_module.hpp), the module's and the
// tests' runner does the work in this process (drawing_commands.hpp).
// No CLI11 here: <CLI/CLI.hpp> costs ~14 s of CPU in every file that includes it (its validators
// are objects with constructors, compiled again in each), and the run_<name>.cpp files of the
// drawing module include this header for their flags only.
#include <functional>
#include <memory>
#include <utility>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace toptrace::app {

// Does the command's work; returns its exit code (app/exit_codes.hpp).
template <class Flags>
using Runner = std::function<int(const Flags&)>;

// The callback of `cmd`: runs `run`; a non-zero exit code leaves the parse as CLI::RuntimeError
// (command_runner.cpp).
void run_on_parse(CLI::App& cmd, std::function<int()> run);

// The callback of `cmd`: runs `run` on the parsed flags; a non-zero exit code leaves the parse
// as CLI::RuntimeError, which run_cli() returns as the exit code.
template <class Flags>
void run_on_parse(CLI::App& cmd, std::shared_ptr<const Flags> flags, Runner<Flags> run) {
  run_on_parse(cmd, [flags = std::move(flags), run = std::move(run)] { return run(*flags); });
}

}  // namespace toptrace::app
