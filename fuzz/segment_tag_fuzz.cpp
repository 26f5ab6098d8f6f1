// libFuzzer target: a segment's tag (the MP4 description `merge` reads from files anyone may
// have made). A tag that parses must be exactly what toptrace writes and within its bounds:
// 1 <= I <= N <= total <= kMaxSegmentTotalFrames, at least one frame, inside the animation.
// Build and run: scripts/fuzz.sh segment_tag SECONDS (docs/robustness.md).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "media/mp4_segments.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto tag = toptrace::media::parse_segment_tag(text);
  if (!tag) return 0;
  const bool ok =
      toptrace::media::format_segment_tag(*tag) == text && tag->index >= 1 &&
      tag->index <= tag->count && tag->count <= static_cast<std::size_t>(tag->total_frames) &&
      tag->total_frames <= toptrace::media::kMaxSegmentTotalFrames && tag->frames >= 1 &&
      tag->first_frame >= 0 && tag->first_frame + tag->frames <= tag->total_frames;
  if (!ok) __builtin_trap();
  return 0;
}
