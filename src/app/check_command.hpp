#pragma once
// `toptrace check SCENE...`: validates scene files (and figures.toml), runs nothing. Its work
// (check_command.cpp) runs in the executable.
#include <string>
#include <vector>

#include "app/command_spec.hpp"

namespace toptrace::app {

struct CheckFlags {
  std::vector<std::string> scenes;
};

struct CheckCommand : Command<CheckFlags, RunsIn::Executable> {
  static CommandSpec<Flags> spec() {
    CommandSpec<Flags> c("check", "Validate scene files (nothing is simulated)");
    c.add("scenes", &Flags::scenes, "Scene files (TOML, see docs/scenes.md)")
        .required()
        .file_path();
    c.footer =
        "Prints 'ok: FILE' for each good file and 'FILE:LINE:COLUMN: key: found ..., expected "
        "...'\nfor each bad one; exits 2 when any file is refused.\n"
        "Examples:\n"
        "  toptrace check scenes/sleeping.toml\n"
        "  toptrace check scenes/*.toml\n"
        "  toptrace check scenes/textbook/*.toml   (figure scenes and figures.toml: everything\n"
        "                                          `toptrace figures` checks of each file)\n";
    return c;
  }

  // Reports every file (ok, or its error) and throws InputError at the end when any file was
  // refused, so the exit code is 2.
  static int run(const Flags& flags);
};

}  // namespace toptrace::app
