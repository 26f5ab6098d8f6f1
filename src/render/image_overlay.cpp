#include "render/image_overlay.hpp"

#include <algorithm>
#include <cstdint>

#include "render/text_panel.hpp"

namespace toptrace::render {
namespace {

// Straight-alpha "over" of `src` onto `dst`, 8-bit; an opaque destination stays opaque.
void over(std::uint8_t* dst, const std::uint8_t* src) {
  const std::uint32_t a = src[3];
  if (a == 0) return;
  if (a == 255 || dst[3] == 0) {
    std::copy(src, src + 4, dst);
    return;
  }
  if (dst[3] == 255) {
    for (int i = 0; i < 3; ++i)
      dst[i] = static_cast<std::uint8_t>((src[i] * a + dst[i] * (255 - a) + 127) / 255);
    return;
  }
  const std::uint32_t da = dst[3] * (255 - a);  // × 255
  const std::uint32_t out = a * 255 + da;       // × 255
  for (int i = 0; i < 3; ++i)
    dst[i] = static_cast<std::uint8_t>((src[i] * a * 255 + dst[i] * da + out / 2) / out);
  dst[3] = static_cast<std::uint8_t>((out + 127) / 255);
}

}  // namespace

void draw_image_overlays(Image& image, const viz::FrameScene& scene) {
  for (const viz::ImageOverlay& o : scene.images) {
    if (!o.image || o.image->width == 0) continue;
    const Image& src = *o.image;
    viz::ScreenText place;  // the same corner rules as screen texts
    place.anchor = o.anchor;
    place.position_px = o.position_px;
    const glm::ivec2 at = panel_origin(place, src.width, src.height, image.width, image.height);
    for (int y = std::max(0, -at.y); y < src.height && at.y + y < image.height; ++y)
      for (int x = std::max(0, -at.x); x < src.width && at.x + x < image.width; ++x)
        over(image.pixel(at.x + x, at.y + y), src.pixel(x, y));
  }
}

}  // namespace toptrace::render
