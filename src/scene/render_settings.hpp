#pragma once
// What a scene asks to be drawn and written: the view, the renderer's settings, the animation
// and the list of outputs ([view…], [render], [animation], [[output]] in the scene file).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "options/animation_options.hpp"
#include "options/render_options.hpp"
#include "options/view_options.hpp"

namespace toptrace::scene {

// One [[output]] table.
struct OutputDef {
  enum class Kind {
    Png,     // one still at `at`
    Mp4,     // the animation as H.264 in MP4
    Frames,  // the animation as frame_00000.png … in the folder `path`
    Gltf,    // the motion as a binary glTF 2.0 file (.glb), over [animation]'s span
  };
  Kind kind = Kind::Png;
  std::filesystem::path path;  // relative to the output folder (validated: no .., not absolute)
  double at = 0;               // Png: simulated time of the still, s
  double shutter_deg = 0;      // Png: exposure as an angle of [animation]'s frame interval
  std::optional<int> width;    // overrides [render].size for this output, px (not Gltf)
  std::optional<int> height;
};

struct RenderSettings {
  options::ViewOptions view;      // [view], [view.camera], [view.show], [view.style], [view.trace]
  options::RenderOptions render;  // [render]: size, msaa, backend, transparent
  options::AnimationOptions animation;  // [animation]
  std::vector<OutputDef> outputs;       // [[output]], in file order
};

}  // namespace toptrace::scene
