#include "regression/folder_hashes.hpp"

#include <algorithm>

#include "regression/picture_files.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"
#include "util/parallel.hpp"

namespace toptrace::regression {
namespace {

// What one file gave: its pictures, or why it could not be read.
struct FileHashes {
  std::vector<HashedPicture> pictures;
  std::optional<UnreadableFile> unreadable;
};

}  // namespace

FolderHashes hash_folders(const std::vector<std::filesystem::path>& dirs,
                          const std::vector<std::filesystem::path>& skip, unsigned threads,
                          int thumbnail_side) {
  const std::vector<PictureFile> files = find_picture_files(dirs, skip);
  std::vector<FileHashes> slots(files.size());
  parallel_for(files.size(), threads, [&](std::size_t i) {
    throw_if_interrupted("nothing was written");
    try {
      for (Picture& p : read_pictures(files[i]))
        slots[i].pictures.push_back(
            {p.id, p.file, p.kind, p.frame, digest(p.image, thumbnail_side)});
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& e) {
      slots[i].pictures.clear();
      slots[i].unreadable = UnreadableFile{files[i].relative, e.what()};
    }
  });
  FolderHashes out;
  for (FileHashes& s : slots) {
    for (HashedPicture& p : s.pictures) out.pictures.push_back(std::move(p));
    if (s.unreadable) out.unreadable.push_back(std::move(*s.unreadable));
  }
  std::sort(out.pictures.begin(), out.pictures.end(),
            [](const HashedPicture& a, const HashedPicture& b) { return a.id < b.id; });
  return out;
}

}  // namespace toptrace::regression
