#pragma once
// The pictures under some folders (picture_files.hpp), read and digested (baseline_check.hpp:
// hashes and thumbnail) on every core: what `hash --record` writes into a library
// (library_record.hpp); bench/regression/hash_folder_bench times it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "regression/baseline_check.hpp"
#include "regression/image_compare.hpp"

namespace toptrace::regression {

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

}  // namespace toptrace::regression
