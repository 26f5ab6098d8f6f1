#pragma once
// The names users type for choices (scene values and flags), each list defined once, with the
// functions that turn a name into its value and back.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "options/animation_options.hpp"
#include "options/render_options.hpp"
#include "options/view_options.hpp"

namespace toptrace::options {

inline constexpr std::array<std::string_view, 2> kBackendNames = {"osmesa", "egl"};
inline constexpr std::array kBackends = {Backend::OSMesa, Backend::EGL};

std::string_view backend_name(Backend backend);
// The backend called `name`; nothing for an unknown name.
std::optional<Backend> backend_named(std::string_view name);

inline constexpr std::array<std::string_view, 10> kX264Presets = {
    "ultrafast", "superfast", "veryfast", "faster",   "fast",
    "medium",    "slow",      "slower",   "veryslow", "placebo"};

// [animation].plot and --plot: the strips an inset chart may show, in PlotQuantity's order.
inline constexpr std::array<std::string_view, 4> kPlotNames = {"theta", "phi_dot", "psi_dot",
                                                               "energy_error"};
inline constexpr std::array kPlotQuantities = {PlotQuantity::Theta, PlotQuantity::PhiDot,
                                               PlotQuantity::PsiDot, PlotQuantity::EnergyError};
std::string_view plot_name(PlotQuantity q);
// The quantity called `name`; nothing for an unknown name.
std::optional<PlotQuantity> plot_named(std::string_view name);

// [view.trace].axis: the axes a trace may follow, in TraceAxis's order after Automatic.
inline constexpr std::array<std::string_view, 4> kTraceAxisNames = {"R1", "R2", "R3", "com"};
inline constexpr std::array kTraceAxes = {TraceAxis::R1, TraceAxis::R2, TraceAxis::R3,
                                          TraceAxis::CenterOfMass};

// "\"osmesa\", \"egl\"": a list of names for "expected one of: ..." messages.
std::string quoted_list(std::span<const std::string_view> names);

}  // namespace toptrace::options
