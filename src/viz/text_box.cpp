#include "viz/text_box.hpp"

#include <utility>

namespace toptrace::viz {

ScreenText text_box(const options::StyleOptions& style, ScreenText::Anchor anchor, std::string text,
                    float size_px, float padding_px) {
  ScreenText t;
  t.anchor = anchor;
  t.position_px = {style.hud_margin_px, style.hud_margin_px};
  t.text = std::move(text);
  t.color = style.label;
  t.box = style.hud_box;
  t.size_px = size_px;
  t.padding_px = padding_px;
  t.font_family = style.font_family;
  return t;
}

}  // namespace toptrace::viz
