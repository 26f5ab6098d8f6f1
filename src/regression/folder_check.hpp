#pragma once
// `toptrace hash --check LIB DIR...` without the command line: the pictures under some folders
// checked one by one against a hash library's entries (baseline_check.hpp), each found, missing
// or new, with the HTML page of folder_check_page.hpp in `report` when asked.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "regression/baseline_check.hpp"
#include "regression/hash_environment.hpp"
#include "regression/hash_library.hpp"
#include "regression/image_compare.hpp"

namespace toptrace::regression {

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

}  // namespace toptrace::regression
