#include "viz/hud.hpp"

namespace toptrace::viz {

void add_hud(FrameScene& frame, const std::string& text, const ViewOptions& options) {
  const StyleOptions& style = options.style;
  ScreenText hud;
  hud.anchor = ScreenText::Anchor::TopLeft;
  hud.position_px = {style.hud_margin_px, style.hud_margin_px};
  hud.text = text;
  hud.color = style.hud_text;
  hud.box = style.hud_box;
  hud.size_px = style.hud_size_px;
  hud.padding_px = 0.5f * style.hud_size_px;  // the panel grows with the text
  hud.font_family = style.hud_font_family;
  frame.screen_texts.push_back(std::move(hud));
}

}  // namespace toptrace::viz
