#pragma once
// The rows of the HTML pages that show pictures which do not match their baselines: per entry
// the baseline thumbnail, the result's thumbnail, their diff (grey, red where over the
// threshold) and the result at full size, side by side with the numbers, every link relative so
// the folder reads on its own (a CI artifact). Entry files are <stem>.baseline.png,
// .result-thumb.png, .diff.png, .result.png (and .row.html for FailureReport), <stem> =
// report_stem(id). Two pages are made of these rows: `toptrace hash --check --report`'s
// (folder_check_page.hpp, in a ReportFolder, report_folder.hpp) and the golden tests' failure
// folder (failure_report.hpp).
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "util/html.hpp"  // html_escape, for the pages built on these rows
#include "util/image.hpp"

namespace toptrace::regression {

// `id` as a file name and URL part: letters, digits, '.', '_' and '-' kept, any other byte
// written "~XX" (hex), so "plots/a.png" -> "plots~2Fa.png", "v.mp4#frame3" -> "v.mp4~23frame3".
// A stem longer than kMaxReportStem is cut there and ends in "~" and 16 hex digits of the id's
// SHA-256, so every entry file name fits a file system's 255 bytes.
inline constexpr std::size_t kMaxReportStem = 200;
std::string report_stem(const std::string& id);

// What to show of one entry; each image is optional.
struct ReportImages {
  std::optional<Image> result;              // full size
  std::optional<Image> result_thumbnail;    // made from `result` when missing
  std::optional<Image> baseline_thumbnail;  // from the library
  int diff_threshold = 8;                   // levels, for the diff image
};

// Writes the entry's picture files into `folder` (each whole: written beside and renamed).
// Safe to call from several threads for different ids.
void write_report_images(const std::filesystem::path& folder, const std::string& id,
                         const ReportImages& images);

// The entry files `images` makes for `id`, by name, each with its image (computed, not written).
std::vector<std::pair<std::string, Image>> report_entry_images(const std::string& id,
                                                               const ReportImages& images);
// Every name an entry file of `id` may have, and the stem of an entry file's name ("" when the
// name is not one).
std::vector<std::string> report_entry_names(const std::string& id);
std::string report_entry_stem(const std::string& file_name);
// The suffix of an entry's row (FailureReport keeps one per entry).
inline constexpr const char* kReportRowSuffix = ".row.html";

// Removes one entry's files, or every entry file (any name with an entry-file suffix): for the
// golden tests' failure folder (FailureReport), which the test suite owns.
void remove_report_files(const std::filesystem::path& folder, const std::string& id);
void remove_all_report_files(const std::filesystem::path& folder);

struct ReportRow {
  std::string id;
  std::string source;   // the file (or scene) the picture comes from, shown under the id
  std::string status;   // "differs", "missing", "new", "unreadable", "failed", "match"
  std::string check;    // "exact", "perceptual", or "" where nothing was compared
  std::string message;  // why, with the numbers
};

// One <tr> with the entry's images that exist in `folder`.
std::string row_html(const std::filesystem::path& folder, const ReportRow& row);
// The table of such rows, headed.
std::string table_html(const std::string& rows_html);
// A whole page in the reports' style (util/html_page.hpp): `intro_html` (already HTML) under
// an <h1> of `heading`, then `body_html`.
std::string page_html(const std::string& title, const std::string& heading,
                      const std::string& intro_html, const std::string& body_html);

}  // namespace toptrace::regression
