#pragma once
// What a scene asks to be drawn and written: the view, the renderer's settings, the animation
// and the list of outputs ([view…], [render], [animation], [[output]] in the scene file).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/render_options.hpp"
#include "viz/view_options.hpp"

namespace toptrace::scene {

// Documented limits of the rendering sections (docs/scenes.md); the parser refuses values beyond.
inline constexpr int kMaxImageSide = 8192;       // px, [render].size and [[output]].size
inline constexpr double kMaxFps = 240;           // [animation].fps
inline constexpr double kMaxSpeed = 1000;        // [animation].speed, simulated s per video s
inline constexpr double kMaxVideoFrames = 1e6;   // fps · duration / speed
inline constexpr double kMaxOrbitDegPerS = 360;  // |[animation].orbit|
inline constexpr double kMaxViewExtent = 2;      // world units: geometry the camera keeps in view
inline constexpr int kMaxConeColors = 8;         // [view.style].cone_colors
inline constexpr int kMaxConeSectors = 64;       // [view.style].cone_sectors
inline constexpr double kMaxPixelSize = 200;     // px, widths and label size

// [animation]: how simulated time maps to video time, and what a frame adds.
struct AnimationSettings {
  double fps = 30;                  // video frames per second
  double speed = 1;                 // simulated seconds per video second (0.25: 4× slow motion)
  std::optional<double> duration;   // simulated seconds to show; default [simulation].duration
  double orbit_deg_per_s = 0;       // camera azimuth turn per video second, deg/s
  bool hud = true;                  // t, θ, φ̇, ψ̇ and the relative energy error in a corner
  int crf = 18;                     // x264 constant rate factor, 0..51
  std::string preset = "veryfast";  // x264 preset
};

// One [[output]] table.
struct OutputDef {
  enum class Kind {
    Png,     // one still at `at`
    Mp4,     // the animation as H.264 in MP4
    Frames,  // the animation as frame_00000.png … in the folder `path`
  };
  Kind kind = Kind::Png;
  std::filesystem::path path;  // relative to the output folder (validated: no .., not absolute)
  double at = 0;               // Png: simulated time of the still, s
  std::optional<int> width;    // overrides [render].size for this output, px
  std::optional<int> height;
};

struct RenderSettings {
  viz::ViewOptions view;           // [view], [view.camera], [view.show], [view.style], [view.trace]
  render::RenderOptions render;    // [render]: size, msaa, backend, transparent
  AnimationSettings animation;     // [animation]
  std::vector<OutputDef> outputs;  // [[output]], in file order
};

}  // namespace toptrace::scene
