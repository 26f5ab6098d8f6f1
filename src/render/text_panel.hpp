#pragma once
// A viz::ScreenText rasterised at the size of its panel only (not the whole image), so a HUD
// whose text changes every frame costs a small Cairo draw and a small blend per frame.
#include <cstdint>
#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "viz/frame_scene.hpp"

namespace toptrace::render {

struct TextPanel {
  int width = 0;  // px; 0 for an empty text
  int height = 0;
  std::vector<std::uint8_t> text;  // coverage of the glyphs, width × height
  std::vector<std::uint8_t> box;   // coverage of the rounded panel, width × height
};

// Lines separated by '\n', each laid out glyph by glyph at the font's advances; a combining
// mark (U+0300–U+036F, U+20D0–U+20FF: the dots of φ̇, ψ̇) is centred over the glyph before it
// instead of taking a cell of its own (Cairo's toy text API does no shaping).
// With `markup`, each line is the markup of util/markup.hpp: sub- and superscripts smaller and
// lowered or raised as in the 2D plots, bold and italic runs in their faces.
TextPanel rasterise_text_panel(const std::string& text, float size_px, float padding_px,
                               const std::string& family, bool markup = false);

// The image pixel of a panel's top-left corner whose corner `anchor` sits `position_px` inward
// from the image's (viz::ScreenText's rule, which charts follow too).
glm::ivec2 panel_origin(viz::ScreenText::Anchor anchor, const glm::dvec2& position_px,
                        int panel_width, int panel_height, int image_width, int image_height);

}  // namespace toptrace::render
