#pragma once
// The golden tests' failure folder (<build>/golden-failures/): the entry files and rows of
// report_rows.hpp for every golden entry that failed, and an index.html of them, shared by the
// parallel ctest processes under a lock.
#include <filesystem>
#include <string>
#include <vector>

#include "regression/report_rows.hpp"

namespace toptrace::regression {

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

}  // namespace toptrace::regression
