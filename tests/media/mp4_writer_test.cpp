// Mp4Writer: decoded back with libavformat/libavcodec, independently of the writer.
#include "media/mp4_writer.hpp"

#include <gtest/gtest.h>

#include "file_size_limit.hpp"
#include "mp4_probe.hpp"
#include "small_mp4.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"
#include "toptrace/version.hpp"
#include "util/error.hpp"

namespace toptrace::media {
namespace {

using testing::moving_disc_frame;
using toptrace::testing::TempDir;

constexpr int kWriterW = testing::kSmallWidth, kWriterH = testing::kSmallHeight;

void encode_moving_disc(const std::filesystem::path& path, const Mp4Options& o, int frames) {
  Mp4Writer writer(path, o);
  for (int k = 0; k < frames; ++k) writer.write(moving_disc_frame(o.width, o.height, k));
  writer.finish();
}

TEST(Mp4Writer, DecodesBackAsH264Yuv420pWithEveryFrameAndTheTitle) {
  TempDir dir;
  const auto path = dir / "out.mp4";
  encode_moving_disc(path, testing::small_mp4_options(), 45);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.mp4"});  // no temporary left

  const auto mp4 = testing::decode_mp4(path);
  EXPECT_EQ(mp4.codec, "h264");
  EXPECT_EQ(mp4.pix_fmt, "yuv420p");
  EXPECT_EQ(mp4.width, kWriterW);
  EXPECT_EQ(mp4.height, kWriterH);
  EXPECT_EQ(mp4.color_space, "bt709");
  EXPECT_EQ(mp4.color_primaries, "bt709");
  EXPECT_EQ(mp4.color_trc, "bt709");
  EXPECT_EQ(mp4.color_range, "tv");  // limited range
  EXPECT_EQ(mp4.stream_nb_frames, 45);
  ASSERT_EQ(mp4.luma.size(), 45u);
  EXPECT_EQ(mp4.title, "Lagrange top: sleeping");
  EXPECT_EQ(mp4.comment, std::string("toptrace ") + kVersion);
  // Frames come out in order with pts k/30 s.
  for (std::size_t k = 0; k < mp4.pts.size(); ++k) {
    EXPECT_EQ(mp4.pts[k] * mp4.stream_tb_num * 30, static_cast<std::int64_t>(k) * mp4.stream_tb_den)
        << "frame " << k;
  }
}

TEST(Mp4Writer, DurationIsExactlyFramesOverFps) {
  TempDir dir;
  const auto path = dir / "out.mp4";
  encode_moving_disc(path, testing::small_mp4_options(), 45);  // 45 / 30 = 1.5 s
  const auto mp4 = testing::decode_mp4(path);
  // Stream: duration * tb == 45/30 exactly, in integers.
  EXPECT_EQ(mp4.stream_duration * mp4.stream_tb_num * 30, 45LL * mp4.stream_tb_den);
  EXPECT_EQ(mp4.format_duration_us, 1'500'000);
  const auto mvhd = testing::movie_header(path);  // the container's own length
  EXPECT_EQ(mvhd.duration * 30, 45 * mvhd.timescale);
}

TEST(Mp4Writer, NtscRateKeepsExactRationalDuration) {
  TempDir dir;
  const auto path = dir / "ntsc.mp4";
  Mp4Options o = testing::small_mp4_options();
  o.fps = {30000, 1001};
  encode_moving_disc(path, o, 10);  // 10 * 1001 / 30000 s
  const auto mp4 = testing::decode_mp4(path);
  EXPECT_EQ(mp4.luma.size(), 10u);
  EXPECT_EQ(mp4.stream_duration * mp4.stream_tb_num * 30000, 10LL * 1001 * mp4.stream_tb_den);
  const auto mvhd = testing::movie_header(path);
  EXPECT_EQ(mvhd.duration * 30000, 10ULL * 1001 * mvhd.timescale);
}

TEST(Mp4Writer, MoovAtomPrecedesMdat) {
  TempDir dir;
  const auto path = dir / "out.mp4";
  encode_moving_disc(path, testing::small_mp4_options(), 20);
  const auto atoms = testing::top_level_atoms(path);
  const auto moov = std::find(atoms.begin(), atoms.end(), "moov");
  const auto mdat = std::find(atoms.begin(), atoms.end(), "mdat");
  ASSERT_NE(moov, atoms.end());
  ASSERT_NE(mdat, atoms.end());
  EXPECT_LT(moov - atoms.begin(), mdat - atoms.begin());
  EXPECT_EQ(atoms.front(), "ftyp");
}

TEST(Mp4Writer, EveryDecodedFrameMatchesItsSourceAbove35dB) {
  TempDir dir;
  const auto path = dir / "out.mp4";
  constexpr int kFrames = 30;
  encode_moving_disc(path, testing::small_mp4_options(), kFrames);
  const auto mp4 = testing::decode_mp4(path);
  ASSERT_EQ(mp4.luma.size(), static_cast<std::size_t>(kFrames));
  double worst_luma = 1e9, worst_rgb = 1e9;
  for (int k = 0; k < kFrames; ++k) {
    const Image source = moving_disc_frame(kWriterW, kWriterH, k);
    const auto expected_luma = testing::bt709_limited_luma(source);
    const double luma =
        testing::psnr(expected_luma.data(), mp4.luma[k].data(), expected_luma.size(), 1);
    double rgb = 1e9;
    for (int c = 0; c < 3; ++c) {
      rgb = std::min(rgb, testing::psnr(source.rgba.data() + c, mp4.rgba[k].rgba.data() + c,
                                        source.rgba.size() / 4, 4));
    }
    EXPECT_GE(luma, 35.0) << "frame " << k;
    EXPECT_GE(rgb, 35.0) << "frame " << k << " (worst RGB channel)";
    // The frame is k, not a neighbour: its own source fits clearly better than frame k+1's.
    const auto next_luma =
        testing::bt709_limited_luma(moving_disc_frame(kWriterW, kWriterH, k + 1));
    EXPECT_GT(luma, testing::psnr(next_luma.data(), mp4.luma[k].data(), next_luma.size(), 1) + 3)
        << "frame " << k;
    worst_luma = std::min(worst_luma, luma);
    worst_rgb = std::min(worst_rgb, rgb);
  }
  RecordProperty("worst_luma_psnr_db", std::to_string(worst_luma));
  RecordProperty("worst_rgb_psnr_db", std::to_string(worst_rgb));
  std::printf("worst PSNR over %d frames: luma %.2f dB, RGB channel %.2f dB\n", kFrames, worst_luma,
              worst_rgb);
}

TEST(Mp4Writer, TwoEncodesOfTheSameFramesAreByteIdentical) {
  TempDir dir;
  encode_moving_disc(dir / "a.mp4", testing::small_mp4_options(), 40);
  encode_moving_disc(dir / "b.mp4", testing::small_mp4_options(), 40);
  const std::string a = toptrace::testing::read_file(dir / "a.mp4"),
                    b = toptrace::testing::read_file(dir / "b.mp4");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "sizes " << a.size() << " and " << b.size();
}

TEST(Mp4Writer, OddSizeIsRefusedNamingTheSizeAndCreatesNothing) {
  TempDir dir;
  Mp4Options o = testing::small_mp4_options();
  o.width = 321;
  try {
    Mp4Writer writer(dir / "odd.mp4", o);
    FAIL() << "odd width accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("odd.mp4"), std::string::npos) << message;
    EXPECT_NE(message.find("even width and height, got 321x240"), std::string::npos) << message;
    EXPECT_NE(message.find("322x240"), std::string::npos) << message;
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Mp4Writer, BadOptionsAreInputErrors) {
  TempDir dir;
  Mp4Options o = testing::small_mp4_options();
  o.preset = "warp";
  EXPECT_THROW(Mp4Writer(dir / "x.mp4", o), InputError);
  o = testing::small_mp4_options();
  o.crf = 52;
  EXPECT_THROW(Mp4Writer(dir / "x.mp4", o), InputError);
  o = testing::small_mp4_options();
  o.fps = {0, 1};
  EXPECT_THROW(Mp4Writer(dir / "x.mp4", o), InputError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Mp4Writer, FrameOfTheWrongSizeIsAnInputErrorAndLeavesNothing) {
  TempDir dir;
  Mp4Writer writer(dir / "out.mp4", testing::small_mp4_options());
  writer.write(moving_disc_frame(kWriterW, kWriterH, 0));
  try {
    writer.write(moving_disc_frame(kWriterW, kWriterH + 2, 1));
    FAIL() << "wrong size accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1 is 320x242, expected 320x240"), std::string::npos)
        << e.what();
  }
  writer.abort();
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Mp4Writer, AbortLeavesNeitherFileNorTemporary) {
  TempDir dir;
  Mp4Writer writer(dir / "out.mp4", testing::small_mp4_options());
  for (int k = 0; k < 10; ++k) writer.write(moving_disc_frame(kWriterW, kWriterH, k));
  EXPECT_EQ(dir.entries().size(), 1u);  // the temporary exists while writing
  EXPECT_NE(dir.entries().front(), "out.mp4");
  writer.abort();
  EXPECT_TRUE(dir.entries().empty());
  EXPECT_THROW(writer.write(moving_disc_frame(kWriterW, kWriterH, 10)), RuntimeError);
}

TEST(Mp4Writer, DestructorWithoutFinishLeavesNothing) {
  TempDir dir;
  {
    Mp4Writer writer(dir / "out.mp4", testing::small_mp4_options());
    for (int k = 0; k < 10; ++k) writer.write(moving_disc_frame(kWriterW, kWriterH, k));
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Mp4Writer, MissingFolderIsAnInputErrorNamingIt) {
  TempDir dir;
  const auto path = dir / "no-such-folder" / "out.mp4";
  try {
    Mp4Writer writer(path, testing::small_mp4_options());
    FAIL() << "opened a file in a missing folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir.entries().empty());
}

using testing::FileSizeLimit;

TEST(Mp4Writer, WriteErrorNamesThePathAndLeavesNothing) {
  TempDir dir;
  const auto path = dir / "full.mp4";
  std::string message;
  {
    FileSizeLimit limit(64 * 1024);
    try {
      Mp4Options o = testing::small_mp4_options();
      o.crf = 0;  // lossless: ~100 kB per frame, past the limit within a few frames
      Mp4Writer writer(path, o);
      for (int k = 0; k < 300; ++k)
        writer.write(testing::with_unit_noise(moving_disc_frame(kWriterW, kWriterH, k), k));
      writer.finish();
    } catch (const RuntimeError& e) {
      message = e.what();
    }
  }
  ASSERT_FALSE(message.empty()) << "no error although the file could not grow past 64 kB";
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Mp4Writer, ErrorAtTrailerTimeLeavesNothing) {
  // Small frames stay in avio's buffer until the trailer (and the faststart rewrite) run.
  TempDir dir;
  const auto path = dir / "late.mp4";
  Mp4Writer writer(path, testing::small_mp4_options());
  for (int k = 0; k < 60; ++k) writer.write(moving_disc_frame(kWriterW, kWriterH, k));
  std::string message;
  {
    FileSizeLimit limit(8 * 1024);
    try {
      writer.finish();
    } catch (const RuntimeError& e) {
      message = e.what();
    }
  }
  ASSERT_FALSE(message.empty());
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace toptrace::media
