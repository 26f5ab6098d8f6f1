#include "app/command_runner.hpp"

#include <CLI/CLI.hpp>
#include <utility>

namespace toptrace::app {

void run_on_parse(CLI::App& cmd, std::function<int()> run) {
  cmd.callback([run = std::move(run)] {
    if (const int code = run(); code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace toptrace::app
