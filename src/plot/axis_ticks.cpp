#include "plot/axis_ticks.hpp"

#include <plplot.h>

#include <cmath>
#include <cstring>
#include <string>

#include "plot/markup.hpp"

namespace toptrace::plot {
namespace {

// PLplot calls these from C: they must not throw.
void record_label(PLINT, PLFLT value, char* label, PLINT length, PLPointer data) {
  auto* values = static_cast<std::vector<double>*>(data);
  try {
    if (values->size() < static_cast<std::size_t>(kMaxTicks)) values->push_back(value);
  } catch (...) {
  }
  if (length > 0) label[0] = '\0';
}

bool labelled(double value, const AxisLayout& axis) {
  if (!axis.log || axis.label_every <= 1) return true;
  const long decade = std::lround(value);
  return std::fabs(value - decade) < 1e-6 && decade % axis.label_every == 0;
}

void write_label(PLINT which, PLFLT value, char* label, PLINT length, PLPointer data) {
  if (length <= 0) return;
  label[0] = '\0';
  const auto* axes = static_cast<const TickLabelScope::Axes*>(data);
  const AxisLayout& axis = which == PL_Y_AXIS ? *axes->y : *axes->x;
  try {
    if (!labelled(value, axis)) return;
    const std::string text = to_plplot(format_tick(value, axis.format), "tick label");
    std::strncpy(label, text.c_str(), static_cast<std::size_t>(length) - 1);
    label[length - 1] = '\0';
  } catch (...) {
  }
}

double next_nice_step(double step) {
  const double e = std::floor(std::log10(step) + 1e-9);
  const double m = step / std::pow(10.0, e);
  for (double candidate : {2.0, 5.0, 10.0})
    if (candidate > m + 1e-9) return candidate * std::pow(10.0, e);
  return 20.0 * std::pow(10.0, e);
}

}  // namespace

double bounded_tick_step(const Range& range, double step) {
  if (!(step > 0)) return 0.0;
  const double least = range.span() / (kMaxTicks - 1);
  if (step >= least) return step;
  // 1, 2 or 5 × 10^e, the first ≥ least (e from least itself: no loop over decades).
  const double e = std::floor(std::log10(least));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    const double candidate = m * std::pow(10.0, e);
    if (candidate >= least) return candidate;
  }
  return 10.0 * std::pow(10.0, e + 1);
}

std::vector<double> record_ticks(PlplotSession&, Direction direction, const Range& range, bool log,
                                 double step) {
  std::vector<double> values;
  plvpor(0.1, 0.9, 0.1, 0.9);
  const bool x = direction == Direction::X;
  plwind(x ? range.min : 0.0, x ? range.max : 1.0, x ? 0.0 : range.min, x ? 1.0 : range.max);
  plslabelfunc(record_label, &values);
  // 't' computes the ticks, 'n' + 'o' labels them through the callback; without 'b' nothing
  // is drawn.
  const char* opt = log ? "ntol" : "nto";
  if (x)
    plbox(opt, step, 0, "", 0.0, 0);
  else
    plbox("", 0.0, 0, opt, step, 0);
  plslabelfunc(nullptr, nullptr);
  return values;
}

void fill_tick_labels(PlplotSession& session, Direction direction, const TextMeasurer& measure,
                      double tick_font_pt, AxisLayout& axis) {
  axis.ticks = record_ticks(session, direction, axis.range, axis.log, axis.step);
  axis.format = choose_tick_format(axis.ticks, axis.log);
  axis.labels.clear();
  axis.label_boxes.clear();
  if (!axis.numbered) {
    axis.ticks.clear();
    return;
  }
  for (double t : axis.ticks) {
    const std::string label = labelled(t, axis) ? format_tick(t, axis.format) : "";
    axis.labels.push_back(label);
    axis.label_boxes.push_back(measure.measure(label, tick_font_pt));
  }
}

bool thin_ticks(AxisLayout& axis) {
  if (axis.log) {
    static constexpr int kEvery[] = {1, 2, 3, 5, 10, 20, 50, 100};
    for (int every : kEvery)
      if (every > axis.label_every) {
        axis.label_every = every;
        return true;
      }
    return false;
  }
  if (axis.ticks.size() <= 2) return false;
  const double current = axis.ticks[1] - axis.ticks[0];
  if (!(current > 0)) return false;
  axis.step = next_nice_step(current);
  return true;
}

TickLabelScope::TickLabelScope(PlplotSession&, const AxisLayout& x, const AxisLayout& y)
    : axes_{&x, &y} {
  plslabelfunc(write_label, &axes_);
}

TickLabelScope::~TickLabelScope() {
  plslabelfunc(nullptr, nullptr);
}

}  // namespace toptrace::plot
