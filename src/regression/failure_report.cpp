#include "regression/failure_report.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <set>

#include "util/atomic_file.hpp"
#include "util/input_file.hpp"

namespace toptrace::regression {
namespace {

void write_failure_file(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

std::string read_failure_row(const std::filesystem::path& path) {
  return read_input_file(path, std::size_t{1} << 20, "failure report row");
}

// One process at a time may change a failure folder (flock on <folder>/.lock).
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& folder)
      : fd_(::open((folder / ".lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

}  // namespace

FailureReport::FailureReport(std::filesystem::path folder, std::string heading,
                             std::string intro_html)
    : folder_(std::move(folder)),
      heading_(std::move(heading)),
      intro_html_(std::move(intro_html)) {}

std::filesystem::path FailureReport::add(const ReportRow& row, const ReportImages& images) const {
  std::filesystem::create_directories(folder_);
  const FolderLock lock(folder_);
  remove_report_files(folder_, row.id);
  write_report_images(folder_, row.id, images);
  write_failure_file(folder_ / (report_stem(row.id) + kReportRowSuffix), row_html(folder_, row));
  rebuild_index();
  return folder_ / "index.html";
}

void FailureReport::clear(const std::string& id) const {
  if (!std::filesystem::is_directory(folder_)) return;
  const FolderLock lock(folder_);
  remove_report_files(folder_, id);
  rebuild_index();
}

void FailureReport::keep_only(const std::vector<std::string>& ids) const {
  if (!std::filesystem::is_directory(folder_)) return;
  const FolderLock lock(folder_);
  std::set<std::string> keep;
  for (const std::string& id : ids) keep.insert(report_stem(id));
  std::vector<std::filesystem::path> stale;
  for (const auto& e : std::filesystem::directory_iterator(folder_)) {
    const std::string stem = report_entry_stem(e.path().filename().string());
    if (!stem.empty() && !keep.count(stem)) stale.push_back(e.path());
  }
  std::error_code ec;
  for (const auto& p : stale) std::filesystem::remove(p, ec);
  if (!stale.empty()) rebuild_index();
}

void FailureReport::rebuild_index() const {
  std::vector<std::filesystem::path> rows;
  for (const auto& e : std::filesystem::directory_iterator(folder_)) {
    const std::string name = e.path().filename().string();
    if (name.size() > std::strlen(kReportRowSuffix) && name.ends_with(kReportRowSuffix))
      rows.push_back(e.path());
  }
  std::sort(rows.begin(), rows.end());
  std::string body;
  for (const auto& row : rows) body += read_failure_row(row);
  write_failure_file(folder_ / "index.html",
                     page_html(heading_, fmt::format("{}: {}", heading_, rows.size()), intro_html_,
                               table_html(body)));
}

}  // namespace toptrace::regression
