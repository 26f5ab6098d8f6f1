#include "figures/table1_text.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "util/html.hpp"

namespace toptrace::figures {
namespace {

using physics::Table1Entry;
using physics::Table1Row;

std::string printed_text(const Table1Entry& e) {
  return fmt::format("{:.{}f}{}", e.printed, e.printed_decimals, e.flagged ? " (!)" : "");
}

}  // namespace

std::string table1_markdown(const std::vector<Table1Row>& rows) {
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

std::string table1_csv(const std::vector<Table1Row>& rows) {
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

namespace {

nlohmann::ordered_json json_entry(const Table1Entry& e) {
  return {{"closed_form", e.closed_form},
          {"integrated", e.integrated},
          {"printed", e.printed},
          {"flagged", e.flagged}};
}

}  // namespace

// Non-finite numbers become null (JSON has no NaN).
std::string table1_json(const std::vector<Table1Row>& rows) {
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

namespace {

// One printed value: its cell, highlighted with the reason when it is flagged.
std::string printed_cell(const Table1Entry& e) {
  const std::string value = fmt::format("{:.{}f}", e.printed, e.printed_decimals);
  if (!e.flagged) return "<td>" + value + "</td>";
  return fmt::format("<td class=\"flagged\" title=\"{}\">{} <span class=\"flag\">(!)</span></td>",
                     html_escape(fmt::format(
                         "printed {} differs from the computed {:.6g} by more than half a unit "
                         "of its last printed digit",
                         value, e.closed_form)),
                     value);
}

}  // namespace

std::string table1_html(const std::vector<Table1Row>& rows) {
  std::string out =
      "<table class=\"table1\">\n<thead><tr><th rowspan=\"2\">ψ̇<sub>0</sub> = n rev/s</th>"
      "<th colspan=\"3\">θ<sub>max</sub> (deg)</th><th colspan=\"3\">φ̇<sub>0</sub> (rev/s)</th>"
      "<th colspan=\"3\">φ̇(θ<sub>max</sub>) (rev/s)</th><th colspan=\"2\">t(θ<sub>max</sub>) (s)"
      "</th></tr>\n<tr>";
  for (int i = 0; i < 3; ++i) out += "<th>closed form</th><th>integrated</th><th>paper</th>";
  out += "<th>(an16)</th><th>integrated</th></tr></thead>\n<tbody>\n";
  for (const Table1Row& r : rows) {
    out += fmt::format("<tr><td>{}</td>", r.n);
    for (const Table1Entry* e :
         {&r.theta_max_deg, &r.phi_dot0_rev_s, &r.phi_dot_at_theta_max_rev_s})
      out += fmt::format("<td>{:.6f}</td><td>{:.6f}</td>", e->closed_form, e->integrated) +
             printed_cell(*e);
    out += fmt::format("<td>{:.6f}</td><td>{:.6f}</td></tr>\n", r.t_max_closed_form,
                       r.t_max_integrated);
  }
  return out + "</tbody>\n</table>\n";
}

}  // namespace toptrace::figures
