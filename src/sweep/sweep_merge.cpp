#include "sweep/sweep_merge.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "media/image_compare.hpp"
#include "media/png.hpp"
#include "sweep/job_result.hpp"
#include "sweep/sweep_run.hpp"
#include "util/atomic_file.hpp"
#include "util/html.hpp"

namespace toptrace::sweep {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 180 / std::numbers::pi;

// A CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A TOML value as a user reads it: a string without its quotes, anything else as written.
std::string plain(const std::string& toml) {
  if (toml.size() >= 2 && toml.front() == '"' && toml.back() == '"')
    return toml.substr(1, toml.size() - 2);
  return toml;
}

std::string number(double x) {
  return std::isfinite(x) ? fmt::format("{:.10g}", x) : "";
}

std::vector<std::string> result_fields(const JobResult& r) {
  const physics::RunReport& p = r.report;
  const auto& m = p.first_maximum;
  return {r.folder,
          number(p.drift.energy_rel),
          number(p.drift.k_dot_m_abs),
          number(p.drift.K_norm_abs),
          number(p.drift.orthogonality),
          p.drift.omega3_invariant ? number(p.drift.omega3_abs) : "",  // no drift: Ω3 moves
          number(p.theta_min * kDeg),
          number(p.theta_max * kDeg),
          m ? number(m->theta * kDeg) : "",
          m ? number(m->t) : "",
          r.theta_axis};
}

// The job's first PNG, small, for the page; the path relative to `dir`, or "".
std::string thumbnail_of(const fs::path& dir, const JobResult& r) {
  for (const std::string& out : r.outputs) {
    if (fs::path(out).extension() != ".png") continue;
    const fs::path png = dir / r.folder / out;
    if (!fs::exists(png)) continue;
    const std::string thumb = "thumbs/" + r.folder + ".png";
    fs::create_directories(dir / "thumbs");
    media::write_png(dir / thumb, media::thumbnail(media::read_png(png), 240));
    return thumb;
  }
  return "";
}

}  // namespace

std::string summary_header(const scene::Sweep& sweep) {
  std::string h = "job";
  for (const std::string& key : sweep.keys) (h += ',') += csv_field(key);
  return h +
         ",folder,energy_rel_drift,k_dot_m_drift,K_norm_drift,orthogonality_drift,omega3_drift,"
         "theta_min_deg,theta_max_deg,first_theta_max_deg,first_theta_max_t_s,theta_axis";
}

MergeResult merge_sweep(const scene::Sweep& sweep, const fs::path& dir) {
  MergeResult m;
  std::string csv = summary_header(sweep) + "\n";
  std::string rows;
  for (const scene::SweepJob& job : sweep.jobs) {
    std::string cells = fmt::format("<td>{}</td>", job.index);
    for (const std::string& v : job.values)
      cells += fmt::format("<td>{}</td>", html_escape(plain(v)));
    if (!is_complete(sweep, dir, job)) {
      if (const auto error = read_failure(failure_file(dir, job))) {
        m.failed.emplace_back(job.index, *error);
        rows += fmt::format("<tr class=\"failed\">{}<td colspan=\"3\">failed: {}</td></tr>\n",
                            cells, html_escape(*error));
      } else {
        m.missing.push_back(job.index);
        rows += fmt::format("<tr class=\"missing\">{}<td colspan=\"3\">missing</td></tr>\n", cells);
      }
      continue;
    }
    const JobResult r = *read_result(result_file(dir, job));
    ++m.complete;
    std::string line = std::to_string(job.index);
    for (const std::string& v : job.values) (line += ',') += csv_field(plain(v));
    for (const std::string& f : result_fields(r)) (line += ',') += csv_field(f);
    (csv += line) += '\n';
    const std::string thumb = thumbnail_of(dir, r);
    const auto& max = r.report.first_maximum;
    rows += fmt::format(
        "<tr>{}<td>{}</td><td>|ΔE|/E ≤ {:.1e}<br>θ({}) {:.2f}° … {:.2f}°{}</td>"
        "<td><a href=\"{}\">{}</a></td></tr>\n",
        cells,
        thumb.empty() ? "(no picture)"
                      : fmt::format("<img src=\"{}\" alt=\"{}\">", thumb, r.folder),
        r.report.drift.energy_rel, html_escape(r.theta_axis), r.report.theta_min * kDeg,
        r.report.theta_max * kDeg,
        max ? fmt::format("<br>first θmax {:.3f}° at {:.4f} s", max->theta * kDeg, max->t) : "",
        html_escape(r.folder + "/result.json"), html_escape(r.folder));
  }
  write_file_atomically(dir / "summary.csv", [&](std::ostream& out) { out << csv; });
  std::string head = "<th>job</th>";
  for (const std::string& key : sweep.keys) head += fmt::format("<th>{}</th>", html_escape(key));
  const std::string page = fmt::format(
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Sweep {0}</title>"
      "<style>body{{font-family:sans-serif;margin:2em}} table{{border-collapse:collapse}} "
      "td,th{{border:1px solid #ccc;padding:.3em .6em}} tr.failed{{background:#fdd}} "
      "tr.missing{{background:#eee}}</style></head><body>\n<h1>Sweep {0}</h1>\n<p>{1} of {2} jobs "
      "complete; <a href=\"summary.csv\">summary.csv</a>.</p>\n<table><thead><tr>{3}<th>picture"
      "</th><th>numbers</th><th>result</th></tr></thead><tbody>\n{4}</tbody></table>\n</body></"
      "html>\n",
      html_escape(sweep.file.filename().string()), m.complete, sweep.jobs.size(), head, rows);
  write_file_atomically(dir / "index.html", [&](std::ostream& out) { out << page; });
  return m;
}

}  // namespace toptrace::sweep
