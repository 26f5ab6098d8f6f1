#include "failure_report.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "media/png.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/html.hpp"

namespace toptrace::golden {
namespace {

constexpr const char* kRowSuffix = ".row.html";
constexpr const char* kEntryFiles[] = {".result.png", ".baseline.png", ".result-thumb.png",
                                       ".diff.png", ".row.html"};

// Whole files only: written beside the target and renamed.
void write_text(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

std::string image_cell(const std::filesystem::path& folder, const std::string& file,
                       const std::string& caption) {
  if (!std::filesystem::exists(folder / file)) return "<td>(none)</td>";
  return fmt::format("<td><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a><br>{1}</td>",
                     html_escape(file), html_escape(caption));
}

// ctest runs entries in parallel processes: one at a time may change the folder, so that every
// rebuilt index.html lists every row written before it.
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

FailureReport::FailureReport(std::filesystem::path folder) : folder_(std::move(folder)) {}

std::filesystem::path FailureReport::add(const Failure& f) const {
  std::filesystem::create_directories(folder_);
  const FolderLock lock(folder_);
  remove_files(f.id);
  const std::string base = f.id;
  if (f.result) media::write_png(folder_ / (base + ".result.png"), *f.result);
  if (f.baseline_thumbnail)
    media::write_png(folder_ / (base + ".baseline.png"), *f.baseline_thumbnail);
  if (f.result && f.baseline_thumbnail) {
    const Image small = media::thumbnail(
        *f.result, std::max(f.baseline_thumbnail->width, f.baseline_thumbnail->height));
    media::write_png(folder_ / (base + ".result-thumb.png"), small);
    if (small.width == f.baseline_thumbnail->width && small.height == f.baseline_thumbnail->height)
      media::write_png(folder_ / (base + ".diff.png"),
                       media::compare(*f.baseline_thumbnail, small, f.diff_threshold).diff);
  }
  const std::string row = fmt::format(
      "<tr><th>{}<br><small>{}</small></th>{}{}{}{}<td class=\"msg\">{}</td></tr>\n",
      html_escape(f.id), html_escape(f.scene),
      image_cell(folder_, base + ".baseline.png", "baseline (thumbnail)"),
      image_cell(folder_, base + ".result-thumb.png", "result (thumbnail)"),
      image_cell(folder_, base + ".diff.png",
                 "diff (red: > " + std::to_string(f.diff_threshold) + " levels)"),
      image_cell(folder_, base + ".result.png", "result (full size)"), html_escape(f.message));
  write_text(folder_ / (base + kRowSuffix), row);
  rebuild_index();
  return folder_ / "index.html";
}

void FailureReport::remove_files(const std::string& id) const {
  std::error_code ec;
  for (const char* suffix : kEntryFiles) std::filesystem::remove(folder_ / (id + suffix), ec);
}

void FailureReport::clear(const std::string& id) const {
  if (!std::filesystem::is_directory(folder_)) return;
  const FolderLock lock(folder_);
  remove_files(id);
  rebuild_index();
}

void FailureReport::keep_only(const std::vector<std::string>& ids) const {
  if (!std::filesystem::is_directory(folder_)) return;
  const FolderLock lock(folder_);
  const std::set<std::string> keep(ids.begin(), ids.end());
  std::vector<std::filesystem::path> stale;
  for (const auto& e : std::filesystem::directory_iterator(folder_)) {
    const std::string name = e.path().filename().string();
    for (const char* suffix : kEntryFiles)
      if (name.ends_with(suffix) && !keep.count(name.substr(0, name.size() - std::strlen(suffix))))
        stale.push_back(e.path());
  }
  std::error_code ec;
  for (const auto& p : stale) std::filesystem::remove(p, ec);
  if (!stale.empty()) rebuild_index();
}

void FailureReport::rebuild_index() const {
  std::vector<std::filesystem::path> rows;
  for (const auto& e : std::filesystem::directory_iterator(folder_)) {
    const std::string name = e.path().filename().string();
    if (name.size() > std::string(kRowSuffix).size() && name.ends_with(kRowSuffix))
      rows.push_back(e.path());
  }
  std::sort(rows.begin(), rows.end());
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>toptrace golden "
      "failures</title>\n"
      "<style>body{font-family:sans-serif} td,th{border:1px solid #ccc;padding:4px;"
      "vertical-align:top;text-align:center} td.msg{text-align:left;max-width:28em}"
      " img{width:320px;image-rendering:pixelated}</style></head><body>\n";
  html += fmt::format("<h1>Golden image failures: {}</h1>\n", rows.size());
  html +=
      "<p>Baseline thumbnails come from tests/golden/thumbs/. If a change is intended, run "
      "<code>scripts/update-golden.sh</code> and commit tests/golden/.</p>\n"
      "<table><tr><th>entry</th><th>baseline</th><th>result</th><th>diff</th><th>result, full "
      "size</th><th>numbers</th></tr>\n";
  for (const auto& row : rows) {
    std::ifstream in(row, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    html += s.str();
  }
  html += "</table></body></html>\n";
  write_text(folder_ / "index.html", html);
}

}  // namespace toptrace::golden
