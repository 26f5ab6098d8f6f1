#include "media/x264_tuning.hpp"

#include <algorithm>
#include <array>

namespace toptrace::media {
namespace {

// What each x264 preset sets for the two capped values (x264's x264_param_apply_preset,
// unchanged since 2010): B-frames 3 except ultrafast 0, veryslow 8, placebo 16; rc-lookahead
// 0 for ultrafast and superfast, then 10, 20, 30, 40, 50, 60; references 1, 1, 1, 2, 2, 3, 5,
// 8, 16, 16.
struct PresetValues {
  std::string_view name;
  int bframes;
  int lookahead;
  int refs;  // reference frames (x264's i_frame_reference for the preset)
};
constexpr std::array<PresetValues, 10> kPresets = {{{"ultrafast", 0, 0, 1},
                                                    {"superfast", 3, 0, 1},
                                                    {"veryfast", 3, 10, 1},
                                                    {"faster", 3, 20, 2},
                                                    {"fast", 3, 30, 2},
                                                    {"medium", 3, 40, 3},
                                                    {"slow", 3, 50, 5},
                                                    {"slower", 3, 60, 8},
                                                    {"veryslow", 8, 60, 16},
                                                    {"placebo", 16, 60, 16}}};

constexpr long kPixels720p = 1280L * 720;

PresetValues preset_values(std::string_view preset) {
  const auto* found = std::find_if(kPresets.begin(), kPresets.end(),
                                   [&](const PresetValues& p) { return p.name == preset; });
  return found != kPresets.end() ? *found : kPresets[2];
}

}  // namespace

X264Tuning x264_tuning_for(int width, int height) {
  const long pixels = static_cast<long>(width) * height;
  if (pixels <= kPixels720p) return {};
  // Measured at 1080p (docs/performance.md): x264 ~90 MB instead of ~210 MB; each further
  // lookahead frame costs ~8 MB, each B-frame ~12 MB.
  return {.sliced_threads = true, .max_lookahead = 3, .max_bframes = 1};
}

std::string x264_params(const X264Tuning& tuning, std::string_view preset) {
  const PresetValues values = preset_values(preset);
  std::string params;
  const auto add = [&](const std::string& item) { params += (params.empty() ? "" : ":") + item; };
  if (tuning.sliced_threads) add("sliced-threads=1");
  if (tuning.max_lookahead >= 0 && tuning.max_lookahead < values.lookahead)
    add("rc-lookahead=" + std::to_string(tuning.max_lookahead));
  if (tuning.max_bframes >= 0 && tuning.max_bframes < values.bframes)
    add("bframes=" + std::to_string(tuning.max_bframes));
  return params;
}

std::uint64_t x264_memory_bytes(int width, int height, std::string_view preset, int cores) {
  const X264Tuning tuning = x264_tuning_for(width, height);
  const PresetValues v = preset_values(preset);
  const auto capped = [](int value, int cap) { return cap >= 0 ? std::min(value, cap) : value; };
  const int lookahead =
      capped(v.lookahead, tuning.max_lookahead) + capped(v.bframes, tuning.max_bframes);
  // Fitted to peaks measured at 640x360 .. 3840x2160 for five presets (docs/performance.md,
  // bench/memory_model.sh), bytes a pixel. Up to 720p x264 runs 3/2 frame threads a core, each
  // with a frame in flight: a full frame (padded YUV, half-pel planes) ~7.7 a pixel for each
  // reference, thread and 2 more, a lookahead frame ~2.9, the lookahead's buffers ~35. Above,
  // sliced threads share one frame: ~8.5 for each reference, 25 for the lookahead, 14 besides;
  // 35 MB (60 MB with sliced threads) besides, and 15% on top.
  double per_pixel = 0;
  if (tuning.sliced_threads) {
    per_pixel = 14 + 8.5 * v.refs + (lookahead > 0 ? 25.0 : 0.0);
  } else {
    const int in_flight = std::max(1, cores * 3 / 2);
    per_pixel = 7.7 * (v.refs + in_flight + 2) + 2.9 * lookahead + (lookahead > 0 ? 35.0 : 0.0);
  }
  const double pixels = static_cast<double>(width) * height;
  return static_cast<std::uint64_t>(
      1.15 * ((tuning.sliced_threads ? 60e6 : 35e6) + per_pixel * pixels));  // 15% spare
}

}  // namespace toptrace::media
