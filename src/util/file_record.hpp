#pragma once
// The record of what toptrace wrote into a folder under names it chooses itself (the report
// files of `hash --check --report`, the frames of a PNG sequence): FOLDER/.toptrace-files lists
// them. A command deletes or replaces, of such names, only those the record holds; it records a
// name before it writes the file, so an interrupted run still leaves a record of what it may
// have written. The record is input when read back (validated, file:key in the message).
#include <cstddef>
#include <filesystem>
#include <set>
#include <string>

namespace toptrace {

class FileRecord {
 public:
  static constexpr const char* kFileName = ".toptrace-files";
  static constexpr std::size_t kMaxNames = 2'000'000;

  // The record of `folder`, which lies inside the output folder `root` (or is it: confined, no
  // link inside root followed; `root` empty: the folder as given). No record file: an empty
  // record. InputError naming the file and key when the file is not a record. `file_name`: the
  // record's own name in the folder (a command whose files must not mix with another's record,
  // as a figure set's, names its own).
  FileRecord(std::filesystem::path root, std::filesystem::path folder,
             std::string file_name = kFileName);

  bool holds(const std::string& name) const { return names_.count(name) > 0; }
  const std::set<std::string>& names() const { return names_; }
  // Names are file names in the folder (no '/'): InputError otherwise.
  void add(const std::string& name);
  void forget(const std::string& name) { names_.erase(name); }
  // Removes FOLDER/name when the record holds it and it is a regular file (no link followed),
  // and forgets it. True when a file was removed.
  bool remove(const std::string& name);
  // Writes the record (atomically, confined like the files it lists).
  void save() const;

  const std::filesystem::path& folder() const { return folder_; }
  const std::string& file_name() const { return file_name_; }

 private:
  std::filesystem::path root_;
  std::filesystem::path folder_;
  std::string file_name_;
  std::set<std::string> names_;
};

}  // namespace toptrace
