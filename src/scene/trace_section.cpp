// [view.trace]: which body axis is traced, how the trace is coloured, how much of it is kept,
// and whether the circles θ1, θ2 it moves between are drawn.
#include <array>

#include "options/names.hpp"
#include "scene/scene.hpp"
#include "scene/value_readers.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 7> kTraceKeys = {
    "axis", "bounds", "coloring", "tail", "fade_min_alpha", "back_alpha", "dim_back"};
constexpr std::array<std::string_view, 3> kColoringNames = {"solid", "by-time", "fade"};
constexpr std::array kColorings = {options::TraceColoring::Solid, options::TraceColoring::ByTime,
                                   options::TraceColoring::Fade};

}  // namespace

void read_view_trace(const TableReader& t, options::TraceOptions& trace) {
  t.refuse_unknown_keys(kTraceKeys);
  if (auto i = optional_choice(t, "axis", options::kTraceAxisNames))
    trace.axis = options::kTraceAxes[*i];
  if (auto b = t.optional_bool("bounds")) trace.bounds = *b;
  if (auto i = optional_choice(t, "coloring", kColoringNames)) trace.coloring = kColorings[*i];
  if (auto tail = optional_bounded(t, "tail", Quantity::Time,
                                   {0, options::kDuration.hi, false, false, "s"}))
    trace.tail_seconds = *tail;
  if (auto a = optional_bounded(t, "fade_min_alpha", Quantity::Dimensionless, {0, 1}))
    trace.fade_min_alpha = static_cast<float>(*a);
  if (auto a = optional_bounded(t, "back_alpha", Quantity::Dimensionless, {0, 1}))
    trace.back_alpha = static_cast<float>(*a);
  if (auto dim = t.optional_bool("dim_back")) trace.dim_back = *dim;
}

}  // namespace toptrace::scene
