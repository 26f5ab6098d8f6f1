// Segments: GOP-aligned frame ranges, segment tags, and merge_segments() against a video written
// whole, both decoded back independently (mp4_probe).
#include "media/mp4_segments.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "media/mp4_writer.hpp"
#include "mp4_probe.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::media {
namespace {

namespace fs = std::filesystem;
using testing::moving_disc_frame;
using toptrace::testing::TempDir;

constexpr int kSegmentW = 96, kSegmentH = 64, kGop = 10,
              kFrames = 47;  // 5 GOPs, the last one short

std::string error_thrown_by(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

Mp4Options options_for(const std::string& description = "") {
  Mp4Options o;
  o.width = kSegmentW;
  o.height = kSegmentH;
  o.fps = {30, 1};
  o.gop_frames = kGop;
  o.title = "segments";
  o.description = description;
  return o;
}

// Frames [first, end) of the synthetic animation.
void encode_range(const fs::path& path, const Mp4Options& o, std::int64_t first, std::int64_t end) {
  Mp4Writer writer(path, o);
  for (std::int64_t k = first; k < end; ++k)
    writer.write(moving_disc_frame(kSegmentW, kSegmentH, static_cast<int>(k)));
  writer.finish();
}

// Segment i of n of the synthetic animation, tagged as render `render`.
fs::path segment(const TempDir& dir, std::size_t i, std::size_t n,
                 const std::string& render = "abc123") {
  const FrameRange r = segment_frames(kFrames, kGop, i, n);
  const fs::path path = dir.path() / ("seg" + std::to_string(i) + ".mp4");
  encode_range(path,
               options_for(format_segment_tag({i, n, r.first, r.end - r.first, kFrames, render})),
               r.first, r.end);
  return path;
}

TEST(SegmentFrames, CoverEveryFrameOnceStartingOnGopBoundaries) {
  for (std::size_t n = 1; n <= 5; ++n) {
    std::int64_t next = 0;
    for (std::size_t i = 1; i <= n; ++i) {
      const FrameRange r = segment_frames(kFrames, kGop, i, n);
      EXPECT_EQ(r.first, next) << i << "/" << n;
      EXPECT_EQ(r.first % kGop, 0) << i << "/" << n;
      EXPECT_GT(r.end, r.first) << i << "/" << n;
      next = r.end;
    }
    EXPECT_EQ(next, kFrames) << n;
  }
  // Balanced to a GOP: 5 GOPs in 2 segments are 2 + 3.
  EXPECT_EQ(segment_frames(kFrames, kGop, 1, 2).end, 20);
}

TEST(SegmentFrames, MoreSegmentsThanGopsAreRefused) {
  const std::string e = error_thrown_by([] { segment_frames(kFrames, kGop, 1, 6); });
  EXPECT_NE(e.find("--segment: found 6 segments, but the animation's 47 frames make only 5 GOPs "
                   "of 10 frames"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("use at most 5 segments"), std::string::npos) << e;
}

TEST(SegmentTag, RoundTripsAndRefusesOtherText) {
  const SegmentTag t{2, 4, 60, 60, 240, "3fa9c0"};
  const std::string text = format_segment_tag(t);
  EXPECT_EQ(text, "toptrace segment 2/4 frames 60+60 of 240 render 3fa9c0");
  const auto back = parse_segment_tag(text);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->index, 2u);
  EXPECT_EQ(back->count, 4u);
  EXPECT_EQ(back->first_frame, 60);
  EXPECT_EQ(back->frames, 60);
  EXPECT_EQ(back->total_frames, 240);
  EXPECT_EQ(back->render, "3fa9c0");
  for (const char* bad : {"", "toptrace 0.1", "toptrace segment 5/4 frames 0+1 of 2 render ab",
                          "toptrace segment 1/4 frames 0+0 of 2 render ab",
                          "toptrace segment 1/4 frames 3+1 of 2 render ab",
                          "toptrace segment 1/4 frames 0+1 of 2 render AB"})
    EXPECT_FALSE(parse_segment_tag(bad).has_value()) << bad;
}

TEST(SegmentTag, ForgedCountsAreRefusedBeforeAnythingIsMadeOfThem) {
  // A tag is read from a file anyone can make: 10^12 segments, more segments than frames, a
  // total over the animation limit, frames whose sum overflows.
  for (const char* forged : {
           "toptrace segment 1/1000000000000 frames 0+1 of 1000000000000 render ab",
           "toptrace segment 2/5 frames 1+1 of 4 render ab",
           "toptrace segment 1/1 frames 0+1000001 of 1000001 render ab",
           "toptrace segment 1/1 frames 9223372036854775807+9223372036854775807 of 3 render ab",
           "toptrace segment 1/1 frames -1+2 of 3 render ab",
           "toptrace segment 18446744073709551615/1 frames 0+1 of 3 render ab",
       })
    EXPECT_FALSE(parse_segment_tag(forged).has_value()) << forged;
  EXPECT_TRUE(parse_segment_tag("toptrace segment 1/1 frames 0+1000000 of 1000000 render ab"));
  static_assert(kMaxSegmentTotalFrames == 1'000'000);
}

TEST(VerifySegment, AWholeSegmentPassesAndOneCutShortIsNamed) {
  const TempDir dir("segments-verify");
  const fs::path s2 = segment(dir, 2, 3);
  const SegmentFile f = verify_segment(s2);
  EXPECT_EQ(f.tag.index, 2u);
  EXPECT_EQ(f.frame_rate_num, 30);
  EXPECT_EQ(f.frame_rate_den, 1);
  const FrameRange r = segment_frames(kFrames, kGop, 2, 3);
  EXPECT_NO_THROW(
      verify_segment(s2, SegmentTag{2, 3, r.first, r.end - r.first, kFrames, "abc123"}));
  EXPECT_NE(error_thrown_by([&] {
              verify_segment(s2, SegmentTag{2, 3, r.first, r.end - r.first, kFrames, "abc124"});
            }).find("its tag reads"),
            std::string::npos);
  // The same file with its last bytes cut off: the moov (in front) lists every frame, the data
  // of the last ones is gone.
  const std::string bytes = toptrace::testing::read_file(s2);
  for (const std::size_t cut : {std::size_t{1}, std::size_t{200}, bytes.size() / 3}) {
    const fs::path short_one = dir.write("short.mp4", bytes.substr(0, bytes.size() - cut));
    const std::string e = error_thrown_by([&] { verify_segment(short_one); });
    EXPECT_NE(e.find(short_one.string() + ": segment 2/3 is not whole"), std::string::npos)
        << cut << ": " << e;
  }
  // A segment whose tag claims more frames than it holds.
  const fs::path liar = dir.path() / "liar.mp4";
  encode_range(liar, options_for(format_segment_tag({2, 3, r.first, r.end - r.first, kFrames, "ab"})),
         r.first, r.end - 1);
  const std::string e = error_thrown_by([&] { verify_segment(liar); });
  EXPECT_NE(e.find("is not whole: its index lists " + std::to_string(r.end - r.first - 1) +
                   " frames (its tag says " + std::to_string(r.end - r.first) + " frames"),
            std::string::npos)
      << e;
}

TEST(MergeSegments, ASegmentCutShortIsRefusedByNameWritingNothing) {
  const TempDir dir("segments-cut");
  const fs::path s1 = segment(dir, 1, 2), s2 = segment(dir, 2, 2);
  const std::string bytes = toptrace::testing::read_file(s2);
  dir.write("seg2.mp4", bytes.substr(0, bytes.size() - 64));
  const fs::path out = dir.path() / "out.mp4";
  const std::string e = error_thrown_by([&] { merge_segments(out, {s1, s2}); });
  EXPECT_NE(e.find(s2.string() + ": segment 2/2 is not whole"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(out));
}

TEST(MergeSegments, DecodesToTheFramesOfTheVideoWrittenWhole) {
  const TempDir dir("segments");
  encode_range(dir.path() / "whole.mp4", options_for(), 0, kFrames);
  std::vector<fs::path> parts;
  for (std::size_t i = 1; i <= 3; ++i) parts.push_back(segment(dir, i, 3));
  std::reverse(parts.begin(), parts.end());  // any order: each segment says which it is
  const MergeResult r = merge_segments(dir.path() / "merged.mp4", parts);
  EXPECT_EQ(r.segments, 3u);
  EXPECT_EQ(r.frames, kFrames);
  EXPECT_DOUBLE_EQ(r.seconds, kFrames / 30.0);

  const testing::DecodedMp4 whole = testing::decode_mp4(dir.path() / "whole.mp4");
  const testing::DecodedMp4 merged = testing::decode_mp4(dir.path() / "merged.mp4");
  ASSERT_EQ(merged.rgba.size(), static_cast<std::size_t>(kFrames));
  ASSERT_EQ(whole.rgba.size(), merged.rgba.size());
  for (std::size_t k = 0; k < whole.rgba.size(); ++k)
    EXPECT_EQ(whole.rgba[k].rgba, merged.rgba[k].rgba) << "frame " << k;
  EXPECT_EQ(merged.pts, whole.pts);
  EXPECT_EQ(merged.stream_nb_frames, kFrames);
  EXPECT_EQ(merged.title, "segments");
  const testing::MovieHeader a = testing::movie_header(dir.path() / "whole.mp4");
  const testing::MovieHeader b = testing::movie_header(dir.path() / "merged.mp4");
  EXPECT_EQ(a.timescale, b.timescale);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(testing::top_level_atoms(dir.path() / "merged.mp4").at(1), "moov");  // +faststart
}

TEST(MergeSegments, EveryGopStartsOnAKeyFrameOfItsOwn) {
  // A GOP encoded after others gives the same frames as one encoded first: what segments rely on.
  const TempDir dir("gops");
  encode_range(dir.path() / "whole.mp4", options_for(), 0, kFrames);
  encode_range(dir.path() / "tail.mp4", options_for(), 2 * kGop, kFrames);
  const auto whole = testing::decode_mp4(dir.path() / "whole.mp4");
  const auto tail = testing::decode_mp4(dir.path() / "tail.mp4");
  ASSERT_EQ(tail.rgba.size(), static_cast<std::size_t>(kFrames - 2 * kGop));
  for (std::size_t k = 0; k < tail.rgba.size(); ++k)
    EXPECT_EQ(tail.rgba[k].rgba, whole.rgba[k + 2 * kGop].rgba) << "frame " << k + 2 * kGop;
}

TEST(MergeSegments, RefusesIncompleteForeignAndUntaggedSetsWritingNothing) {
  const TempDir dir("segments-bad");
  const fs::path s1 = segment(dir, 1, 3), s2 = segment(dir, 2, 3), s3 = segment(dir, 3, 3);
  const fs::path out = dir.path() / "out.mp4";
  auto refused = [&](const std::vector<fs::path>& parts) {
    return error_thrown_by([&] { merge_segments(out, parts); });
  };
  std::string e = refused({s1, s3});
  EXPECT_NE(e.find("missing segment 2/3 of render abc123"), std::string::npos) << e;
  e = refused({s1, s2, s2, s3});
  EXPECT_NE(e.find("segment 2/3 is given twice"), std::string::npos) << e;

  const TempDir other("segments-other");
  const fs::path foreign = segment(other, 2, 3, "fff000");
  e = refused({s1, foreign, s3});
  EXPECT_NE(e.find(foreign.string() + ": segment 2/3 of render fff000"), std::string::npos) << e;
  EXPECT_NE(e.find("segments of different renders cannot be joined"), std::string::npos) << e;

  encode_range(dir.path() / "plain.mp4", options_for(), 0, 5);
  e = refused({s1, dir.path() / "plain.mp4"});
  EXPECT_NE(e.find("plain.mp4: not a toptrace segment (no segment tag"), std::string::npos) << e;

  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find("out.mp4"), std::string::npos)
        << "left behind: " << entry.path();
}

}  // namespace
}  // namespace toptrace::media
