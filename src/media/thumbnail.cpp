#include "media/thumbnail.hpp"

#include <algorithm>
#include <cmath>

#include "media/area_resize.hpp"
#include "util/error.hpp"

namespace toptrace::media {
namespace {

void unpremultiply(Image& image) {
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const unsigned a = image.rgba[i + 3];
    if (a == 255) continue;
    for (int c = 0; c < 3; ++c)
      image.rgba[i + c] =
          a == 0
              ? 0
              : static_cast<std::uint8_t>(std::min(255u, (image.rgba[i + c] * 255u + a / 2) / a));
  }
}

}  // namespace

bool has_transparency(const Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    if (image.rgba[i] != 255) return true;
  return false;
}

Image premultiplied(const Image& image) {
  Image out = image;
  for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
    const unsigned a = out.rgba[i + 3];
    for (int c = 0; c < 3; ++c)
      out.rgba[i + c] = static_cast<std::uint8_t>((out.rgba[i + c] * a + 127) / 255);
  }
  return out;
}

Image thumbnail(const Image& image, int max_side) {
  require_input(image.width > 0 && image.height > 0, "cannot make a thumbnail of an empty image");
  const int longer = std::max(image.width, image.height);
  if (longer <= max_side) return image;
  const double scale = static_cast<double>(max_side) / longer;
  const int w = std::max(1, static_cast<int>(std::lround(image.width * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(image.height * scale)));
  if (!has_transparency(image)) return area_resize(image, w, h);
  // Averaged premultiplied, so the colour of invisible pixels does not bleed into the edges.
  Image small = area_resize(premultiplied(image), w, h);
  unpremultiply(small);
  return small;
}

}  // namespace toptrace::media
