// The production MP4 reader (media::first_middle_last_frames) against what was encoded and
// against the test prober's own decode; truncated and corrupt files are refused by name.
#include "media/mp4_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "media/mp4_writer.hpp"
#include "mp4_probe.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::media {
namespace {

using testing::moving_disc_frame;
using toptrace::testing::read_file;
using toptrace::testing::TempDir;

constexpr int kReaderW = 160, kReaderH = 120;

void encode_frames(const std::filesystem::path& path, int frames) {
  Mp4Options o;
  o.width = kReaderW;
  o.height = kReaderH;
  o.fps = {10, 1};
  Mp4Writer writer(path, o);
  for (int k = 0; k < frames; ++k) writer.write(moving_disc_frame(kReaderW, kReaderH, k));
  writer.finish();
}

std::string reader_error_of(const std::filesystem::path& path) {
  try {
    first_middle_last_frames(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Mp4Reader, GivesTheFirstMiddleAndLastFrameAsEncoded) {
  const TempDir dir;
  encode_frames(dir / "v.mp4", 9);
  const std::vector<VideoFrame> frames = first_middle_last_frames(dir / "v.mp4");
  ASSERT_EQ(frames.size(), 3u);
  const testing::DecodedMp4 probe = testing::decode_mp4(dir / "v.mp4");
  ASSERT_EQ(probe.rgba.size(), 9u);
  const std::int64_t expected[] = {0, 4, 8};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(frames[i].index, expected[i]);
    ASSERT_EQ(frames[i].image.width, kReaderW);
    ASSERT_EQ(frames[i].image.height, kReaderH);
    // The same pixels as the prober's independent decode (same conversion), and close to the
    // frame that was encoded (H.264 at crf 18: PSNR well above 30 dB on every channel).
    EXPECT_EQ(frames[i].image.rgba, probe.rgba[expected[i]].rgba);
    const Image source = moving_disc_frame(kReaderW, kReaderH, static_cast<int>(expected[i]));
    for (int c = 0; c < 3; ++c)
      EXPECT_GT(testing::psnr(frames[i].image.rgba.data() + c, source.rgba.data() + c,
                              static_cast<std::size_t>(kReaderW) * kReaderH, 4),
                30.0)
          << "channel " << c;
    EXPECT_EQ(frames[i].image.pixel(0, 0)[3], 255);
  }
}

// 61 frames at 10 fps with a keyframe every 2 s (20 frames) and B-frames: the middle and last
// frames are decoded after seeking to the keyframes before them, and are the frames a decode
// of every frame in order gives.
TEST(Mp4Reader, SeekingGivesTheFramesADecodeInOrderGives) {
  const TempDir dir;
  encode_frames(dir / "long.mp4", 61);
  const std::vector<VideoFrame> seek = first_middle_last_frames(dir / "long.mp4");
  const std::vector<VideoFrame> in_order =
      first_middle_last_frames(dir / "long.mp4", FrameAccess::InOrder);
  const testing::DecodedMp4 probe = testing::decode_mp4(dir / "long.mp4");
  ASSERT_EQ(probe.rgba.size(), 61u);
  ASSERT_EQ(seek.size(), 3u);
  ASSERT_EQ(in_order.size(), 3u);
  const std::int64_t expected[] = {0, 30, 60};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(expected[i]);
    EXPECT_EQ(seek[i].index, expected[i]);
    EXPECT_EQ(in_order[i].index, expected[i]);
    EXPECT_EQ(seek[i].image.rgba, probe.rgba[expected[i]].rgba);
    EXPECT_EQ(in_order[i].image.rgba, probe.rgba[expected[i]].rgba);
  }
  // Neighbouring frames differ (the disc moves), so the index is not off by one.
  EXPECT_NE(probe.rgba[30].rgba, probe.rgba[29].rgba);
  EXPECT_NE(probe.rgba[30].rgba, probe.rgba[31].rgba);
}

TEST(Mp4Reader, ShortVideosGiveEachFrameOnce) {
  const TempDir dir;
  encode_frames(dir / "one.mp4", 1);
  encode_frames(dir / "two.mp4", 2);
  const auto one = first_middle_last_frames(dir / "one.mp4");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].index, 0);
  const auto two = first_middle_last_frames(dir / "two.mp4");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].index, 0);
  EXPECT_EQ(two[1].index, 1);
}

TEST(Mp4Reader, RefusesTruncatedAndCorruptFilesByName) {
  const TempDir dir;
  encode_frames(dir / "v.mp4", 30);
  const std::string bytes = read_file(dir / "v.mp4");
  // +faststart: the index (moov) comes first, so a cut file still lists all 30 frames. Cut
  // inside a packet, that frame does not decode; cut between packets, too few frames do.
  for (const double kept : {0.5, 0.7, 0.9, 0.999}) {
    std::ofstream(dir / "cut.mp4", std::ios::binary)
        << bytes.substr(0, static_cast<std::size_t>(kept * static_cast<double>(bytes.size())));
    const std::string cut = reader_error_of(dir / "cut.mp4");
    EXPECT_EQ(cut.rfind((dir / "cut.mp4").string() + ": truncated or corrupt: ", 0), 0u) << cut;
    EXPECT_NE(cut.find(" 30 "), std::string::npos) << cut;
  }
  std::ofstream(dir / "head.mp4", std::ios::binary) << bytes.substr(0, 100);
  EXPECT_EQ(reader_error_of(dir / "head.mp4").rfind((dir / "head.mp4").string() + ": ", 0), 0u)
      << reader_error_of(dir / "head.mp4");
  dir.write("text.mp4", "not a video at all");
  EXPECT_EQ(
      reader_error_of(dir / "text.mp4").rfind((dir / "text.mp4").string() + ": cannot open", 0), 0u)
      << reader_error_of(dir / "text.mp4");
  EXPECT_NE(reader_error_of(dir / "absent.mp4").find("absent.mp4: cannot open the video"),
            std::string::npos);
}

}  // namespace
}  // namespace toptrace::media
