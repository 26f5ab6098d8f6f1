#include "util/palette.hpp"

#include "plot/figure.hpp"

namespace toptrace::plot {

Color palette(std::size_t index) {
  return Color::rgb(palette_rgb(index));
}

}  // namespace toptrace::plot
