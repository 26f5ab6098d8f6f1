#pragma once
// The output folder of `toptrace figures -o OUT` as the set owns it. The set's record
// (OUT/.toptrace-figures, and OUT/three/.toptrace-figures for its copy of three.js: a
// util/file_record.hpp record each, under a name of the set's own, so that it never mixes with a
// frame folder's or a report's .toptrace-files) lists the files a figure set wrote there; only
// those are replaced or removed.
//
// Every path the set will write is known before anything is drawn. Anything at one of them that
// the record does not hold (a file, a folder or a link of the user's, also a page or a manifest
// of a toptrace without the record) is refused by name before any work, the folder untouched.
// The set is drawn into a staging folder made for this run (mkdir of a name no other entry has:
// the write probe, whose name no user's file can take) inside OUT and inside OUT/three; when it
// is whole, its files are moved into place (rename, each final path whole at every moment; a
// replaced file of the earlier set is exchanged with the new one, so that a move that fails puts
// every file back), the files of the earlier set that the new one does not write are removed,
// and the staging folders go. A set that fails or is interrupted before that leaves OUT exactly
// as it was: the staging folders, and the folders this run made, are removed.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "util/confined_dir.hpp"
#include "util/file_record.hpp"

namespace toptrace::figures {

class SetFolder {
 public:
  static constexpr const char* kRecordName = ".toptrace-figures";

  // `planned`: every file the set will write, relative to `out`, each a name in it or in one
  // subfolder of it ("three/three.min.js"), the page last. Makes `out` when missing (InputError
  // "cannot create the output folder"), refuses what is at a planned path and not the set's own
  // (InputError naming every such path), and makes the staging folders, before any work.
  // `subfolders`: those a set may have; one this set writes nothing into loses the files an
  // earlier set recorded there when this one is committed.
  SetFolder(std::filesystem::path out, const std::vector<std::string>& planned,
            const std::vector<std::string>& subfolders = {});
  ~SetFolder();  // not committed: OUT as it was (the staged files and folders made go)
  SetFolder(const SetFolder&) = delete;
  SetFolder& operator=(const SetFolder&) = delete;

  // The folder the set writes the files of `sub` into ("": OUT's own, "three").
  std::filesystem::path stage(const std::string& sub = "") const;

  // Moves the staged set into place. `written`: what the set wrote, which must be what was
  // planned (RuntimeError otherwise, and when a file cannot be moved: then every file moved is
  // put back). InputError, nothing moved, when a file of the user's has appeared at a planned
  // path since.
  void commit(const std::vector<std::string>& written);

 private:
  struct Part {
    std::string sub;                 // "" or the subfolder's name
    std::filesystem::path dir;       // OUT/sub
    UniqueFd fd;                     // dir, held open
    bool made = false;               // this run made dir
    std::vector<std::string> names;  // planned, in order
    std::optional<FileRecord> record;
    std::string stage_name;  // the staging folder in dir ("" when nothing is planned there)
    UniqueFd stage_fd;
  };

  void discard() noexcept;
  void rollback(const std::vector<std::pair<Part*, std::string>>& moved,
                const std::vector<bool>& exchanged) noexcept;

  std::filesystem::path out_;
  std::vector<std::filesystem::path> made_;  // the folders this run made for OUT, deepest first
  std::vector<Part> parts_;                  // the subfolders first, OUT's own last
  bool committed_ = false;
};

}  // namespace toptrace::figures
