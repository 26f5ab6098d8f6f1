#pragma once
// PLplot's own tick placement, read back: plbox is run with a label callback that records each
// major tick value instead of drawing it. The labels are then formatted by tick_format.hpp and,
// at drawing time, handed back to plbox through the same callback (plslabelfunc).
#include <vector>

#include "plot/layout.hpp"
#include "plot/plplot_session.hpp"

namespace toptrace::plot {

// The major tick values (axis space) plbox labels on an axis over `range` with interval `step`
// (0: PLplot chooses). Draws nothing visible.
std::vector<double> record_ticks(PlplotSession& session, Direction direction, const Range& range,
                                 bool log, double step);

// Records, formats and measures the tick labels of `axis` (range, log, step, label_every set).
void fill_tick_labels(PlplotSession& session, Direction direction, const TextMeasurer& measure,
                      double tick_font_pt, AxisLayout& axis);

// Thins the labels of `axis` one step (a larger nice interval, or every n-th decade on a log
// axis); false when nothing can be thinned further.
bool thin_ticks(AxisLayout& axis);

// While alive, PLplot's label callback writes the tick labels of a panel's axes (for plbox with
// the 'o' option); `x` and `y` must outlive it.
class TickLabelScope {
 public:
  TickLabelScope(PlplotSession& session, const AxisLayout& x, const AxisLayout& y);
  ~TickLabelScope();
  TickLabelScope(const TickLabelScope&) = delete;
  TickLabelScope& operator=(const TickLabelScope&) = delete;

  struct Axes {
    const AxisLayout* x;
    const AxisLayout* y;
  };

 private:
  Axes axes_;
};

}  // namespace toptrace::plot
