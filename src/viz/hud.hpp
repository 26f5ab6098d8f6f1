#pragma once
// The animation's heads-up display: a block of text in the top-left corner of the image.
#include <string>

#include "viz/frame_scene.hpp"
#include "viz/view_options.hpp"

namespace toptrace::viz {

// Appends one ScreenText holding `text` (lines separated by '\n') to frame.screen_texts, at
// style.hud_margin_px from the top-left corner, in style.hud_size_px / hud_text / hud_box /
// hud_font_family. Whether a frame has a HUD is the caller's choice ([animation].hud).
void add_hud(FrameScene& frame, const std::string& text, const ViewOptions& options);

}  // namespace toptrace::viz
