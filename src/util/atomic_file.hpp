#pragma once
// Write-then-rename: a final path holds a complete file or nothing.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

namespace toptrace {

// Owns a temporary path beside `final_path` ("<name>.tmp-<pid>-<n>"). commit() renames it into
// place; if commit() never ran, the destructor removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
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
  bool done_ = false;
};

// Writes a text or binary file through an AtomicFile: `write` fills the stream, then the file is
// renamed into place. InputError when the file cannot be created (its folder is missing or not
// writable), RuntimeError when writing fails; either way nothing is left at `path`. `where`
// (e.g. "-o") opens the messages.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write,
                           const std::string& where = "");

}  // namespace toptrace
