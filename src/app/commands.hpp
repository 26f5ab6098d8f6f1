#pragma once
// Every command of `toptrace`, in --help order: the one list that the executable (main.cpp) and
// the drawing module (draw_module_main.cpp) both make their subcommands from (command_cli.hpp),
// so that --help, the man page and the bash completion (made from --help), argument checking and
// the module all know the same commands. A command is its <name>_command.hpp (flags, help, where
// it runs) and <name>_command.cpp (its work), and one entry here: docs/adding-a-command.md.
#include "app/check_command.hpp"
#include "app/figures_command.hpp"
#include "app/hash_command.hpp"
#include "app/merge_command.hpp"
#include "app/render_command.hpp"
#include "app/simulate_command.hpp"
#include "app/sweep_command.hpp"
#include "app/table1_command.hpp"

namespace toptrace::app {

using Commands = CommandList<CheckCommand, SimulateCommand, Table1Command, RenderCommand,
                             FiguresCommand, SweepCommand, MergeCommand, HashCommand>;

}  // namespace toptrace::app
