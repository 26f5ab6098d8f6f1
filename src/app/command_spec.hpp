#pragma once
// A command of `toptrace` as data: its name, its one-line description, its arguments, options and
// flags with their help, and the footer of its --help. A command is one struct in
// <name>_command.hpp,
//   struct NameCommand : Command<NameFlags, RunsIn::...> {  // what its options fill in, where
//                                                           // its work runs
//     static CommandSpec<Flags> spec();                 // its options and help, inline
//     static int run(const Flags& flags);               // its work, in <name>_command.cpp
//   };
// and one entry of app/commands.hpp, the list the executable and the drawing module both make
// their CLI11 subcommands from (app/command_cli.hpp). How to add one: docs/adding-a-command.md.
// No CLI11 here: <CLI/CLI.hpp> costs ~14 s of CPU in every file that includes it (its validators
// are objects with constructors, compiled again in each), and each command's .cpp includes its
// header for the flags only.
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace toptrace::app {

// Where a command's work runs: in the `toptrace` executable, which links nothing that draws and
// starts in milliseconds, or in the drawing module toptrace-draw.so (GL, Cairo, PLplot, libav,
// OpenSSL), which the executable loads only for such a command (app/draw_module.hpp). The
// command's .cpp is a source of toptrace_app_core or of toptrace_app (src/app/CMakeLists.txt)
// accordingly; the other way round does not link.
enum class RunsIn { Executable, DrawModule };

// What every command struct derives from: Flags, what its options fill in (a plain struct, each
// member initialised to its default), and kRunsIn, where its work runs.
template <class FlagsType, RunsIn where>
struct Command {
  using Flags = FlagsType;
  static constexpr RunsIn kRunsIn = where;
};

// The member of Flags an argument, option or flag fills in; its type gives CLI11's (TEXT, FLOAT,
// INT, ...). A bool is a flag (no value); a name without a dash is a positional argument.
template <class Flags>
using FlagField =
    std::variant<std::string Flags::*, std::vector<std::string> Flags::*, bool Flags::*,
                 int Flags::*, double Flags::*, std::optional<int> Flags::*,
                 std::optional<double> Flags::*, std::optional<std::string> Flags::*>;

// One argument, option or flag, in the words of CLI11 (its help shows each setting the same way).
template <class Flags>
struct FlagSpec {
  std::string names;  // "scenes" (an argument), "-o,--output-dir", "--png", "-q,--quiet"
  FlagField<Flags> field;
  std::string help;
  bool is_required = false;
  bool must_be_existing_file = false;
  // What a path's value is ("a file path", "a folder path"; empty: not a path): an empty value
  // is refused by name, `--png: found "", expected a file path`, never taken for "not given".
  std::string path_kind;
  std::vector<std::string> choices;              // the value is one of these: {a,b}
  std::optional<std::pair<int, int>> int_range;  // an int in [first, second]
  bool shows_default = false;                    // [default] from the field's initial value
  std::string value_name;                        // instead of TEXT, FLOAT, ...: LIB, OUT
  bool Flags::*given = nullptr;                  // set when it is on the command line

  FlagSpec& required() {
    is_required = true;
    return *this;
  }
  FlagSpec& existing_file() {
    must_be_existing_file = true;
    return file_path();
  }
  FlagSpec& file_path() {
    path_kind = "a file path";
    return *this;
  }
  FlagSpec& folder_path() {
    path_kind = "a folder path";
    return *this;
  }
  FlagSpec& file_or_folder_path() {
    path_kind = "a file or folder path";
    return *this;
  }
  FlagSpec& one_of(std::vector<std::string> values) {
    choices = std::move(values);
    return *this;
  }
  FlagSpec& range(int min, int max) {
    int_range = std::pair{min, max};
    return *this;
  }
  FlagSpec& show_default() {
    shows_default = true;
    return *this;
  }
  FlagSpec& type_name(std::string name) {
    value_name = std::move(name);
    return *this;
  }
  FlagSpec& record_given(bool Flags::*member) {
    given = member;
    return *this;
  }
};

// A command's subcommand: `toptrace NAME ...`, its description (the first line of its --help and
// its line in `toptrace --help`), its arguments, options and flags in --help order, and the text
// after them (examples, exit codes).
template <class Flags>
struct CommandSpec {
  CommandSpec(std::string command_name, std::string command_description)
      : name(std::move(command_name)), description(std::move(command_description)) {}

  std::string name;
  std::string description;
  std::vector<FlagSpec<Flags>> flags;
  std::string footer;

  // Adds an argument, option or flag; returns it for its settings (valid until the next add).
  FlagSpec<Flags>& add(std::string names, FlagField<Flags> field, std::string help) {
    FlagSpec<Flags>& flag = flags.emplace_back();
    flag.names = std::move(names);
    flag.field = field;
    flag.help = std::move(help);
    return flag;
  }
};

// The commands, in --help order (app/commands.hpp has the one such list).
template <class... Cmd>
struct CommandList {};

// Their names, in that order.
template <class... Cmd>
std::vector<std::string> command_names(CommandList<Cmd...>) {
  return {Cmd::spec().name...};
}

}  // namespace toptrace::app
