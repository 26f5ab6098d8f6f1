#include "regression/report_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "media/png.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::regression {

ReportFolder::ReportFolder(std::filesystem::path folder)
    : folder_(std::move(folder)), record_(folder_, folder_) {
  // Files with a report's names that no report recorded are the user's: refused, not replaced.
  std::vector<std::string> foreign;
  std::error_code ec;
  if (std::filesystem::is_directory(folder_, ec))
    for (const auto& e : std::filesystem::directory_iterator(folder_, ec)) {
      const std::string name = e.path().filename().string();
      if ((name == "index.html" || !report_entry_stem(name).empty()) && !record_.holds(name))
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
    for (std::string& name : report_entry_names(id)) names.push_back(std::move(name));
  const std::lock_guard lock(mutex_);
  record(names);
}

void ReportFolder::write_images(const std::string& id, const ReportImages& images) {
  const auto files = report_entry_images(id, images);
  {
    std::vector<std::string> names;
    for (const auto& [name, image] : files) names.push_back(name);
    const std::lock_guard lock(mutex_);
    record(names);
  }
  for (const auto& [name, image] : files) {
    media::write_png(folder_ / name, image, folder_);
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

}  // namespace toptrace::regression
