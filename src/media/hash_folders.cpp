#include "media/hash_folders.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "media/check_report.hpp"
#include "media/hash_report.hpp"
#include "media/parallel.hpp"
#include "media/picture_files.hpp"
#include "media/png.hpp"
#include "util/error.hpp"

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

std::vector<Image> baseline_thumbnails(const std::filesystem::path& library_dir,
                                       const LibraryEntry& entry) {
  std::vector<Image> thumbs;
  for (const Baseline& b : entry.baselines) thumbs.push_back(read_png(library_dir / b.thumbnail));
  return thumbs;
}

// Thumbnails in the library's thumbnail folder that no baseline names.
void remove_stale_thumbnails(const std::filesystem::path& library_file,
                             const HashLibrary& library) {
  const std::filesystem::path folder = thumbs_folder(library_file);
  std::set<std::filesystem::path> named;
  for (const auto& [id, entry] : library.entries)
    for (const Baseline& b : entry.baselines)
      named.insert((folder_of(library_file) / b.thumbnail).lexically_normal());
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (e.path().extension() == ".png" && !named.count(e.path().lexically_normal()))
      stale.push_back(e.path());
  for (const auto& p : stale) std::filesystem::remove(p, ec);
}

}  // namespace

FolderHashes hash_folders(const std::vector<std::filesystem::path>& dirs,
                          const std::vector<std::filesystem::path>& skip, unsigned threads,
                          int thumbnail_side) {
  const std::vector<PictureFile> files = find_picture_files(dirs, skip);
  std::vector<FileHashes> slots(files.size());
  parallel_for(files.size(), threads, [&](std::size_t i) {
    try {
      for (Picture& p : read_pictures(files[i]))
        slots[i].pictures.push_back(
            {p.id, p.file, p.kind, p.frame, digest(p.image, thumbnail_side)});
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
  HashLibrary library;
  const bool appending = options.append && std::filesystem::exists(library_file);
  if (appending) library = read_hash_library(library_file);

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

  std::filesystem::create_directories(thumbs_folder(library_file));
  std::vector<std::pair<std::string, const Image*>> writes(thumbnails.begin(), thumbnails.end());
  parallel_for(writes.size(), options.threads,
               [&](std::size_t i) { write_png(library_dir / writes[i].first, *writes[i].second); });
  write_hash_library(library_file, library);
  remove_stale_thumbnails(library_file, library);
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
  const std::filesystem::path library_dir = folder_of(library_file);
  std::vector<std::filesystem::path> skip = {thumbs_folder(library_file)};
  if (!options.report.empty()) skip.push_back(options.report);
  const std::vector<PictureFile> files = find_picture_files(dirs, skip);
  const bool report = !options.report.empty();
  if (report) {
    std::filesystem::create_directories(options.report);
    remove_all_report_files(options.report);
  }
  const int threshold = options.tolerance.thumbnail_threshold;

  std::vector<std::vector<CheckedEntry>> slots(files.size());
  parallel_for(files.size(), options.threads, [&](std::size_t i) {
    const PictureFile& file = files[i];
    std::vector<Picture> pictures;
    try {
      pictures = read_pictures(file);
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
        if (report)
          write_report_images(options.report, p.id,
                              {std::move(p.image), d.thumbnail, {}, threshold});
        slots[i].push_back(std::move(out));
        continue;
      }
      std::vector<Image> thumbs;
      try {
        thumbs = baseline_thumbnails(library_dir, it->second);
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
        write_report_images(
            options.report, p.id,
            {std::move(p.image), d.thumbnail, std::move(thumbs[check.best.baseline]), threshold});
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
      try {
        write_report_images(
            options.report, id,
            {{}, {}, read_png(library_dir / entry.baselines.front().thumbnail), threshold});
      } catch (const std::exception&) {
        // A missing entry's thumbnail is only shown; the row says it is missing either way.
      }
    }
  }
  for (CheckedEntry& e : result.entries)
    if (e.status == EntryStatus::New)
      if (const auto m = missing_by_sha.find(e.sha256); m != missing_by_sha.end())
        e.message += "; the same pixels as the missing entry " + m->second + " (moved?)";
  std::sort(result.entries.begin(), result.entries.end(),
            [](const CheckedEntry& a, const CheckedEntry& b) { return a.id < b.id; });
  if (report) write_check_report(options.report, library_file, library, dirs, result, options);
  return result;
}

}  // namespace toptrace::media
