#pragma once
// Every limit a scene file or a command-line flag is held to, defined once. The scene reader,
// the command line and their messages all use these (docs/scenes.md documents them).
#include <array>
#include <cstddef>
#include <limits>
#include <string_view>

namespace toptrace::options {

// An interval, in the unit the user reads the value in.
struct Range {
  double lo = 0;
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;   // lo < x instead of lo <= x
  bool hi_open = false;   // x < hi instead of x <= hi
  std::string_view unit;  // shown after the numbers: "s", "deg", "px" ("" for plain numbers)

  constexpr Range(double lo_, double hi_, bool lo_open_ = false, bool hi_open_ = false,
                  std::string_view unit_ = {})
      : lo(lo_), hi(hi_), lo_open(lo_open_), hi_open(hi_open_), unit(unit_) {}
};

// [simulation] and `toptrace simulate`.
inline constexpr Range kDuration{0, 3600, true, false, "s"};  // simulated time
inline constexpr Range kTolerance{1e-14, 1e-3};               // adaptive integrators
inline constexpr Range kStep{1e-7, 1.0, false, false, "s"};   // fixed-step integrators
inline constexpr Range kMaxStep{1e-6, 10.0, false, false, "s"};
inline constexpr double kMaxFixedSteps = 1e9;       // duration / step of a fixed-step integrator
inline constexpr double kMinSampleInterval = 1e-6;  // s, dt of `simulate`
inline constexpr double kMaxSamples = 1e7;          // duration / dt + 1
inline constexpr double kDefaultSampleInterval = 0.01;  // s, when neither dt nor --dt is given

// [render] and the command line's --size, --msaa.
inline constexpr int kMaxImageSide = 8192;  // px, width and height (even, ≥ 2)
inline constexpr std::array<int, 4> kMsaaSamples = {1, 2, 4, 8};

// [animation] and the command line's --fps, --speed, --duration, --length.
inline constexpr Range kFps{0, 240, true, false};
inline constexpr Range kLength{0, 36000, true, false, "s"};  // video seconds
// A length · fps this close to a whole number of frames is that number (6.033333 s at 30 fps:
// 181 frames); farther, it is refused.
inline constexpr double kWholeFrameTolerance = 1e-3;
inline constexpr Range kSpeed{0, 1000, true, false};  // simulated s per video s
inline constexpr double kMaxVideoFrames = 1e6;        // fps · duration / speed + 1
inline constexpr Range kOrbit{-360, 360, false, false, "deg/s"};
inline constexpr int kMinCrf = 0, kMaxCrf = 51;                // x264 constant rate factor
inline constexpr Range kShutter{0, 360, false, false, "deg"};  // of the frame interval
inline constexpr std::size_t kMaxPlotStrips = 4;               // [animation].plot, --plot

// [view]: what the camera keeps in view and how big things may be drawn.
inline constexpr double kMaxViewExtent = 2;   // world units (the trace sphere has radius 1)
inline constexpr int kMaxConeColors = 8;      // [view.style].cone_colors
inline constexpr int kMaxConeSectors = 64;    // [view.style].cone_sectors
inline constexpr double kMaxPixelSize = 200;  // px, line widths and label sizes

}  // namespace toptrace::options
