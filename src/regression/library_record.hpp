#pragma once
// `toptrace hash --record LIB DIR... [--append]` without the command line: the pictures under
// some folders (folder_hashes.hpp) written into a hash library with their thumbnails.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "regression/folder_hashes.hpp"
#include "regression/hash_environment.hpp"

namespace toptrace::regression {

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

}  // namespace toptrace::regression
