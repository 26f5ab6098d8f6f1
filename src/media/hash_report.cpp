#include "media/hash_report.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "media/image_compare.hpp"
#include "media/image_hash.hpp"
#include "media/png.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/html.hpp"

namespace toptrace::media {
namespace {

constexpr const char* kRowSuffix = ".row.html";
constexpr const char* kEntrySuffixes[] = {".result.png", ".baseline.png", ".result-thumb.png",
                                          ".diff.png", ".row.html"};

void write_text(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string image_cell(const std::filesystem::path& folder, const std::string& file,
                       const std::string& caption) {
  if (!std::filesystem::exists(folder / file)) return "<td>(none)</td>";
  return fmt::format("<td><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a><br>{1}</td>",
                     html_escape(file), html_escape(caption));
}

// The entry stem of an entry file's name, or "" when it is not one.
std::string stem_of(const std::string& name) {
  for (const char* suffix : kEntrySuffixes)
    if (name.size() > std::strlen(suffix) && name.ends_with(suffix))
      return name.substr(0, name.size() - std::strlen(suffix));
  return {};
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

std::string report_stem(const std::string& id) {
  std::string out;
  const auto cut = [&] {
    if (out.size() <= kMaxReportStem) return out;
    std::size_t keep = kMaxReportStem - 17;  // room for "~" and 16 hex digits
    for (std::size_t i = keep - 2; i < keep; ++i)
      if (out[i] == '~') keep = i;  // never inside a "~XX"
    return out.substr(0, keep) + "~" + sha256_hex(id).substr(0, 16);
  };
  for (const char c : id) {
    const auto u = static_cast<unsigned char>(c);
    if ((u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9') || c == '.' ||
        c == '_' || c == '-') {
      out += c;
    } else {
      out += fmt::format("~{:02X}", u);
    }
  }
  return cut();
}

namespace {

// The entry files `images` makes, by name, each with its image (computed here, written by the
// caller).
std::vector<std::pair<std::string, Image>> entry_images(const std::string& id,
                                                        const ReportImages& images) {
  const std::string stem = report_stem(id);
  std::vector<std::pair<std::string, Image>> out;
  if (images.result) out.emplace_back(stem + ".result.png", *images.result);
  const Image* baseline = images.baseline_thumbnail ? &*images.baseline_thumbnail : nullptr;
  if (baseline) out.emplace_back(stem + ".baseline.png", *baseline);
  std::optional<Image> small = images.result_thumbnail;
  if (!small && images.result)
    small = thumbnail(*images.result, baseline ? std::max(baseline->width, baseline->height)
                                               : GoldenTolerance{}.thumbnail_side);
  if (!small) return out;
  out.emplace_back(stem + ".result-thumb.png", *small);
  if (baseline && small->width == baseline->width && small->height == baseline->height)
    out.emplace_back(stem + ".diff.png", compare(*baseline, *small, images.diff_threshold).diff);
  return out;
}

}  // namespace

void write_report_images(const std::filesystem::path& folder, const std::string& id,
                         const ReportImages& images) {
  for (const auto& [name, image] : entry_images(id, images)) write_png(folder / name, image);
}

void remove_report_files(const std::filesystem::path& folder, const std::string& id) {
  std::error_code ec;
  const std::string stem = report_stem(id);
  for (const char* suffix : kEntrySuffixes) std::filesystem::remove(folder / (stem + suffix), ec);
}

void remove_all_report_files(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return;
  std::vector<std::filesystem::path> ours;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (!stem_of(e.path().filename().string()).empty()) ours.push_back(e.path());
  for (const auto& p : ours) std::filesystem::remove(p, ec);
}

std::string row_html(const std::filesystem::path& folder, const ReportRow& row) {
  const std::string stem = report_stem(row.id);
  return fmt::format(
      "<tr class=\"{}\"><th>{}{}</th><td>{}{}</td>{}{}{}{}<td "
      "class=\"msg\">{}</td></tr>\n",
      html_escape(row.status), html_escape(row.id),
      row.source == row.id ? "" : "<br><small>" + html_escape(row.source) + "</small>",
      html_escape(row.status),
      row.check.empty() ? "" : "<br><small>" + html_escape(row.check) + " check</small>",
      image_cell(folder, stem + ".baseline.png", "baseline (thumbnail)"),
      image_cell(folder, stem + ".result-thumb.png", "result (thumbnail)"),
      image_cell(folder, stem + ".diff.png", "diff (red: over the threshold)"),
      image_cell(folder, stem + ".result.png", "result (full size)"), html_escape(row.message));
}

std::string table_html(const std::string& rows_html) {
  return "<table><tr><th>entry</th><th>status</th><th>baseline</th><th>result</th><th>diff</th>"
         "<th>result, full size</th><th>numbers</th></tr>\n" +
         rows_html + "</table>\n";
}

std::string page_html(const std::string& title, const std::string& heading,
                      const std::string& intro_html, const std::string& body_html) {
  return "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + html_escape(title) +
         "</title>\n"
         "<style>body{font-family:sans-serif} td,th{border:1px solid #ccc;padding:4px;"
         "vertical-align:top;text-align:center} td.msg{text-align:left;max-width:28em}"
         " img{width:320px;image-rendering:pixelated} tr.match th{font-weight:normal}"
         "</style></head><body>\n<h1>" +
         html_escape(heading) + "</h1>\n" + intro_html + "\n" + body_html + "</body></html>\n";
}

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
  write_text(folder_ / (report_stem(row.id) + kRowSuffix), row_html(folder_, row));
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
    const std::string stem = stem_of(e.path().filename().string());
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
    if (name.size() > std::strlen(kRowSuffix) && name.ends_with(kRowSuffix))
      rows.push_back(e.path());
  }
  std::sort(rows.begin(), rows.end());
  std::string body;
  for (const auto& row : rows) body += read_text(row);
  write_text(folder_ / "index.html",
             page_html(heading_, fmt::format("{}: {}", heading_, rows.size()), intro_html_,
                       table_html(body)));
}

}  // namespace toptrace::media

namespace toptrace::media {

ReportFolder::ReportFolder(std::filesystem::path folder)
    : folder_(std::move(folder)), record_(folder_, folder_) {
  // Files with a report's names that no report recorded are the user's: refused, not replaced.
  std::vector<std::string> foreign;
  std::error_code ec;
  if (std::filesystem::is_directory(folder_, ec))
    for (const auto& e : std::filesystem::directory_iterator(folder_, ec)) {
      const std::string name = e.path().filename().string();
      if ((name == "index.html" || !stem_of(name).empty()) && !record_.holds(name))
        foreign.push_back(name);
    }
  std::sort(foreign.begin(), foreign.end());
  if (!foreign.empty()) {
    std::string names;
    for (std::size_t i = 0; i < foreign.size() && i < 5; ++i) names += (i ? ", " : "") + foreign[i];
    if (foreign.size() > 5) names += fmt::format(" and {} more", foreign.size() - 5);
    throw InputError("--report: " + folder_.string() + " holds files with a report's names that " +
                     "no report of toptrace wrote (" + names +
                     "); give an empty or new folder, or the folder of an earlier report");
  }
  // The previous report goes first, its page before its pictures: no page links a stale file.
  record_.remove("index.html");
  const std::set<std::string> old = record_.names();
  for (const std::string& name : old) record_.remove(name);
  record_.save();
}

ReportFolder::~ReportFolder() {
  if (finished_) return;
  try {  // not whole: what this run wrote goes again
    for (const std::string& name : written_) record_.remove(name);
    record_.save();
  } catch (...) {
    // The record then lists files that are gone: harmless, a later report removes nothing more.
  }
}

void ReportFolder::record(const std::vector<std::string>& names) {
  bool fresh = false;
  for (const std::string& name : names)
    if (!record_.holds(name)) {
      record_.add(name);
      fresh = true;
    }
  if (fresh) record_.save();
}

void ReportFolder::expect(const std::vector<std::string>& ids) {
  std::vector<std::string> names;
  for (const std::string& id : ids)
    for (const char* suffix : kEntrySuffixes) names.push_back(report_stem(id) + suffix);
  const std::lock_guard lock(mutex_);
  record(names);
}

void ReportFolder::write_images(const std::string& id, const ReportImages& images) {
  const auto files = entry_images(id, images);
  {
    std::vector<std::string> names;
    for (const auto& [name, image] : files) names.push_back(name);
    const std::lock_guard lock(mutex_);
    record(names);
  }
  for (const auto& [name, image] : files) {
    write_png(folder_ / name, image, folder_);
    const std::lock_guard lock(mutex_);
    written_.push_back(name);
  }
}

void ReportFolder::finish(const std::string& index_html) {
  {
    const std::lock_guard lock(mutex_);
    record({"index.html"});
  }
  write_file_atomically(folder_ / "index.html", folder_,
                        [&](std::ostream& out) { out << index_html; });
  finished_ = true;
}

}  // namespace toptrace::media
