#pragma once
// HTML pages that show pictures which do not match their baselines: per entry the baseline
// thumbnail, the result's thumbnail, their diff (grey, red where over the threshold) and the
// result at full size, side by side with the numbers, every link relative so the folder reads
// on its own (a CI artifact). Entry files are <stem>.baseline.png, .result-thumb.png,
// .diff.png, .result.png (and .row.html for FailureReport), <stem> = report_stem(id).
// `toptrace hash --check --report` (check_report.hpp) and the golden tests' failure folder
// (FailureReport) are made of these rows.
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "util/file_record.hpp"
#include "util/html.hpp"  // html_escape, for the pages built on these rows
#include "util/image.hpp"

namespace toptrace::media {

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

// Removes one entry's files, or every entry file (any name with an entry-file suffix): for the
// golden tests' failure folder (FailureReport), which the test suite owns.
void remove_report_files(const std::filesystem::path& folder, const std::string& id);
void remove_all_report_files(const std::filesystem::path& folder);

// The folder of `hash --check --report`, as toptrace owns it: its record (util/file_record.hpp)
// lists every file a report wrote there, and only those are ever removed or replaced. Opening it
// refuses (InputError, before any work) a folder holding an index.html or entry files that the
// record does not list (the user's), and removes the previous report's files, index.html first.
// Each file is recorded before it is written; a report that is not finished (an error, an
// interrupt) removes the files it wrote, so the folder holds a whole report or none.
class ReportFolder {
 public:
  explicit ReportFolder(std::filesystem::path folder);
  ~ReportFolder();
  ReportFolder(const ReportFolder&) = delete;
  ReportFolder& operator=(const ReportFolder&) = delete;

  const std::filesystem::path& folder() const { return folder_; }
  // Records the entry files of these ids at once (one save of the record for all).
  void expect(const std::vector<std::string>& ids);
  // write_report_images() into the folder, confined to it. Safe from several threads.
  void write_images(const std::string& id, const ReportImages& images);
  // Writes index.html, last, and keeps the report.
  void finish(const std::string& index_html);

 private:
  void record(const std::vector<std::string>& names);  // with mutex_ held

  std::filesystem::path folder_;
  FileRecord record_;
  std::vector<std::string> written_;  // by this run
  std::mutex mutex_;
  bool finished_ = false;
};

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
// A whole page: `intro_html` (already HTML) under an <h1> of `heading`, then `body_html`.
std::string page_html(const std::string& title, const std::string& heading,
                      const std::string& intro_html, const std::string& body_html);

// A failure folder shared by several processes (ctest runs each golden entry in its own): every
// entry owns its files and its row, and index.html is rebuilt from the rows on disk under a lock
// each time, so it lists every failure written before it.
class FailureReport {
 public:
  // `heading`: e.g. "Golden image failures" (the page says "<heading>: <count>").
  FailureReport(std::filesystem::path folder, std::string heading, std::string intro_html);
  // Writes the entry's files and row and rebuilds index.html; returns the index path.
  std::filesystem::path add(const ReportRow& row, const ReportImages& images) const;
  // Removes the entry's files (it passes now) and rebuilds index.html.
  void clear(const std::string& id) const;
  // Removes the files of entries not in `ids` (left by a test that no longer exists).
  void keep_only(const std::vector<std::string>& ids) const;
  const std::filesystem::path& folder() const { return folder_; }

 private:
  void rebuild_index() const;  // with the folder locked
  std::filesystem::path folder_;
  std::string heading_;
  std::string intro_html_;
};

}  // namespace toptrace::media
