#include "regression/library_record.hpp"

#include <algorithm>
#include <map>
#include <mutex>
#include <set>

#include "media/png.hpp"
#include "regression/hash_library.hpp"
#include "util/confined_dir.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"
#include "util/parallel.hpp"
#include "util/same_file.hpp"

namespace toptrace::regression {
namespace {

std::filesystem::path library_folder_of(const std::filesystem::path& file) {
  return file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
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
    media::write_png(folder_ / relative, image, folder_);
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

RecordResult record_library(const std::filesystem::path& library_file,
                            const std::vector<std::filesystem::path>& dirs,
                            const RecordOptions& options) {
  const std::filesystem::path library_dir = library_folder_of(library_file);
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

}  // namespace toptrace::regression
