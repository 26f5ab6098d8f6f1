#pragma once
// The plot_ticks fuzz target's input and its checks, shared with the replay test
// (tests/fuzz/fuzz_replay_test.cpp): bytes → a one-panel figure, then its axis ranges and ticks
// as layout_figure computes them (plot::axis_range, bounded_tick_step, PLplot's own placement
// read back, the tick labels). Promises: it ends (the fuzzer's -timeout, 10 s), each axis range
// is finite with min < max, its ticks are at most plot::kMaxTicks, finite, strictly increasing
// and inside the range, and their labels name finite numbers.
//
// Input: byte 0 flags (bit 0 x log, 1 y log, 2/3 x min/max given, 4/5 y min/max given), byte 1
// the y margin (/255), byte 2 the y tick_step's choice (0: automatic, else the next double);
// then the given limits and the tick step as raw doubles, then (x, y) pairs of raw doubles
// (at most 256 points).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "plot/axis_ticks.hpp"
#include "plot/figure.hpp"
#include "plot/figure_draw.hpp"
#include "plot/layout.hpp"
#include "plot/validate.hpp"
#include "util/error.hpp"

namespace toptrace::fuzz {

class PlotTicksInput {
 public:
  PlotTicksInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool done() const { return at_ >= size_; }
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  double number() {
    double v = 0;
    if (at_ + sizeof v <= size_) std::memcpy(&v, data_ + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

inline plot::Figure plot_ticks_figure(const std::uint8_t* data, std::size_t size) {
  PlotTicksInput in(data, size);
  const std::uint8_t flags = in.byte();
  plot::Figure f;
  f.width_pt = 300;
  f.height_pt = 220;
  plot::Panel p;
  p.x.log = flags & 1;
  p.y.log = flags & 2;
  p.y.margin = in.byte() / 255.0;
  const bool stepped = in.byte() != 0;
  if (flags & 4) p.x.min = in.number();
  if (flags & 8) p.x.max = in.number();
  if (flags & 16) p.y.min = in.number();
  if (flags & 32) p.y.max = in.number();
  if (stepped) p.y.tick_step = std::fabs(in.number());
  plot::Curve c;
  while (!in.done() && c.x.size() < 256) {
    c.x.push_back(in.number());
    c.y.push_back(in.number());
  }
  p.curves.push_back(std::move(c));
  f.panels.push_back(std::move(p));
  return f;
}

// "" when the axis keeps the promises, else which one it broke.
inline std::string plot_ticks_axis_problem(const plot::AxisLayout& a, const char* name) {
  const std::string where = std::string(name) + " axis: ";
  if (!std::isfinite(a.range.min) || !std::isfinite(a.range.max) || !(a.range.min < a.range.max))
    return where + "range not finite with min < max";
  if (a.ticks.size() > static_cast<std::size_t>(plot::kMaxTicks))
    return where + std::to_string(a.ticks.size()) + " ticks";
  // plwind makes the window 1e-5 of its span larger on each side "so that the end limits will be
  // on the graph": a tick there is inside.
  const double slack = 1.01e-5 * a.range.span();
  for (std::size_t i = 0; i < a.ticks.size(); ++i) {
    const double t = a.ticks[i];
    if (!std::isfinite(t)) return where + "a tick is not finite";
    if (i > 0 && !(t > a.ticks[i - 1])) return where + "ticks not strictly increasing";
    if (t < a.range.min - slack || t > a.range.max + slack) return where + "a tick outside";
  }
  for (const std::string& label : a.labels)
    if (label.find("inf") != std::string::npos || label.find("nan") != std::string::npos)
      return where + "label " + label;
  return "";
}

// Throws what layout_figure throws besides InputError (a refusal: fine).
inline std::string plot_ticks_problem(const std::uint8_t* data, std::size_t size) {
  const plot::Figure f = plot_ticks_figure(data, size);
  try {
    plot::validate_figure(f);
    const plot::Layout layout = plot::layout_figure(f);
    for (const plot::PanelLayout& p : layout.panels) {
      std::string problem = plot_ticks_axis_problem(p.x, "x");
      if (problem.empty()) problem = plot_ticks_axis_problem(p.y, "y");
      if (!problem.empty()) return problem;
    }
  } catch (const InputError&) {
    // refused: a limit not finite, min ≥ max, a log axis without positive data, ...
  }
  return "";
}

}  // namespace toptrace::fuzz
