#pragma once
// x264 settings chosen per frame size, to bound the encoder's memory (docs/performance.md).
//
// x264 holds every frame of its lookahead (rc-lookahead + B-frames; each a padded YUV frame plus
// half-size planes: ~6.6 MB at 1080p, ~26 MB at 4K) and, with frame threads, one more frame in
// flight per thread plus a sync lookahead. At veryfast and 2 threads that is ~210 MB at 1080p and
// ~740 MB at 4K. Above 1280x720 we use sliced threads (each frame split between the threads, so
// nothing extra in flight) and cap the lookahead and the B-frames: ~90 MB at 1080p, ~300 MB at 4K;
// at the same CRF the files are as large, 1.4 dB lower in PSNR (48.8 instead of 50.2 dB at 1080p).
// Up to 1280x720 the preset decides alone.
#include <cstdint>
#include <string>
#include <string_view>

namespace toptrace::media {

struct X264Tuning {
  bool sliced_threads = false;  // split each frame between the threads instead of one per thread
  int max_lookahead = -1;       // cap on rc-lookahead, frames; -1: the preset's
  int max_bframes = -1;         // cap on consecutive B-frames; -1: the preset's
};

// The tuning for frames of width x height pixels.
X264Tuning x264_tuning_for(int width, int height);

// libavcodec's "x264-params" for `tuning` under `preset` (one of x264's preset names): only the
// settings that change something, since a cap at or above the preset's own value does not;
// "" when none.
std::string x264_params(const X264Tuning& tuning, std::string_view preset);

// The most memory an MP4 of width x height frames under `preset` holds at once beyond the
// picture itself: x264 (its frames, lookahead, threads on `cores` cores), the RGBA→YUV
// conversion and the frames queued for it. An upper bound fitted to measured peaks, for
// estimating a render before it starts.
std::uint64_t x264_memory_bytes(int width, int height, std::string_view preset, int cores);

}  // namespace toptrace::media
