#include "sweep/sweep_merge.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "media/png.hpp"
#include "media/thumbnail.hpp"
#include "sweep/job_result.hpp"
#include "sweep/sweep_run.hpp"
#include "util/angles.hpp"
#include "util/atomic_file.hpp"
#include "util/confined_dir.hpp"
#include "util/html.hpp"
#include "util/html_page.hpp"
#include "util/interrupt.hpp"

namespace toptrace::sweep {
namespace {

namespace fs = std::filesystem;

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
          number(p.theta_min * kDegPerRad),
          number(p.theta_max * kDegPerRad),
          m ? number(m->theta * kDegPerRad) : "",
          m ? number(m->t) : "",
          r.theta_axis};
}

// The job's first PNG, small, for the page; the path relative to `dir`, or "". The PNG is read
// inside the job's folder (named by the sweep, not by the result), without following a link,
// and the thumbnail written confined to `dir` likewise.
std::string thumbnail_of(const fs::path& dir, const scene::SweepJob& job, const JobResult& r) {
  for (const std::string& out : r.outputs) {
    if (fs::path(out).extension() != ".png") continue;
    const fs::path relative = fs::path(job.folder) / out;
    if (!confined_file_exists(dir, relative)) continue;
    const std::string bytes =
        read_confined_file(dir, relative, dir / relative, std::size_t{1} << 30);
    const Image png =
        media::decode_png({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()},
                          (dir / relative).string());
    const std::string thumb = "thumbs/" + job.folder + ".png";
    media::write_png(dir / thumb, media::thumbnail(png, 240), dir);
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
    throw_if_interrupted("summary.csv and index.html were not written");
    std::string cells = fmt::format("<td>{}</td>", job.index);
    for (const std::string& v : job.values)
      cells += fmt::format("<td>{}</td>", html_escape(plain(v)));
    const JobState state = job_state(sweep, dir, job);
    const auto row = [&](const char* kind, const std::string& text) {
      rows += fmt::format("<tr class=\"{}\">{}<td colspan=\"3\">{}</td></tr>\n", kind, cells,
                          html_escape(text));
    };
    if (state.kind == JobState::Kind::Unreadable || state.kind == JobState::Kind::Stale) {
      m.unreadable.emplace_back(job.index, state.why);
      row("unreadable", "unreadable: " + state.why);
      continue;
    }
    if (state.kind == JobState::Kind::Absent) {
      if (const auto error = read_failure(dir, job)) {
        m.failed.emplace_back(job.index, *error);
        row("failed", "failed: " + *error);
      } else {
        m.missing.push_back(job.index);
        row("missing", "missing");
      }
      continue;
    }
    const JobResult& r = *state.result;
    ++m.complete;
    std::string line = std::to_string(job.index);
    for (const std::string& v : job.values) (line += ',') += csv_field(plain(v));
    for (const std::string& f : result_fields(r)) (line += ',') += csv_field(f);
    (csv += line) += '\n';
    const std::string thumb = thumbnail_of(dir, job, r);
    const auto& max = r.report.first_maximum;
    rows += fmt::format(
        "<tr>{}<td>{}</td><td>|ΔE|/E ≤ {:.1e}<br>θ({}) {:.2f}° … {:.2f}°{}</td>"
        "<td><a href=\"{}\">{}</a></td></tr>\n",
        cells,
        thumb.empty() ? "(no picture)"
                      : fmt::format("<img src=\"{}\" alt=\"{}\">", html_escape(thumb),
                                    html_escape(job.folder)),
        r.report.drift.energy_rel, html_escape(r.theta_axis), r.report.theta_min * kDegPerRad,
        r.report.theta_max * kDegPerRad,
        max ? fmt::format("<br>first θmax {:.3f}° at {:.4f} s", max->theta * kDegPerRad, max->t)
            : "",
        html_escape(job.folder + "/result.json"), html_escape(job.folder));
  }
  throw_if_interrupted("summary.csv and index.html were not written");
  write_file_atomically(dir / "summary.csv", dir, [&](std::ostream& out) { out << csv; });
  std::string head = "<th>job</th>";
  for (const std::string& key : sweep.keys) head += fmt::format("<th>{}</th>", html_escape(key));
  const std::string name = sweep.file.filename().string();
  const std::string page = html_page(
      {"Sweep " + name, "Sweep " + name,
       "body{font-family:sans-serif;margin:2em} table{border-collapse:collapse} "
       "td,th{border:1px solid #ccc;padding:.3em .6em} tr.failed{background:#fdd} "
       "tr.unreadable{background:#fdd} tr.missing{background:#eee}",
       fmt::format("<p>{} of {} jobs complete; <a href=\"summary.csv\">summary.csv</a>.</p>\n"
                   "<table><thead><tr>{}<th>picture</th><th>numbers</th><th>result</th></tr>"
                   "</thead><tbody>\n{}</tbody></table>\n",
                   m.complete, sweep.jobs.size(), head, rows)});
  write_file_atomically(dir / "index.html", dir, [&](std::ostream& out) { out << page; });
  return m;
}

}  // namespace toptrace::sweep
