#pragma once
// The commands that draw, encode or read pictures, in --help order. Each is defined once, in its
// <name>_command.cpp (subcommand, options, help), and that definition is compiled into the
// `toptrace` executable, so --help lists it and its flags are checked there. Its work
// (run_command of its flags, in run_<name>.cpp) lives in the drawing module toptrace-draw.so,
// which the executable loads only when one of these commands runs (draw_module.hpp): check,
// simulate and table1 start without loading GL, Cairo, PLplot or libav.
// A new drawing command: its <name>_command.hpp/.cpp and run_<name>.cpp, and one line here.
#include "app/figures_command.hpp"
#include "app/hash_command.hpp"
#include "app/merge_command.hpp"
#include "app/render_command.hpp"
#include "app/sweep_command.hpp"

namespace toptrace::app {

// Registers every drawing command on `root`. `run` is called with the parsed flags of the one
// chosen (of whichever type) and returns its exit code.
template <class Run>
void add_drawing_commands(CLI::App& root, const Run& run) {
  add_render_command(root, run);
  add_figures_command(root, run);
  add_sweep_command(root, run);
  add_merge_command(root, run);
  add_hash_command(root, run);
}

// The runner that does the work in this process: what toptrace-draw.so and the tests pass.
inline constexpr auto run_here = [](const auto& flags) { return run_command(flags); };

}  // namespace toptrace::app
