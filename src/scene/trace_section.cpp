// [view.trace]: how the trace of the tip of R3 is coloured, how much of it is kept.
#include <array>

#include "scene/scene.hpp"
#include "scene/value_readers.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 5> kTraceKeys = {"coloring", "tail", "fade_min_alpha",
                                                        "back_alpha", "dim_back"};
constexpr std::array<std::string_view, 3> kColoringNames = {"solid", "by-time", "fade"};
constexpr std::array kColorings = {options::TraceColoring::Solid, options::TraceColoring::ByTime,
                                   options::TraceColoring::Fade};

}  // namespace

void read_view_trace(const TableReader& t, options::TraceOptions& trace) {
  t.refuse_unknown_keys(kTraceKeys);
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
