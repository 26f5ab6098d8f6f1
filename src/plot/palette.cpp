#include "plot/figure.hpp"

namespace toptrace::plot {

Color palette(std::size_t index) {
  // Okabe & Ito (2008), without the yellow that vanishes on white.
  static constexpr Color colors[] = {
      Color::rgb(0x0072B2), Color::rgb(0xD55E00), Color::rgb(0x009E73), Color::rgb(0xCC79A7),
      Color::rgb(0xE69F00), Color::rgb(0x56B4E9), Color::rgb(0x000000),
  };
  return colors[index % (sizeof colors / sizeof colors[0])];
}

}  // namespace toptrace::plot
