#include "plot/plplot_colors.hpp"

#include <plplot.h>

#include <algorithm>
#include <cmath>

namespace toptrace::plot {
namespace {

constexpr int kReserved = 2;

int channel(double v) {
  return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

void define(int index, const Color& c) {
  plscol0a(index, channel(c.r), channel(c.g), channel(c.b), std::clamp(c.a, 0.0, 1.0));
}

}  // namespace

ColorTable::ColorTable(PlplotSession&, const Color& background, const Color& foreground) {
  plscmap0n(kSlots);
  define(0, background);
  define(1, foreground);
}

int ColorTable::index(const Color& color) {
  const auto it = std::find(slots_.begin(), slots_.end(), color);
  if (it != slots_.end()) return static_cast<int>(it - slots_.begin()) + kReserved;
  if (static_cast<int>(slots_.size()) + kReserved >= kSlots) slots_.clear();
  slots_.push_back(color);
  const int i = static_cast<int>(slots_.size()) - 1 + kReserved;
  define(i, color);
  return i;
}

void ColorTable::reserve(int n) {
  if (static_cast<int>(slots_.size()) + kReserved + n > kSlots) slots_.clear();
}

}  // namespace toptrace::plot
