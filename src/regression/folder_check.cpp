#include "regression/folder_check.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "regression/folder_check_page.hpp"
#include "regression/picture_files.hpp"
#include "regression/report_folder.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"
#include "util/parallel.hpp"
#include "util/same_file.hpp"

namespace toptrace::regression {
namespace {

std::string joined_folders(const std::vector<std::filesystem::path>& dirs) {
  std::string out;
  for (const auto& d : dirs) out += (out.empty() ? "" : ", ") + d.string();
  return out;
}

std::vector<Image> baseline_thumbnails(const std::filesystem::path& library_file,
                                       const LibraryEntry& entry) {
  std::vector<Image> thumbs;
  for (const Baseline& b : entry.baselines) thumbs.push_back(read_thumbnail(library_file, b));
  return thumbs;
}

}  // namespace

const char* status_name(EntryStatus status) {
  switch (status) {
    case EntryStatus::Match:
      return "match";
    case EntryStatus::Differs:
      return "differs";
    case EntryStatus::Missing:
      return "missing";
    case EntryStatus::New:
      return "new";
    case EntryStatus::Unreadable:
      return "unreadable";
  }
  return "?";
}

std::size_t FolderCheck::count(EntryStatus status) const {
  return static_cast<std::size_t>(std::count_if(
      entries.begin(), entries.end(), [&](const CheckedEntry& e) { return e.status == status; }));
}

int FolderCheck::exit_code() const {
  if (count(EntryStatus::Unreadable) > 0) return 2;
  return count(EntryStatus::Match) == entries.size() ? 0 : 1;
}

FolderCheck check_folders(const std::filesystem::path& library_file, const HashLibrary& library,
                          const std::vector<std::filesystem::path>& dirs,
                          const CheckOptions& options) {
  std::vector<std::filesystem::path> skip = {thumbs_folder(library_file)};
  if (!options.report.empty()) skip.push_back(options.report);
  const std::vector<PictureFile> files = find_picture_files(dirs, skip);
  std::optional<ReportFolder> report;
  if (!options.report.empty()) {
    // The report is an output: never written among the pictures checked or the thumbnails.
    for (const auto& dir : dirs)
      if (same_file(options.report, dir))
        throw InputError("--report: " + options.report.string() + " is a folder being checked (" +
                         dir.string() + "): give the report a folder of its own");
    if (same_or_inside(options.report, thumbs_folder(library_file)))
      throw InputError("--report: " + options.report.string() +
                       " is the library's thumbnail "
                       "folder (or inside it): give the report a folder of its own");
    report.emplace(options.report);
    std::vector<std::string> ids;
    for (const PictureFile& f : files)
      if (!f.video) ids.push_back(f.relative);
    for (const auto& [id, entry] : library.entries) ids.push_back(id);
    report->expect(ids);
  }
  const int threshold = options.tolerance.thumbnail_threshold;

  std::vector<std::vector<CheckedEntry>> slots(files.size());
  const std::string kept =
      report ? "no report was written to " + options.report.string() : "nothing was written";
  parallel_for(files.size(), options.threads, [&](std::size_t i) {
    throw_if_interrupted(kept);
    const PictureFile& file = files[i];
    std::vector<Picture> pictures;
    try {
      pictures = read_pictures(file);
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      slots[i].push_back({file.relative, file.relative, EntryStatus::Unreadable, {}, {}, e.what()});
      return;
    }
    for (Picture& p : pictures) {
      const PictureDigest d = digest(p.image, options.tolerance.thumbnail_side);
      CheckedEntry out{p.id, p.file, EntryStatus::New, {}, d.hashes.sha256, {}};
      const auto it = library.entries.find(p.id);
      if (it == library.entries.end()) {
        out.message = "not in the library";
        if (report) report->write_images(p.id, {std::move(p.image), d.thumbnail, {}, threshold});
        slots[i].push_back(std::move(out));
        continue;
      }
      std::vector<Image> thumbs;
      try {
        thumbs = baseline_thumbnails(library_file, it->second);
      } catch (const std::exception& e) {
        out.status = EntryStatus::Unreadable;
        out.message = std::string("a baseline thumbnail of the library: ") + e.what();
        slots[i].push_back(std::move(out));
        continue;
      }
      EntryCheck check = check_entry(it->second, thumbs, d, options.mode, options.environment,
                                     library.environments, options.tolerance);
      out.status = check.pass ? EntryStatus::Match : EntryStatus::Differs;
      out.message = check.message;
      if (report && !check.pass)
        report->write_images(p.id, {std::move(p.image), d.thumbnail,
                                    std::move(thumbs[check.best.baseline]), threshold});
      out.check = std::move(check);
      slots[i].push_back(std::move(out));
    }
  });

  FolderCheck result;
  std::vector<std::string> found_ids;
  std::set<std::string> unreadable_files;
  for (auto& slot : slots)
    for (CheckedEntry& e : slot) {
      found_ids.push_back(e.id);
      if (e.status == EntryStatus::Unreadable) unreadable_files.insert(e.file);
      result.entries.push_back(std::move(e));
    }
  std::map<std::string, std::string> missing_by_sha;  // a baseline's SHA-256 -> its entry
  for (const IdMatch& m : match_ids(library, found_ids)) {
    if (m.current || !m.entry || unreadable_files.count(m.entry->file)) continue;
    const std::string& id = m.id;
    const LibraryEntry& entry = *m.entry;
    result.entries.push_back({id,
                              entry.file,
                              EntryStatus::Missing,
                              {},
                              {},
                              "in the library, not found under " + joined_folders(dirs)});
    for (const Baseline& b : entry.baselines) missing_by_sha.emplace(b.sha256, id);
    if (report) {
      std::optional<Image> thumb;
      try {
        thumb = read_thumbnail(library_file, entry.baselines.front());
      } catch (const std::exception&) {
        // A missing entry's thumbnail is only shown; the row says it is missing either way.
      }
      if (thumb) report->write_images(id, {{}, {}, std::move(thumb), threshold});
    }
  }
  for (CheckedEntry& e : result.entries)
    if (e.status == EntryStatus::New)
      if (const auto m = missing_by_sha.find(e.sha256); m != missing_by_sha.end())
        e.message += "; the same pixels as the missing entry " + m->second + " (moved?)";
  std::sort(result.entries.begin(), result.entries.end(),
            [](const CheckedEntry& a, const CheckedEntry& b) { return a.id < b.id; });
  throw_if_interrupted(kept);
  if (report) write_check_report(*report, library_file, library, dirs, result, options);
  return result;
}

}  // namespace toptrace::regression
