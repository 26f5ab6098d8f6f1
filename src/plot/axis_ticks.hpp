#pragma once
// PLplot's own tick placement, read back: plbox is run with a label callback that records each
// major tick value instead of drawing it. The labels are then formatted by tick_format.hpp and,
// at drawing time, handed back to plbox through the same callback (plslabelfunc).
#include <vector>

#include "plot/layout.hpp"
#include "plot/plplot_session.hpp"

namespace toptrace::plot {

// The most major ticks an axis gets. PLplot's own choice (step 0) gives 3 to 10 on a
// representable_range; an explicit interval is widened (bounded_tick_step) so that no more fit.
inline constexpr int kMaxTicks = 50;

// `step` (0: PLplot chooses), or where more than kMaxTicks ticks of it would fit in `range`,
// the smallest 1, 2 or 5 × 10^n interval that gives at most kMaxTicks.
double bounded_tick_step(const Range& range, double step);

// The major tick values (axis space) plbox labels on an axis over `range` with interval `step`
// (0: PLplot chooses). Draws nothing visible. `range` must be a representable_range and `step`
// a bounded_tick_step of it: PLplot's loop then ends after a handful of ticks (at most
// kMaxTicks), and at most kMaxTicks are recorded in any case.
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
