#include "app/table1_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "figures/table1_text.hpp"
#include "physics/table1.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::app {
namespace {

struct Table1Options {
  std::string format = "md";
  std::string output;  // empty: stdout
};

void run(const Table1Options& o) {
  const auto rows = physics::compute_table1();
  const std::string text = o.format == "csv"    ? figures::table1_csv(rows)
                           : o.format == "json" ? figures::table1_json(rows)
                                                : figures::table1_markdown(rows);
  if (o.output.empty()) {
    std::cout << text;
    return;
  }
  write_file_atomically(
      o.output, [&](std::ostream& out) { out << text; }, "-o");
}

}  // namespace

void add_table1_command(CLI::App& root) {
  auto options = std::make_shared<Table1Options>();
  CLI::App* cmd = root.add_subcommand(
      "table1", "Recompute the paper's Table 1 from the closed forms and by integration");
  cmd->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"md", "csv", "json"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", options->output, "Write to FILE instead of standard output");
  cmd->footer(
      "Examples:\n"
      "  toptrace table1\n"
      "  toptrace table1 --format json -o output/table1.json\n"
      "Printed values that differ from the computed ones by more than the rounding of their\n"
      "digits are flagged: (!) in md, \"flagged\": true in json.");
  cmd->callback([options] { run(*options); });
}

}  // namespace toptrace::app
