#include "viz/image_scale.hpp"

#include <algorithm>

namespace toptrace::viz {

float scaled_text_px(float px, int image_height) {
  const float scaled =
      px * static_cast<float>(image_height) / static_cast<float>(kReferenceHeightPx);
  return std::max(std::min(px, kSmallestTextPx), scaled);
}

options::ViewOptions scaled_for_image(options::ViewOptions view, int image_height) {
  view.style.label_size_px = scaled_text_px(view.style.label_size_px, image_height);
  view.style.hud_size_px = scaled_text_px(view.style.hud_size_px, image_height);
  return view;
}

}  // namespace toptrace::viz
