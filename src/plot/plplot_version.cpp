#include "plot/plplot_version.hpp"

#include <plplot.h>

#include <array>

namespace toptrace::plot {

std::string plplot_version() {
  std::array<char, 80> text{};  // plgver writes at most 80 characters (its documentation)
  plgver(text.data());
  return "PLplot " + std::string(text.data());
}

}  // namespace toptrace::plot
