#pragma once
// The pictures of a figure set: every PNG under some folders, and the first, middle and last
// frame of every MP4, each with the id a hash library keeps it under.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "util/image.hpp"

namespace toptrace::regression {

struct PictureFile {
  std::filesystem::path path;  // as found: DIR / relative
  std::string relative;        // relative to its DIR, '/' separated
  bool video = false;          // an MP4 (else a PNG)
};

// Every *.png and *.mp4 (any letter case) under each of `dirs`, recursively, sorted by
// `relative`; folders in `skip` (a library's thumbnails, a report) are not entered. Throws
// InputError when a DIR does not exist or is not a folder, or two DIRs hold the same relative
// path (their pictures would share an id).
std::vector<PictureFile> find_picture_files(const std::vector<std::filesystem::path>& dirs,
                                            const std::vector<std::filesystem::path>& skip);

struct Picture {
  std::string id;           // "plots/a.png", "talk.mp4#frame150"
  std::string file;         // PictureFile::relative
  std::string kind;         // "png" or "mp4"
  std::int64_t frame = -1;  // video frame index
  Image image;
};

// A video frame's id: "talk.mp4" and 150 -> "talk.mp4#frame150".
std::string video_frame_id(const std::string& relative, std::int64_t frame);

// The PNG, or the video's first, middle and last frame (mp4_reader.hpp). Throws InputError
// naming the file when it does not decode.
std::vector<Picture> read_pictures(const PictureFile& file);

}  // namespace toptrace::regression
