#pragma once
// The curve colours of every chart, 2D figure and inset alike: Okabe & Ito (2008),
// distinguishable with colour-blindness, without the yellow that vanishes on white.
#include <array>
#include <cstddef>
#include <cstdint>

namespace toptrace {

inline constexpr std::array<std::uint32_t, 7> kPaletteRgb = {0x0072B2, 0xD55E00, 0x009E73, 0xCC79A7,
                                                             0xE69F00, 0x56B4E9, 0x000000};

// 0xRRGGBB of the index-th colour, cycling.
constexpr std::uint32_t palette_rgb(std::size_t index) {
  return kPaletteRgb[index % kPaletteRgb.size()];
}

}  // namespace toptrace
