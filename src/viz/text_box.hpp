#pragma once
// The on-screen text boxes of a frame — the HUD, the caption naming an unusual body's traced
// axis, a side-by-side half's title — made from the style options in one way: on the style's
// panel colour (hud_box), hud_margin_px in from an image corner.
#include <string>

#include "options/view_options.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::viz {

// `text` in the label colour and font (style.label, style.font_family) at `size_px`, the panel
// `padding_px` round it. The HUD sets its own colour and monospaced font over these.
ScreenText text_box(const options::StyleOptions& style, ScreenText::Anchor anchor, std::string text,
                    float size_px, float padding_px);

}  // namespace toptrace::viz
