#include "plot/ranges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "util/error.hpp"

namespace toptrace::plot {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool empty() const { return !(lo <= hi); }
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// Every data value the panel shows along `direction`, in axis space.
Extent data_extent(const Panel& p, Direction d, bool log) {
  Extent e;
  const bool x = d == Direction::X;
  for (const Curve& c : p.curves)
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      // Only points that are drawn count: both coordinates finite.
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i])) continue;
      e.add(to_axis(x ? c.x[i] : c.y[i], log));
    }
  for (const Marker& m : p.markers) e.add(to_axis(x ? m.x : m.y, log));
  for (const Note& n : p.notes) e.add(to_axis(x ? n.x : n.y, log));
  const auto along = x ? RefLine::Orientation::Vertical : RefLine::Orientation::Horizontal;
  for (const RefLine& l : p.lines)
    if (l.orientation == along) e.add(to_axis(l.value, log));
  return e;
}

}  // namespace

Range representable_range(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw std::invalid_argument("representable_range: the limits must be finite");
  if (hi < lo) std::swap(lo, hi);
  lo = std::clamp(lo, -kMaxAxisMagnitude, kMaxAxisMagnitude);
  hi = std::clamp(hi, -kMaxAxisMagnitude, kMaxAxisMagnitude);
  const double magnitude = std::max(std::fabs(lo), std::fabs(hi));
  // (1 + kMinRelativeSpan): the widened limits' own magnitude is up to least / 2 larger.
  const double least =
      std::max(kMinRelativeSpan * (1 + kMinRelativeSpan) * magnitude, kMinAxisSpan);
  if (hi - lo < least) {
    // Around the middle (halves first: lo + hi may overflow), then back inside the limits.
    const double mid = lo / 2 + hi / 2;
    lo = mid - least / 2;
    hi = mid + least / 2;
    if (hi > kMaxAxisMagnitude) {
      hi = kMaxAxisMagnitude;
      lo = hi - least;
    } else if (lo < -kMaxAxisMagnitude) {
      lo = -kMaxAxisMagnitude;
      hi = lo + least;
    }
  }
  return {lo, hi};
}

Range nice_range(const Range& r) {
  const double span = r.span();
  if (!(span > 0) || !std::isfinite(span)) return r;
  const double raw = span / 40, decade = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / decade;
  const double digit = m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10;
  // Below 1, steps of digit / 10^k: k × digit / 10^k is the nearest double to the round number
  // (14.2, not 71 × 0.2 = 14.200000000000001).
  const double per = decade < 1 ? std::round(1 / decade) : 1.0;
  const double step = decade < 1 ? digit / per : digit * decade;
  const double lo =
      decade < 1 ? std::floor(r.min * per / digit) * digit / per : std::floor(r.min / step) * step;
  const double hi =
      decade < 1 ? std::ceil(r.max * per / digit) * digit / per : std::ceil(r.max / step) * step;
  // Rounding that is not a small widening (steps beyond a double's resolution of the limits):
  // the limits as they are.
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > r.min || hi < r.max || hi - lo > 1.5 * span)
    return r;
  return representable_range(lo, hi);
}

double to_axis(double value, bool log) {
  if (!log) return value;
  return value > 0 ? std::log10(value) : kNaN;
}

Range axis_range(const Panel& panel, Direction direction, const std::string& where) {
  const Axis& axis = direction == Direction::X ? panel.x : panel.y;
  const bool has_min = axis.min.has_value(), has_max = axis.max.has_value();
  double min = has_min ? to_axis(*axis.min, axis.log) : 0.0;
  double max = has_max ? to_axis(*axis.max, axis.log) : 0.0;
  if (!std::isfinite(min) || !std::isfinite(max))  // plot/validate.cpp refuses these first
    throw std::invalid_argument(where + ": an explicit axis limit is not finite");
  // Explicit limits are kept, but not beyond what an axis may span.
  if (has_min) min = std::clamp(min, -kMaxAxisMagnitude, kMaxAxisMagnitude);
  if (has_max) max = std::clamp(max, -kMaxAxisMagnitude, kMaxAxisMagnitude);
  if (has_min && has_max) return representable_range(min, max);

  Extent e = data_extent(panel, direction, axis.log);
  if (e.empty()) {
    if (axis.log && !has_min && !has_max)
      throw InputError(where + ": log axis without positive data needs explicit min and max");
    e = Extent{0.0, 1.0};
  }
  // Clip the data to an explicit limit so the automatic one lands on the right side of it.
  if (has_min) {
    e.lo = std::max(e.lo, min);
    e.hi = std::max(e.hi, min);
  }
  if (has_max) {
    e.lo = std::min(e.lo, max);
    e.hi = std::min(e.hi, max);
  }

  double lo = e.lo, hi = e.hi;
  if (axis.log) {
    // Whole decades are margin enough.
    lo = std::floor(lo + 1e-9);
    hi = std::ceil(hi - 1e-9);
    if (hi <= lo) hi = lo + 1.0;
  } else {
    // In halves where the data may be near ±DBL_MAX: hi − lo and the margins then overflow.
    lo = std::clamp(lo, -kMaxAxisMagnitude, kMaxAxisMagnitude);
    hi = std::clamp(hi, -kMaxAxisMagnitude, kMaxAxisMagnitude);
    double span = hi - lo;
    if (span <= 0) {  // one value: a span around it
      span = lo != 0 ? 0.2 * std::fabs(lo) : 2.0;
      if (!(span > 0)) span = 2.0;  // 0.2 × a denormal can round to 0
      lo -= span / 2;
      hi += span / 2;
    }
    lo -= axis.margin * span;
    hi += axis.margin * span;
  }
  Range r{has_min ? min : lo, has_max ? max : hi};
  if (!(r.min < r.max)) r = has_min ? Range{r.min, r.min + 1.0} : Range{r.max - 1.0, r.max};
  return representable_range(r.min, r.max);
}

}  // namespace toptrace::plot
