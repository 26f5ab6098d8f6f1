#pragma once
// A video of the set (kind video): the scene's animation as <name>.mp4, with its [animation]
// (fps, speed: slow motion where the motion is too fast to follow, HUD) and [render] size, and
// the motion as <name>.glb with <name>.viewer.js for the page's 3D view (motion_viewer.hpp).
#include <filesystem>

#include "figures/figure_input.hpp"
#include "figures/figure_record.hpp"

namespace toptrace::figures {

// `quiet`: no progress bar. Returns the record; `interrupted` is set when SIGINT/SIGTERM stopped
// it (the MP4 then holds the frames so far, complete and playable).
FigureRecord make_video(const FigureInput& in, const std::filesystem::path& dir, bool quiet,
                        bool& interrupted);

}  // namespace toptrace::figures
