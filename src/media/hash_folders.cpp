#include "media/hash_folders.hpp"

#include <algorithm>
#include <map>
#include <mutex>
#include <set>

#include "media/check_report.hpp"
#include "media/hash_report.hpp"
#include "media/parallel.hpp"
#include "media/picture_files.hpp"
#include "media/png.hpp"
#include "util/confined_dir.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"
#include "util/same_file.hpp"

namespace toptrace::media {
namespace {

// What one file gave: its pictures, or why it could not be read.
struct FileHashes {
  std::vector<HashedPicture> pictures;
  std::optional<UnreadableFile> unreadable;
};

std::string joined(const std::vector<std::filesystem::path>& dirs) {
  std::string out;
  for (const auto& d : dirs) out += (out.empty() ? "" : ", ") + d.string();
  return out;
}

std::filesystem::path folder_of(const std::filesystem::path& file) {
  return file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
}

std::vector<Image> baseline_thumbnails(const std::filesystem::path& library_file,
                                       const LibraryEntry& entry) {
  std::vector<Image> thumbs;
  for (const Baseline& b : entry.baselines) thumbs.push_back(read_thumbnail(library_file, b));
  return thumbs;
}

// The library's own thumbnails: "<stem>.thumbs/<sha256>.png" as thumbnail_path() names them.
// Only these may a new recording remove (when no baseline names them any more): a file of
// another name in the folder is not the library's, whatever a library file says.
std::set<std::string> own_thumbnails(const std::filesystem::path& library_file,
                                     const HashLibrary& library) {
  std::set<std::string> own;
  for (const auto& [id, entry] : library.entries)
    for (const Baseline& b : entry.baselines)
      if (b.thumbnail == thumbnail_path(library_file, b.sha256)) own.insert(b.thumbnail);
  return own;
}

// Refuses, before any work, a recording whose outputs would land among its inputs: the
// thumbnails' folder being, or lying inside, a folder recorded (its pictures would be taken
// for thumbnails and removed), or the library file being one of the pictures.
void refuse_outputs_among_inputs(const std::filesystem::path& library_file,
                                 const std::vector<std::filesystem::path>& dirs) {
  const std::filesystem::path thumbs = thumbs_folder(library_file);
  for (const auto& dir : dirs)
    if (same_or_inside(dir, thumbs))
      throw InputError("--record: " + dir.string() + " is the library's thumbnail folder " +
                       thumbs.string() + " (or inside it), where the thumbnails of " +
                       library_file.string() +
                       " are written: record another folder, or name the library otherwise");
}

// The library already at `file`, if any: InputError when the file is there but is not a hash
// library (to append to, or to replace: recording would replace a file toptrace did not write).
std::optional<HashLibrary> previous_library(const std::filesystem::path& file, bool append) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  try {
    return read_hash_library(file);
  } catch (const InputError& e) {
    if (append) throw;
    throw InputError(std::string(e.what()) + "; --record replaces only a hash library: remove " +
                     file.string() + " or name another file");
  }
}

// The thumbnails a recording wrote that were not there before, removed again when it fails or
// is interrupted: the library is whole or absent, and nothing of the user's is touched.
class NewThumbnails {
 public:
  explicit NewThumbnails(std::filesystem::path folder) : folder_(std::move(folder)) {}
  ~NewThumbnails() {
    if (!kept_)
      for (const std::string& t : created_) remove_confined_file(folder_, t);
  }
  NewThumbnails(const NewThumbnails&) = delete;
  NewThumbnails& operator=(const NewThumbnails&) = delete;
  void write(const std::string& relative, const Image& image) {
    const bool existed = confined_file_exists(folder_, relative);
    write_png(folder_ / relative, image, folder_);
    if (!existed) {
      const std::lock_guard lock(mutex_);
      created_.push_back(relative);
    }
  }
  void keep() { kept_ = true; }

 private:
  std::filesystem::path folder_;
  std::mutex mutex_;
  std::vector<std::string> created_;
  bool kept_ = false;
};

}  // namespace

FolderHashes hash_folders(const std::vector<std::filesystem::path>& dirs,
                          const std::vector<std::filesystem::path>& skip, unsigned threads,
                          int thumbnail_side) {
  const std::vector<PictureFile> files = find_picture_files(dirs, skip);
  std::vector<FileHashes> slots(files.size());
  parallel_for(files.size(), threads, [&](std::size_t i) {
    throw_if_interrupted("nothing was written");
    try {
      for (Picture& p : read_pictures(files[i]))
        slots[i].pictures.push_back(
            {p.id, p.file, p.kind, p.frame, digest(p.image, thumbnail_side)});
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      slots[i].pictures.clear();
      slots[i].unreadable = UnreadableFile{files[i].relative, e.what()};
    }
  });
  FolderHashes out;
  for (FileHashes& s : slots) {
    for (HashedPicture& p : s.pictures) out.pictures.push_back(std::move(p));
    if (s.unreadable) out.unreadable.push_back(std::move(*s.unreadable));
  }
  std::sort(out.pictures.begin(), out.pictures.end(),
            [](const HashedPicture& a, const HashedPicture& b) { return a.id < b.id; });
  return out;
}

RecordResult record_library(const std::filesystem::path& library_file,
                            const std::vector<std::filesystem::path>& dirs,
                            const RecordOptions& options) {
  const std::filesystem::path library_dir = folder_of(library_file);
  if (!std::filesystem::is_directory(library_dir))
    throw InputError(library_file.string() + ": its folder " + library_dir.string() +
                     " does not exist");
  refuse_outputs_among_inputs(library_file, dirs);
  const std::optional<HashLibrary> previous = previous_library(library_file, options.append);
  HashLibrary library;
  if (options.append && previous) library = *previous;

  FolderHashes found = hash_folders(dirs, {thumbs_folder(library_file)}, options.threads);
  RecordResult result;
  if (!found.unreadable.empty()) {
    result.unreadable = std::move(found.unreadable);
    return result;
  }

  std::optional<int> environment;  // added to the library with its first new baseline
  std::map<std::string, const Image*> thumbnails;  // by thumbnail path: what to write
  std::set<std::string> seen;
  for (const HashedPicture& p : found.pictures) {
    seen.insert(p.id);
    const ImageHashes& h = p.digest.hashes;
    const auto it = library.entries.find(p.id);
    if (it != library.entries.end() &&
        std::any_of(it->second.baselines.begin(), it->second.baselines.end(),
                    [&](const Baseline& b) { return b.sha256 == h.sha256; })) {
      ++result.unchanged;
      continue;
    }
    if (!environment) environment = environment_index(library, options.environment);
    const std::string thumb = thumbnail_path(library_file, h.sha256);
    thumbnails.emplace(thumb, &p.digest.thumbnail);
    const Baseline baseline{p.digest.width, p.digest.height, h.sha256,    h.phash,
                            h.dhash,        thumb,           *environment};
    if (it == library.entries.end()) {
      library.entries[p.id] = {p.file, p.kind, p.frame, std::nullopt, {baseline}, std::nullopt};
      ++result.new_entries;
    } else {
      it->second.baselines.push_back(baseline);
      ++result.new_baselines;
    }
  }
  for (const auto& [id, entry] : library.entries)
    if (!seen.count(id)) ++result.kept;
  result.entries = library.entries.size();

  // Thumbnails first, the library last: an interrupt or a failed write before the library is
  // in place removes the thumbnails this run added, and the old library stays as it was.
  const std::string kept = "nothing was written to " + library_file.string();
  throw_if_interrupted(kept);
  NewThumbnails written(library_dir);
  std::vector<std::pair<std::string, const Image*>> writes(thumbnails.begin(), thumbnails.end());
  parallel_for(writes.size(), options.threads, [&](std::size_t i) {
    throw_if_interrupted(kept);
    written.write(writes[i].first, *writes[i].second);
  });
  throw_if_interrupted(kept);
  write_hash_library(library_file, library);
  written.keep();
  // The previous library's own thumbnails that no baseline names now.
  if (previous) {
    const std::set<std::string> now = own_thumbnails(library_file, library);
    for (const std::string& t : own_thumbnails(library_file, *previous))
      if (!now.count(t)) remove_confined_file(library_dir, t);
  }
  return result;
}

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
                              "in the library, not found under " + joined(dirs)});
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

}  // namespace toptrace::media
