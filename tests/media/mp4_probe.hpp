#pragma once
// Reads an MP4 back for tests: container facts from libavformat and from the raw atoms,
// and every frame decoded with libavcodec.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "util/image.hpp"

namespace toptrace::media::testing {

struct DecodedMp4 {
  std::string codec;    // "h264"
  std::string pix_fmt;  // "yuv420p"
  int width = 0, height = 0;
  std::string color_space, color_range, color_primaries, color_trc;  // av_*_name()
  std::int64_t stream_nb_frames = 0;                                 // from the sample table
  std::int64_t stream_duration = 0;                                  // in stream_time_base units
  int stream_tb_num = 0, stream_tb_den = 0;
  std::int64_t format_duration_us = 0;  // AVFormatContext::duration (AV_TIME_BASE)
  std::string title, comment, encoder;  // container metadata
  std::vector<std::int64_t> pts;        // per decoded frame, stream time base, display order
  std::vector<std::vector<std::uint8_t>> luma;  // Y plane per frame, width*height
  std::vector<Image> rgba;                      // decoded frames, BT.709 limited -> full RGB
};

// Throws std::runtime_error when the file cannot be demuxed or decoded. Without `keep_pixels`
// every frame is still decoded (and its pts kept) but luma and rgba stay empty: long videos.
DecodedMp4 decode_mp4(const std::filesystem::path& path, bool keep_pixels = true);

// Top-level atoms in file order: "ftyp", "moov", "mdat", ...
std::vector<std::string> top_level_atoms(const std::filesystem::path& path);

// mvhd's timescale and duration (the movie's own length), read from the bytes.
struct MovieHeader {
  std::uint64_t timescale = 0;
  std::uint64_t duration = 0;
};
MovieHeader movie_header(const std::filesystem::path& path);

// The BT.709 limited-range luma the encoder should have computed from straight RGB.
std::vector<std::uint8_t> bt709_limited_luma(const Image& image);

}  // namespace toptrace::media::testing
