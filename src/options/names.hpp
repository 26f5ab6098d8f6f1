#pragma once
// The names users type for choices (scene values and flags), each list defined once, with the
// functions that turn a name into its value and back.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "options/render_options.hpp"

namespace toptrace::options {

inline constexpr std::array<std::string_view, 2> kBackendNames = {"osmesa", "egl"};
inline constexpr std::array kBackends = {Backend::OSMesa, Backend::EGL};

std::string_view backend_name(Backend backend);
// The backend called `name`; nothing for an unknown name.
std::optional<Backend> backend_named(std::string_view name);

inline constexpr std::array<std::string_view, 10> kX264Presets = {
    "ultrafast", "superfast", "veryfast", "faster",   "fast",
    "medium",    "slow",      "slower",   "veryslow", "placebo"};

// "\"osmesa\", \"egl\"": a list of names for "expected one of: ..." messages.
std::string quoted_list(std::span<const std::string_view> names);

}  // namespace toptrace::options
