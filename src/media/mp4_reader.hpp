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

// Frames 0, (n - 1) / 2 and n - 1 in display order (fewer when n < 3), n being the number of the
// stream's packets. The packets are read once without decoding (their timestamps give the
// display order, and a packet cut short or fewer packets than the container lists mean a
// truncated file); each wanted frame is then decoded from the keyframe before it, so a long
// lecture video costs three short decodes, not a full one (if a stream's timestamps do not allow
// that, every frame is decoded in order instead). Converted with libswscale (bicubic, accurate
// rounding, full chroma) from the stream's colourspace and range — BT.709 limited range for
// toptrace's own videos — to full-range RGB. Throws InputError naming the file when it cannot be
// opened, holds no video stream, is truncated, or a wanted frame does not decode.
// `InOrder` decodes every frame from the start even where seeking would do (the fallback; tests
// compare the two).
enum class FrameAccess { Seek, InOrder };
std::vector<VideoFrame> first_middle_last_frames(const std::filesystem::path& path,
                                                 FrameAccess access = FrameAccess::Seek);

}  // namespace toptrace::media
