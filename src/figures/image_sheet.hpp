#pragma once
// Panels side by side: images tiled row by row into one picture, in cells of the largest size.
#include <vector>

#include "util/color.hpp"
#include "util/image.hpp"

namespace toptrace::figures {

// `columns` panels per row (0: all in one row), `gap_px` of `background` between them.
Image tile_images(const std::vector<Image>& panels, int columns, int gap_px,
                  const Color& background);

// `top` over `bottom`, both as wide (a title band over its picture).
Image stack(const Image& top, const Image& bottom);

}  // namespace toptrace::figures
