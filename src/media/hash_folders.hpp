#pragma once
// `toptrace hash --record` and `--check` without the command line: the pictures under some
// folders (picture_files.hpp) hashed on every core and written into a hash library, or checked
// against one (hash_check.hpp), with an HTML report (check_report.hpp) when asked.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "media/hash_check.hpp"
#include "media/hash_environment.hpp"
#include "media/hash_library.hpp"
#include "media/image_compare.hpp"
#include "util/image.hpp"

namespace toptrace::media {

struct HashedPicture {
  std::string id;  // see picture_files.hpp
  std::string file;
  std::string kind;
  std::int64_t frame = -1;
  PictureDigest digest;
};

struct UnreadableFile {
  std::string relative;  // the file's id part, relative to its folder
  std::string error;     // names the file
};

struct FolderHashes {
  std::vector<HashedPicture> pictures;     // sorted by id
  std::vector<UnreadableFile> unreadable;  // sorted by file
};

// Every picture under `dirs` except in `skip`, read and hashed on `threads` threads (0: one
// per core). Throws InputError for a missing DIR or ids two DIRs share; a file that does not
// decode is listed in `unreadable`.
FolderHashes hash_folders(const std::vector<std::filesystem::path>& dirs,
                          const std::vector<std::filesystem::path>& skip, unsigned threads = 0,
                          int thumbnail_side = GoldenTolerance{}.thumbnail_side);

struct RecordOptions {
  Environment environment;  // of this run, stored with every new baseline
  bool append = false;      // keep the library and add pictures as further baselines
  unsigned threads = 0;     // 0: one per core
};

struct RecordResult {
  std::size_t entries = 0;        // in the library written
  std::size_t new_entries = 0;    // ids the library did not have
  std::size_t new_baselines = 0;  // pictures added to an existing entry (--append)
  std::size_t unchanged = 0;      // pictures equal to a baseline they already had (--append)
  std::size_t kept = 0;           // entries not found under the folders, kept (--append)
  std::vector<UnreadableFile> unreadable;  // non-empty: nothing was written
};

// Hashes the pictures under `dirs` and writes `library_file` with thumbnails in
// thumbs_folder(library_file): thumbnails first, the library last (each through a temporary
// file), then thumbnails no baseline refers to are removed. Without append the library holds
// exactly the pictures found; with append (on an existing library) a picture whose SHA-256 no
// baseline of its entry has becomes another baseline and nothing is removed. Throws
// InputError for a library folder that does not exist, a library that does not read (append),
// or a bad DIR.
RecordResult record_library(const std::filesystem::path& library_file,
                            const std::vector<std::filesystem::path>& dirs,
                            const RecordOptions& options);

enum class EntryStatus { Match, Differs, Missing, New, Unreadable };
const char* status_name(EntryStatus status);  // "match", "differs", "missing", "new", "unreadable"

struct CheckedEntry {
  std::string id;
  std::string file;  // relative to its folder (from the library for a missing entry)
  EntryStatus status = EntryStatus::Match;
  std::optional<EntryCheck> check;  // for Match and Differs
  std::string sha256;               // of the picture found ("" for missing, unreadable)
  std::string message;              // what was found, with the numbers
};

struct CheckOptions {
  CheckMode mode = CheckMode::Perceptual;
  GoldenTolerance tolerance;     // `--threshold` sets thumbnail_threshold
  Environment environment;       // of this run; only used by CheckMode::Exact
  unsigned threads = 0;          // 0: one per core
  std::filesystem::path report;  // write an HTML report into this folder ("" = none)
};

struct FolderCheck {
  std::vector<CheckedEntry> entries;  // sorted by id
  std::size_t count(EntryStatus status) const;
  // 0 every entry matches, 1 one differs, is missing or is new, 2 a file was unreadable.
  int exit_code() const;
};

// Checks the pictures under `dirs` against `library` (read from `library_file`, whose folder
// holds the thumbnails). A library entry whose file is unreadable is not also reported missing.
// Folders of the library's thumbnails and of the report are not searched.
FolderCheck check_folders(const std::filesystem::path& library_file, const HashLibrary& library,
                          const std::vector<std::filesystem::path>& dirs,
                          const CheckOptions& options);

}  // namespace toptrace::media
