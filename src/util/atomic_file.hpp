#pragma once
// The one writer of every file toptrace makes: write-then-rename, so a final path holds a
// complete file or nothing, and (with a root) confined to an output folder.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "util/confined_dir.hpp"

namespace toptrace {

// Owns a temporary file for `final_path` ("<name>.tmp-<pid>-<n>", the name shortened so any
// final name fits). commit() renames it into place; if commit() never ran, the destructor
// removes the temporary file.
//
// Without a root, the temporary file lies beside the final path, whose folder must exist (the
// path the user wrote, links followed as written; a link at the final name is replaced, never
// its target).
//
// Confined to an output folder `root` (final_path = root / relative): the root is made when
// missing (the user named it); the folders inside it are walked without following a symbolic
// link (ConfinedDir), and those missing are made only by commit(), when the file is whole, so a
// write that fails leaves no new folder. A final path that is a link is refused (InputError
// naming the link); the temporary file is created (O_EXCL, O_NOFOLLOW) in the deepest folder of
// the path that exists, and commit() renames it relative to the folders held open: a link made
// inside root after the check cannot redirect the write.
//
// Either way temp_path() names the open file ("/proc/self/fd/N") for writers that open by name
// (libavformat), write() writes to it with the reason of a failure in the message, and a final
// path that is a folder is refused (InputError) before anything is written.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  AtomicFile(std::filesystem::path final_path, const std::filesystem::path& root);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  // Appends bytes to the temporary file. RuntimeError "cannot write FILE: REASON" (a full disk:
  // "No space left on device") when the system refuses; the file is then discarded.
  void write(const void* data, std::size_t size);
  void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
  // Renames the temporary file to the final path (making the missing folders first, when
  // confined). Throws RuntimeError on failure, with nothing left at the final path.
  void commit();
  // Removes the temporary file now (idempotent).
  void discard() noexcept;
  // Whether commit() replaced a file that was at the final path (known after commit()).
  bool replaced() const { return replaced_; }

 private:
  void create_temp();

  std::filesystem::path final_;
  std::filesystem::path temp_;
  std::optional<ConfinedDir> dir_;  // confined: the walk to the final folder
  UniqueFd temp_dir_;               // the folder the temporary file is in
  std::string name_, temp_name_;
  UniqueFd temp_fd_;
  bool done_ = false;
  bool replaced_ = false;
};

// Writes a text or binary file through an AtomicFile: `write` fills the stream (in memory), then
// the bytes go to the temporary file, which is renamed into place. InputError when the file
// cannot be created (its folder is missing or not writable), RuntimeError with the reason when
// writing fails; either way nothing is left at `path`. `where` (e.g. "-o") opens the messages.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write,
                           const std::string& where = "");

// The same, confined to the output folder `root` (AtomicFile(path, root)).
void write_file_atomically(const std::filesystem::path& path, const std::filesystem::path& root,
                           const std::function<void(std::ostream&)>& write);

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
