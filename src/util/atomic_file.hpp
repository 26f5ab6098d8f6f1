#pragma once
// Write-then-rename: a final path holds a complete file or nothing.
#include <filesystem>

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

}  // namespace toptrace
