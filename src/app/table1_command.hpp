#pragma once
// `toptrace table1`: the paper's Table 1, from the closed forms and from integration. Its work
// (table1_command.cpp) runs in the executable.
#include <string>

#include "app/command_spec.hpp"

namespace toptrace::app {

struct Table1Flags {
  std::string format = "md";
  std::string output;  // empty: stdout
};

struct Table1Command : Command<Table1Flags, RunsIn::Executable> {
  static CommandSpec<Flags> spec() {
    CommandSpec<Flags> c("table1",
                         "Recompute the paper's Table 1 from the closed forms and "
                         "by integration");
    c.add("--format", &Flags::format, "Output format").one_of({"md", "csv", "json"}).show_default();
    c.add("-o,--output", &Flags::output, "Write to FILE instead of standard output").file_path();
    c.footer =
        "Examples:\n"
        "  toptrace table1\n"
        "  toptrace table1 --format json -o output/table1.json\n"
        "Printed values that differ from the computed ones by more than the rounding of their\n"
        "digits are flagged: (!) in md, \"flagged\": true in json.";
    return c;
  }

  // Prints or writes (atomically, -o) the table. Returns the exit code.
  static int run(const Flags& flags);
};

}  // namespace toptrace::app
