#pragma once
// The folder of `toptrace hash --check --report OUT`: the entry files of report_rows.hpp and
// the page of folder_check_page.hpp, written only where a report of toptrace wrote before.
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "regression/report_rows.hpp"
#include "util/file_record.hpp"

namespace toptrace::regression {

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

}  // namespace toptrace::regression
