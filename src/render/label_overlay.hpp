#pragma once
// Text labels drawn with Cairo (fontconfig → DejaVu Sans by default) over the read-back image.
// Each distinct (text, size, family) is rasterised once into a coverage mask with a halo and
// cached, so per frame a label costs one small alpha blend. Screen texts (the HUD) change every
// frame, so each is rasterised at its panel's size only, and reused while its text stays.
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "render/text_panel.hpp"
#include "util/image.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::render {

class LabelOverlay {
 public:
  // Draws scene.labels at their projected anchors; a halo in the background colour (when
  // `halo`: not over a see-through background) keeps them legible over lines. Labels whose
  // anchor is behind the camera are skipped.
  void draw_labels(Image& image, const viz::FrameScene& scene, bool halo = true);
  // Draws scene.screen_texts in order: the panel in `box` colour, the text over it; a stacked
  // one (ScreenText::stack_gap_px) beyond the panel drawn before it at the same anchor.
  void draw_screen_texts(Image& image, const viz::FrameScene& scene);

 private:
  struct Mask {
    int width = 0;
    int height = 0;
    double centre_x = 0;  // text's ink centre in mask pixels
    double centre_y = 0;
    std::vector<std::uint8_t> text;  // coverage, width × height
    std::vector<std::uint8_t> halo;
  };
  const Mask& mask(const std::string& text, float size_px, const std::string& family);

  std::map<std::tuple<std::string, float, std::string>, Mask> cache_;
  // The last panel of each screen text by its index: a HUD's text changes each frame, so a
  // cache by text would only grow.
  struct CachedPanel {
    std::tuple<std::string, float, float, std::string, bool> key;
    TextPanel panel;
  };
  std::vector<CachedPanel> panels_;
};

}  // namespace toptrace::render
