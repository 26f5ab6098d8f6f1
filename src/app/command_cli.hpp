#pragma once
// The commands of app/commands.hpp made CLI11 subcommands, the same way in the `toptrace`
// executable (main.cpp) and in the drawing module (draw_module_main.cpp): each CommandSpec
// (app/command_spec.hpp) becomes a subcommand whose options fill in a Flags of its own, and
// choosing it runs the command's work on them. Included by those two files and the tests only:
// <CLI/CLI.hpp> is heavy.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "app/command_spec.hpp"
#include "app/exit_codes.hpp"

namespace toptrace::app {

// How the commands are run where they are registered: in the drawing module and the tests, each
// in this process (RunHere); in the `toptrace` executable, a command whose work is in the drawing
// module by a function that, given its name, runs the whole command line there and returns the
// exit code (run_in_draw_module), so that the executable never links that work.
struct RunHere {};

// The options of one command on the command line, and the flags they fill in.
template <class Flags>
struct BoundFlags {
  Flags flags;
  std::vector<std::pair<const CLI::Option*, bool Flags::*>> given;  // FlagSpec::record_given

  // The flags as parsed, with each record_given member set.
  Flags parsed() const {
    Flags out = flags;
    for (const auto& [option, member] : given) out.*member = option->count() > 0;
    return out;
  }
};

// Adds spec's subcommand to `root`, its options filling in bound->flags.
template <class Flags>
CLI::App* add_spec_subcommand(CLI::App& root, const CommandSpec<Flags>& spec,
                              BoundFlags<Flags>& bound) {
  CLI::App* cmd = root.add_subcommand(spec.name, spec.description);
  for (const FlagSpec<Flags>& f : spec.flags) {
    CLI::Option* option = std::visit(
        [&](auto field) -> CLI::Option* {
          auto& value = bound.flags.*field;
          if constexpr (std::is_same_v<std::decay_t<decltype(value)>, bool>)
            return cmd->add_flag(f.names, value, f.help);
          else
            return cmd->add_option(f.names, value, f.help);
        },
        f.field);
    if (f.is_required) option->required();
    if (!f.path_kind.empty())  // before ExistingFile, so that "" is said as such
      option->check(CLI::Validator(
          [kind = f.path_kind](const std::string& value) {
            return value.empty() ? "found \"\", expected " + kind : std::string();
          },
          "", "non-empty path"));
    if (f.must_be_existing_file) option->check(CLI::ExistingFile);
    if (!f.choices.empty()) option->check(CLI::IsMember(f.choices));
    if (f.int_range) option->check(CLI::Range(f.int_range->first, f.int_range->second));
    if (f.shows_default) option->capture_default_str();
    if (!f.value_name.empty()) option->type_name(f.value_name);
    if (f.given) bound.given.emplace_back(option, f.given);
  }
  if (!spec.footer.empty()) cmd->footer(spec.footer);
  return cmd;
}

// Registers the command Cmd on `root`. Choosing it runs Cmd::run on its flags, or forward(its name)
// when `forward` is not RunHere and the command runs in the drawing module. A non-zero exit code
// leaves the parse as CLI::RuntimeError, which run_cli() returns.
template <class Cmd, class Forward = RunHere>
void add_command(CLI::App& root, const Forward& forward = {}) {
  using Flags = typename Cmd::Flags;
  constexpr bool forwarded =
      !std::is_same_v<Forward, RunHere> && Cmd::kRunsIn == RunsIn::DrawModule;
  static_assert(std::is_same_v<Forward, RunHere> ||
                std::is_invocable_r_v<int, const Forward&, std::string_view>);
  auto bound = std::make_shared<BoundFlags<Flags>>();
  CLI::App* cmd = add_spec_subcommand(root, Cmd::spec(), *bound);
  cmd->callback([bound, forward, name = cmd->get_name()] {
    int code = kExitSuccess;
    if constexpr (forwarded)
      code = forward(name);
    else
      code = Cmd::run(bound->parsed());
    if (code != kExitSuccess) throw CLI::RuntimeError(code);
  });
}

// Registers every command of the list on `root`, in its order, run as add_command says.
template <class... Cmd, class Forward = RunHere>
void add_commands(CLI::App& root, CommandList<Cmd...>, const Forward& forward = {}) {
  (add_command<Cmd>(root, forward), ...);
}

}  // namespace toptrace::app
