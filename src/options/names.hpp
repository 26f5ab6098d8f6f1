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

// [animation].plot and --plot: the observables (names of the registry, physics/
// observable_registry.hpp, whose symbols, units and values the strips show) an inset chart may
// show: θ(t), φ̇(t), ψ̇(t) of the traced axis about k and the energy error on a log scale. A
// strip's colour is the palette's at its index here.
inline constexpr std::array<std::string_view, 4> kPlotNames = {"theta", "phi_dot", "psi_dot",
                                                               "energy_error"};
// Its index in kPlotNames; nothing for a name the inset does not show.
std::optional<std::size_t> plot_index(std::string_view name);

// [view.trace].axis: the axes a trace may follow, in TraceAxis's order after Automatic.
inline constexpr std::array<std::string_view, 4> kTraceAxisNames = {"R1", "R2", "R3", "com"};
inline constexpr std::array kTraceAxes = {TraceAxis::R1, TraceAxis::R2, TraceAxis::R3,
                                          TraceAxis::CenterOfMass};

// "\"osmesa\", \"egl\"": a list of names for "expected one of: ..." messages.
std::string quoted_list(std::span<const std::string_view> names);

}  // namespace toptrace::options
