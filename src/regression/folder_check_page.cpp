#include "regression/folder_check_page.hpp"

#include <fmt/format.h>

#include "regression/report_rows.hpp"
#include "util/html.hpp"

namespace toptrace::regression {
namespace {

std::string check_of(const CheckedEntry& e) {
  return e.check ? check_kind_name(e.check->best.kind) : "";
}

std::string rule_text(const CheckOptions& o) {
  const GoldenTolerance& t = o.tolerance;
  const std::string perceptual = fmt::format(
      "pHash and dHash distance at most {}, and at most {:.2f} % of the {}-pixel thumbnail's "
      "pixels more than {} levels off",
      t.max_hamming, 100 * t.max_fraction_over, t.thumbnail_side, t.thumbnail_threshold);
  if (o.mode == CheckMode::Perceptual)
    return "Perceptual check of every entry: " + perceptual + ".";
  return "Exact check (equal pixel SHA-256, and " + perceptual +
         ") where a baseline was recorded in this environment, perceptual check elsewhere. This "
         "environment: " +
         describe(o.environment) + ".";
}

}  // namespace

void write_check_report(ReportFolder& folder, const std::filesystem::path& library_file,
                        const HashLibrary& library, const std::vector<std::filesystem::path>& dirs,
                        const FolderCheck& check, const CheckOptions& options) {
  std::string folders;
  for (const auto& d : dirs) folders += (folders.empty() ? "" : ", ") + d.string();
  std::string intro = "<p>Library <code>" + html_escape(library_file.string()) +
                      "</code> against <code>" + html_escape(folders) + "</code>: " +
                      fmt::format(
                          "{} entries, {} match, {} differ, {} missing, {} new, {} "
                          "unreadable.",
                          check.entries.size(), check.count(EntryStatus::Match),
                          check.count(EntryStatus::Differs), check.count(EntryStatus::Missing),
                          check.count(EntryStatus::New), check.count(EntryStatus::Unreadable)) +
                      "</p>\n<p>" + html_escape(rule_text(options)) + "</p>\n<p>Recorded in: ";
  for (std::size_t i = 0; i < library.environments.size(); ++i)
    intro += (i ? "; " : "") + html_escape(describe(library.environments[i]));
  intro +=
      ".</p>\n<p>If a change is intended, accept it with <code>toptrace hash --record --append "
      "LIB DIR...</code> (another baseline) or <code>toptrace hash --record LIB DIR...</code> "
      "(record afresh).</p>\n";

  std::string problems, matches;
  for (const CheckedEntry& e : check.entries) {
    const ReportRow row{e.id, e.file, status_name(e.status), check_of(e), e.message};
    if (e.status == EntryStatus::Match) {
      matches += fmt::format(
          "<tr class=\"match\"><th>{}</th><td>{} check</td><td class=\"msg\">{}</td></tr>\n",
          html_escape(e.id), html_escape(row.check), html_escape(e.message));
    } else {
      problems += row_html(folder.folder(), row);
    }
  }
  std::string body = "<h2>Not matching: " +
                     std::to_string(check.entries.size() - check.count(EntryStatus::Match)) +
                     "</h2>\n" + (problems.empty() ? "<p>None.</p>\n" : table_html(problems));
  body += "<h2>Matching: " + std::to_string(check.count(EntryStatus::Match)) + "</h2>\n";
  if (!matches.empty())
    body +=
        "<table><tr><th>entry</th><th>check</th><th>numbers</th></tr>\n" + matches + "</table>\n";
  const std::string heading =
      check.exit_code() == 0
          ? "toptrace hash --check: every entry matches"
          : "toptrace hash --check: " +
                std::to_string(check.entries.size() - check.count(EntryStatus::Match)) + " of " +
                std::to_string(check.entries.size()) + " entries do not match";
  folder.finish(page_html("toptrace hash --check", heading, intro, body));
}

}  // namespace toptrace::regression
