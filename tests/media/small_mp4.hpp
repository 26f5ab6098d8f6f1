#pragma once
// The small MP4 the media tests encode and compare: kSmallWidth × kSmallHeight frames of
// synthetic_frames.hpp's moving disc, at `fps`, titled like a scene.
#include <string>

#include "media/mp4_writer.hpp"

namespace toptrace::media::testing {

inline constexpr int kSmallWidth = 320, kSmallHeight = 240;

Mp4Options small_mp4_options(int fps = 30, const std::string& title = "Lagrange top: sleeping");

}  // namespace toptrace::media::testing
