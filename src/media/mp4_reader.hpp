#pragma once
// Frames of a video file decoded back to RGBA8 (libavformat, libavcodec, libswscale), for hash
// libraries: the first, middle and last frame of every MP4 under a folder.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "util/image.hpp"

namespace toptrace::media {

struct VideoFrame {
  std::int64_t index = 0;  // in display order, from 0
  Image image;             // RGBA8, alpha 255
};

// Decodes the video stream in display order and keeps frames 0, (n - 1) / 2 and n - 1, n being
// the number of frames the container lists (counted from the packets when it lists none); fewer
// when n < 3. Converted with libswscale (bicubic, accurate rounding, full chroma) from the
// stream's colourspace and range — BT.709 limited range for toptrace's own videos — to full-range
// RGB. Throws InputError naming the file when it cannot be opened, holds no video stream, a
// packet does not decode, or fewer frames decode than the container lists (a truncated file).
std::vector<VideoFrame> first_middle_last_frames(const std::filesystem::path& path);

}  // namespace toptrace::media
