#include "figures/image_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "util/error.hpp"

namespace toptrace::figures {

Image tile_images(const std::vector<Image>& panels, int columns, int gap_px,
                  const Color& background) {
  if (panels.empty()) throw RuntimeError("tile_images: no panels");
  // Cells are as large as the largest panel; a smaller one sits at its cell's top left.
  int w = 0, h = 0;
  for (const Image& p : panels) {
    w = std::max(w, p.width);
    h = std::max(h, p.height);
  }
  const int n = static_cast<int>(panels.size());
  const int cols = columns > 0 ? std::min(columns, n) : n;
  const int rows = (n + cols - 1) / cols;
  Image sheet(cols * w + (cols - 1) * gap_px, rows * h + (rows - 1) * gap_px);
  std::uint8_t fill[4];
  for (int c = 0; c < 4; ++c)
    fill[c] = static_cast<std::uint8_t>(std::lround(std::clamp(background[c], 0.0f, 1.0f) * 255));
  for (std::size_t i = 0; i < sheet.rgba.size(); i += 4) std::memcpy(&sheet.rgba[i], fill, 4);
  for (int i = 0; i < n; ++i) {
    const int x0 = (i % cols) * (w + gap_px), y0 = (i / cols) * (h + gap_px);
    const Image& p = panels[static_cast<std::size_t>(i)];
    for (int y = 0; y < p.height; ++y)
      std::memcpy(sheet.pixel(x0, y0 + y), p.pixel(0, y), static_cast<std::size_t>(p.width) * 4);
  }
  return sheet;
}

Image stack(const Image& top, const Image& bottom) {
  if (top.width != bottom.width) throw RuntimeError("stack: the images differ in width");
  Image out(top.width, top.height + bottom.height);
  std::memcpy(out.rgba.data(), top.rgba.data(), top.rgba.size());
  std::memcpy(out.rgba.data() + top.rgba.size(), bottom.rgba.data(), bottom.rgba.size());
  return out;
}

}  // namespace toptrace::figures
