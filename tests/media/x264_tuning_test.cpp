// x264 settings per frame size: the parameters chosen, and that they reach the encoder (x264
// writes its settings into the stream as an SEI message, read back here from the MP4's bytes).
#include "media/x264_tuning.hpp"

#include <gtest/gtest.h>

#include <string>

#include "media/mp4_writer.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"

namespace toptrace::media {
namespace {

using toptrace::testing::TempDir;

TEST(X264Tuning, UpTo720pThePresetDecides) {
  EXPECT_EQ(x264_params(x264_tuning_for(1280, 720), "veryfast"), "");
  EXPECT_EQ(x264_params(x264_tuning_for(640, 480), "slow"), "");
}

TEST(X264Tuning, AboveTheySliceAndCapLookaheadAndBFrames) {
  EXPECT_EQ(x264_params(x264_tuning_for(1920, 1080), "veryfast"),
            "sliced-threads=1:rc-lookahead=3:bframes=1");
  EXPECT_EQ(x264_params(x264_tuning_for(3840, 2160), "medium"),
            "sliced-threads=1:rc-lookahead=3:bframes=1");
  EXPECT_EQ(x264_params(x264_tuning_for(1282, 720), "veryfast"),
            "sliced-threads=1:rc-lookahead=3:bframes=1");
}

TEST(X264Tuning, CapsNeverRaiseWhatThePresetSets) {
  // ultrafast has no B-frames and no lookahead, superfast no lookahead: only the threads change.
  EXPECT_EQ(x264_params(x264_tuning_for(3840, 2160), "ultrafast"), "sliced-threads=1");
  EXPECT_EQ(x264_params(x264_tuning_for(1920, 1080), "superfast"), "sliced-threads=1:bframes=1");
}

std::string mp4_bytes(const std::filesystem::path& dir, int w, int h) {
  Mp4Options o;
  o.width = w;
  o.height = h;
  o.fps = {30, 1};
  const auto path = dir / ("tuning-" + std::to_string(w) + ".mp4");
  {
    Mp4Writer writer(path, o);
    for (int k = 0; k < 4; ++k) writer.write(testing::moving_disc_frame(w, h, k));
    writer.finish();
  }
  return toptrace::testing::read_file(path);
}

TEST(X264Tuning, ReachesTheEncoder) {
  TempDir dir;
  const std::string hd = mp4_bytes(dir.path(), 1920, 1080);
  EXPECT_NE(hd.find("sliced_threads=1"), std::string::npos);
  EXPECT_NE(hd.find("rc_lookahead=3"), std::string::npos);
  EXPECT_NE(hd.find("bframes=1"), std::string::npos);
  const std::string small = mp4_bytes(dir.path(), 1280, 720);
  EXPECT_NE(small.find("sliced_threads=0"), std::string::npos);
  EXPECT_NE(small.find("rc_lookahead=10"), std::string::npos);  // veryfast's own
  EXPECT_NE(small.find("bframes=3"), std::string::npos);
}

}  // namespace
}  // namespace toptrace::media
