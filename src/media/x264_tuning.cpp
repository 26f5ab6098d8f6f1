#include "media/x264_tuning.hpp"

#include <algorithm>
#include <array>

namespace toptrace::media {
namespace {

// What each x264 preset sets for the two capped values (x264's x264_param_apply_preset,
// unchanged since 2010): B-frames 3 except ultrafast 0, veryslow 8, placebo 16; rc-lookahead
// 0 for ultrafast and superfast, then 10, 20, 30, 40, 50, 60.
struct PresetValues {
  std::string_view name;
  int bframes;
  int lookahead;
};
constexpr std::array<PresetValues, 10> kPresets = {{{"ultrafast", 0, 0},
                                                    {"superfast", 3, 0},
                                                    {"veryfast", 3, 10},
                                                    {"faster", 3, 20},
                                                    {"fast", 3, 30},
                                                    {"medium", 3, 40},
                                                    {"slow", 3, 50},
                                                    {"slower", 3, 60},
                                                    {"veryslow", 8, 60},
                                                    {"placebo", 16, 60}}};

constexpr long kPixels720p = 1280L * 720;

}  // namespace

X264Tuning x264_tuning_for(int width, int height) {
  const long pixels = static_cast<long>(width) * height;
  if (pixels <= kPixels720p) return {};
  // Measured at 1080p (docs/performance.md): x264 ~90 MB instead of ~210 MB; each further
  // lookahead frame costs ~8 MB, each B-frame ~12 MB.
  return {.sliced_threads = true, .max_lookahead = 3, .max_bframes = 1};
}

std::string x264_params(const X264Tuning& tuning, std::string_view preset) {
  const auto* found = std::find_if(kPresets.begin(), kPresets.end(),
                                   [&](const PresetValues& p) { return p.name == preset; });
  const PresetValues values = found != kPresets.end() ? *found : kPresets[2];
  std::string params;
  const auto add = [&](const std::string& item) { params += (params.empty() ? "" : ":") + item; };
  if (tuning.sliced_threads) add("sliced-threads=1");
  if (tuning.max_lookahead >= 0 && tuning.max_lookahead < values.lookahead)
    add("rc-lookahead=" + std::to_string(tuning.max_lookahead));
  if (tuning.max_bframes >= 0 && tuning.max_bframes < values.bframes)
    add("bframes=" + std::to_string(tuning.max_bframes));
  return params;
}

}  // namespace toptrace::media
