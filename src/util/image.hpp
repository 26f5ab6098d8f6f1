#pragma once
// An 8-bit RGBA image, rows top-down, no padding: what the renderer returns and media writes.
#include <cstdint>
#include <vector>

#include "util/huge_pages.hpp"

namespace toptrace {

struct Image {
  int width = 0;   // pixels
  int height = 0;  // pixels
  // width * height * 4 bytes, row 0 is the top row; a frame of 1024x512 and more on huge pages
  std::vector<std::uint8_t, HugePageAllocator<std::uint8_t>> rgba;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  std::uint8_t* pixel(int x, int y) {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

}  // namespace toptrace
