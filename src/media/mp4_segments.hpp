#pragma once
// Long animations in segments: which frames segment I of N holds, the tag each segment MP4
// carries, and joining the segments into one MP4 by remuxing (no re-encode).
//
// A segment is a run of whole GOPs, and Mp4Writer encodes every GOP with a fresh encoder, so the
// joined file holds the very packets a single render writes: it decodes to the same frames.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace toptrace::media {

// Frames [first, end) of an animation.
struct FrameRange {
  std::int64_t first = 0;
  std::int64_t end = 0;
};

// The frames of segment `index` (1-based) of `count` for an animation of `total` frames in GOPs
// of `gop` frames: the GOPs are dealt out as evenly as whole GOPs allow. InputError (naming
// --segment) when there are fewer GOPs than segments.
FrameRange segment_frames(std::int64_t total, int gop, std::size_t index, std::size_t count);

// What a segment MP4 says about itself (its MP4 description): which segment of which render.
struct SegmentTag {
  std::size_t index = 1;  // I, 1-based
  std::size_t count = 1;  // N
  std::int64_t first_frame = 0;
  std::int64_t frames = 0;        // in this segment
  std::int64_t total_frames = 0;  // of the whole animation
  std::string render;             // identifies the render (scene and options): segments of
                                  // different renders are never joined
};

// The most frames a tag may claim for a whole animation (options::kMaxVideoFrames, checked
// where both are seen): a tag is read from a file anyone may have made.
inline constexpr std::int64_t kMaxSegmentTotalFrames = 1'000'000;

// "toptrace segment 2/4 frames 60+60 of 240 render 3fa9..." (one line, no spaces in `render`).
std::string format_segment_tag(const SegmentTag& tag);
// The tag, or nothing when `text` is not one: exactly the form format_segment_tag() writes,
// 1 <= I <= N <= the total frames <= kMaxSegmentTotalFrames, at least one frame, the frames
// inside the animation, `render` 1 to 64 lowercase hex digits.
std::optional<SegmentTag> parse_segment_tag(std::string_view text);

// What a segment file holds, checked against its tag: InputError naming the file when it is
// not a toptrace segment, its tag differs from `expected` (when given), or it is not whole: its
// packets are fewer or more than the tag's frames, one is cut short or lies past the end of the
// file, the first is no key frame, or their times are not frames 0 ... n-1 of one frame rate.
struct SegmentFile {
  SegmentTag tag;
  int frame_rate_num = 0;  // frames ...
  int frame_rate_den = 1;  // ... per this many seconds, from the packets' durations
};
SegmentFile verify_segment(const std::filesystem::path& path,
                           const std::optional<SegmentTag>& expected = std::nullopt);

struct MergeResult {
  std::size_t segments = 0;
  std::int64_t frames = 0;
  double seconds = 0;  // the joined video's duration
};

// Joins the segment MP4s (in any order: each says which it is) into `output`, written atomically
// (temporary + rename, +faststart). Before any work, InputError naming the file for an output
// that is a folder, lies in a folder that does not exist or is one of the segments, a file that
// is not a segment or not whole (verify_segment), a segment of another render, a duplicate or
// missing segment, or different video parameters; RuntimeError when libav fails, with the
// reason (a full disk); Interrupted on SIGINT/SIGTERM (nothing at `output`). The output keeps
// the first segment's title and comment.
MergeResult merge_segments(const std::filesystem::path& output,
                           const std::vector<std::filesystem::path>& segments);

}  // namespace toptrace::media
