#include "app/table1_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "physics/table1.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::app {
namespace {

using physics::Table1Entry;
using physics::Table1Row;

struct Table1Options {
  std::string format = "md";
  std::string output;  // empty: stdout
};

std::string printed_text(const Table1Entry& e) {
  return fmt::format("{:.{}f}{}", e.printed, e.printed_decimals, e.flagged ? " (!)" : "");
}

std::string markdown(const std::vector<Table1Row>& rows) {
  std::string out =
      "Table 1: awakened cone top of (an17), mu = 0.1 kg, h = 0.12 m, r = 0.06 m, a = 9.8 m/s^2,\n"
      "theta_dot0 = 0.2 rad/s, psi_dot0 = n rev/s. Closed forms (an9, an10, an16, an19) against\n"
      "integration of (hb8, hb9) to the first maximum of the angle between R3 and k.\n\n"
      "| n | theta_max closed (deg) | integrated | printed | phi_dot0 closed (rev/s) | integrated "
      "| "
      "printed | phi_dot(theta_max) closed (rev/s) | integrated | printed | t(theta_max) closed "
      "(s) | "
      "integrated |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Table1Row& r : rows) {
    out += fmt::format(
        "| {} | {:.8f} | {:.8f} | {} | {:.8f} | {:.8f} | {} | {:.8f} | {:.8f} | {} | {:.8f} | "
        "{:.8f} |\n",
        r.n, r.theta_max_deg.closed_form, r.theta_max_deg.integrated, printed_text(r.theta_max_deg),
        r.phi_dot0_rev_s.closed_form, r.phi_dot0_rev_s.integrated, printed_text(r.phi_dot0_rev_s),
        r.phi_dot_at_theta_max_rev_s.closed_form, r.phi_dot_at_theta_max_rev_s.integrated,
        printed_text(r.phi_dot_at_theta_max_rev_s), r.t_max_closed_form, r.t_max_integrated);
  }
  out +=
      "\n(!) the printed value differs from the computed one by more than the rounding of the "
      "digits printed.\n";
  return out;
}

std::string csv(const std::vector<Table1Row>& rows) {
  std::string out = "n";
  for (const char* q : {"theta_max_deg", "phi_dot0_rev_s", "phi_dot_at_theta_max_rev_s"})
    for (const char* f : {"closed_form", "integrated", "printed", "flagged"})
      out += fmt::format(",{}_{}", q, f);
  out += ",t_max_s_closed_form,t_max_s_integrated\n";
  for (const Table1Row& r : rows) {
    out += fmt::format("{}", r.n);
    for (const Table1Entry* e :
         {&r.theta_max_deg, &r.phi_dot0_rev_s, &r.phi_dot_at_theta_max_rev_s})
      out += fmt::format(",{:.17g},{:.17g},{:.17g},{}", e->closed_form, e->integrated, e->printed,
                         e->flagged ? "true" : "false");
    out += fmt::format(",{:.17g},{:.17g}\n", r.t_max_closed_form, r.t_max_integrated);
  }
  return out;
}

nlohmann::ordered_json json_entry(const Table1Entry& e) {
  return {{"closed_form", e.closed_form},
          {"integrated", e.integrated},
          {"printed", e.printed},
          {"flagged", e.flagged}};
}

// Non-finite numbers become null (JSON has no NaN).
std::string json(const std::vector<Table1Row>& rows) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const Table1Row& r : rows)
    all.push_back(
        {{"n", r.n},
         {"theta_max_deg", json_entry(r.theta_max_deg)},
         {"phi_dot0_rev_s", json_entry(r.phi_dot0_rev_s)},
         {"phi_dot_at_theta_max_rev_s", json_entry(r.phi_dot_at_theta_max_rev_s)},
         {"t_max_s", {{"closed_form", r.t_max_closed_form}, {"integrated", r.t_max_integrated}}}});
  return nlohmann::ordered_json{{"rows", all}}.dump(2) + "\n";
}

void run(const Table1Options& o) {
  const auto rows = physics::compute_table1();
  const std::string text = o.format == "csv"    ? csv(rows)
                           : o.format == "json" ? json(rows)
                                                : markdown(rows);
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
