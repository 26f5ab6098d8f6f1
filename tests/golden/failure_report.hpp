#pragma once
// What a failing golden test leaves for the maintainer, in one folder (<build>/golden-failures/):
// per entry <id>.result.png (full size), <id>.baseline.png (the committed thumbnail),
// <id>.result-thumb.png, <id>.diff.png (thumbnail diff: grey, red where over the threshold),
// <id>.row.html, and index.html listing every failure side by side. ctest runs each entry in
// its own process, so every entry owns its files and index.html is rebuilt from the rows on
// disk each time; an entry that passes removes its own files.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "media/image_compare.hpp"
#include "util/image.hpp"

namespace toptrace::golden {

struct Failure {
  std::string id;
  std::string scene;
  std::string message;          // why it failed, with the numbers
  std::optional<Image> result;  // the render (full size), when one was made
  std::optional<Image> baseline_thumbnail;
  int diff_threshold = 8;  // levels, for the diff image
};

class FailureReport {
 public:
  explicit FailureReport(std::filesystem::path folder);
  // Writes the entry's files and rebuilds index.html; returns the index path.
  std::filesystem::path add(const Failure& failure) const;
  // Removes the entry's files (it passes now) and rebuilds index.html.
  void clear(const std::string& id) const;
  // Removes the files of entries not in `ids` (left by a test that no longer exists).
  void keep_only(const std::vector<std::string>& ids) const;
  const std::filesystem::path& folder() const { return folder_; }

 private:
  void remove_files(const std::string& id) const;
  void rebuild_index() const;  // with the folder locked
  std::filesystem::path folder_;
};

}  // namespace toptrace::golden
