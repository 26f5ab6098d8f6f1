#pragma once
// PLplot draws with indices into its colour map 0; this hands out an index per colour.
#include <vector>

#include "plot/figure.hpp"
#include "plot/plplot_session.hpp"

namespace toptrace::plot {

class ColorTable {
 public:
  static constexpr int kSlots = 128;
  // Index 0 is the background, 1 the foreground (axes, text).
  ColorTable(PlplotSession& session, const Color& background, const Color& foreground);

  // The index showing `color`, defined now if new. When the map is full it starts over, which
  // is safe because PLplot reads a colour only when it draws; see reserve().
  int index(const Color& color);
  // Makes room for n more colours that must be valid at the same time (one legend).
  void reserve(int n);

 private:
  std::vector<Color> slots_;  // slots_[i] is index i + 2
};

}  // namespace toptrace::plot
