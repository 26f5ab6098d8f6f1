#include "regression/picture_files.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <system_error>

#include "media/mp4_reader.hpp"
#include "media/png.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"

namespace toptrace::regression {
namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The same folder, however it was written (relative, with "..", through a link).
std::filesystem::path canonical_or_absolute(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::path c = std::filesystem::weakly_canonical(p, ec);
  return ec ? std::filesystem::absolute(p) : c;
}

}  // namespace

std::vector<PictureFile> find_picture_files(const std::vector<std::filesystem::path>& dirs,
                                            const std::vector<std::filesystem::path>& skip) {
  std::vector<std::filesystem::path> skipped;
  for (const auto& s : skip) skipped.push_back(canonical_or_absolute(s));
  std::map<std::string, PictureFile> found;
  std::vector<std::filesystem::path> searched;  // a folder given twice is searched once
  for (const std::filesystem::path& dir : dirs) {
    std::error_code ec;
    if (!std::filesystem::exists(dir, ec)) throw InputError(dir.string() + ": no such folder");
    if (!std::filesystem::is_directory(dir, ec)) throw InputError(dir.string() + ": not a folder");
    const auto same = canonical_or_absolute(dir);
    if (std::find(searched.begin(), searched.end(), same) != searched.end()) continue;
    searched.push_back(same);
    std::filesystem::recursive_directory_iterator it(dir, ec), end;
    if (ec) throw InputError(dir.string() + ": cannot read the folder: " + ec.message());
    for (; it != end; it.increment(ec)) {
      if (ec) throw InputError(dir.string() + ": cannot read the folder: " + ec.message());
      const std::filesystem::path& p = it->path();
      if (it->is_directory(ec)) {
        const auto c = canonical_or_absolute(p);
        if (std::find(skipped.begin(), skipped.end(), c) != skipped.end())
          it.disable_recursion_pending();
        continue;
      }
      const std::string ext = lower_extension(p);
      if (ext != ".png" && ext != ".mp4") continue;
      // A FIFO or device named like a picture is refused as `hash FILE` refuses it, not skipped.
      require_regular_input_file(p, ext == ".mp4" ? "video" : "PNG");
      if (!it->is_regular_file(ec)) continue;  // a link to nothing, as before
      PictureFile file{p, p.lexically_relative(dir).generic_string(), ext == ".mp4"};
      const auto [at, inserted] = found.emplace(file.relative, file);
      if (!inserted)
        throw InputError(file.relative + " is under both " + at->second.path.string() + " and " +
                         p.string() + ": the folders' pictures would share an id");
    }
  }
  std::vector<PictureFile> files;
  for (auto& [relative, file] : found) files.push_back(std::move(file));
  return files;
}

std::string video_frame_id(const std::string& relative, std::int64_t frame) {
  return relative + "#frame" + std::to_string(frame);
}

std::vector<Picture> read_pictures(const PictureFile& file) {
  std::vector<Picture> out;
  if (!file.video) {
    out.push_back({file.relative, file.relative, "png", -1, media::read_png(file.path)});
    return out;
  }
  for (media::VideoFrame& f : media::first_middle_last_frames(file.path))
    out.push_back({video_frame_id(file.relative, f.index), file.relative, "mp4", f.index,
                   std::move(f.image)});
  return out;
}

}  // namespace toptrace::regression
