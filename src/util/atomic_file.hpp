#pragma once
// Write-then-rename: a final path holds a complete file or nothing.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "util/confined_dir.hpp"

namespace toptrace {

// Owns a temporary path beside `final_path` ("<name>.tmp-<pid>-<n>"). commit() renames it into
// place; if commit() never ran, the destructor removes the temporary file.
//
// Confined to an output folder `root` (final_path = root / relative): the folders inside root
// are walked without following a symbolic link (ConfinedDir), a final path that is a link is
// refused (InputError naming the link), the temporary file is created there (O_EXCL, O_NOFOLLOW)
// and temp_path() names that open file ("/proc/self/fd/N"), and commit() renames relative to the
// folder held open: a link made inside root after the check cannot redirect the write.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  AtomicFile(std::filesystem::path final_path, const std::filesystem::path& root);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  // Renames the temporary file to the final path. Throws RuntimeError on failure.
  void commit();
  // Removes the temporary file now (idempotent).
  void discard() noexcept;

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  std::optional<ConfinedDir> dir_;  // confined: the folder, the names in it, the open file
  std::string name_, temp_name_;
  UniqueFd temp_fd_;
  bool done_ = false;
};

// Writes a text or binary file through an AtomicFile: `write` fills the stream, then the file is
// renamed into place. InputError when the file cannot be created (its folder is missing or not
// writable), RuntimeError when writing fails; either way nothing is left at `path`. `where`
// (e.g. "-o") opens the messages.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write,
                           const std::string& where = "");

// The confinement root of an output, by convention: empty = none (a path the user wrote).
using OutputRoot = std::filesystem::path;

// AtomicFile(path) or, with a root, AtomicFile(path, root).
AtomicFile make_atomic_file(const std::filesystem::path& path, const OutputRoot& root);

// Writes `bytes` to `path` through make_atomic_file(path, root): the whole file or nothing.
// RuntimeError naming the file when it cannot be written (InputError from AtomicFile for a
// confined path that is a link or outside the root).
void write_bytes_atomically(const std::filesystem::path& path, std::string_view bytes,
                            const OutputRoot& root);

}  // namespace toptrace
