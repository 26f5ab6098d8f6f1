#pragma once
// Typed reads the rendering sections share: bounded numbers, named choices, colours, image sizes
// and 3-vectors, each refusing with the located "found X, expected Y" of TableReader. Included by
// .cpp files only (toml++).
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "options/image_size.hpp"
#include "options/limits.hpp"
#include "scene/toml_reader.hpp"
#include "util/color.hpp"

namespace toptrace::scene {

// The number at `key` in the unit of `r` (deg for angles, deg/s, s, px, or plain), refused
// outside r with the message of options::check_range, e.g. "found 2005 deg, expected
// -360 <= azimuth <= 360 deg"; a plain number where r's unit is not SI gets the hint that plain
// numbers are SI.
std::optional<double> optional_bounded(const TableReader& t, std::string_view key, Quantity q,
                                       const options::Range& r);
// An integer in [lo, hi].
std::optional<std::int64_t> optional_integer_in(const TableReader& t, std::string_view key,
                                                std::int64_t lo, std::int64_t hi);
// The index in `names` of the string at `key`; anything else is refused with the list and the
// nearest name.
std::optional<std::size_t> optional_choice(const TableReader& t, std::string_view key,
                                           std::span<const std::string_view> names);

// "#rrggbb", "#rrggbbaa", [r, g, b] or [r, g, b, a] with components in 0..1.
std::optional<Color> optional_color(const TableReader& t, std::string_view key);
// The same for one node (an element of cone_colors), named `path` in messages.
Color color_from(const TableReader& t, const toml::node& node, const std::string& path);

// "1280x720" (options::parse_image_size, the rule of --size) or [1280, 720]: even,
// 2..kMaxImageSide each.
std::optional<options::ImageSize> optional_image_size(const TableReader& t, std::string_view key);

// Three plain numbers (world units or directions); `nonzero` refuses [0, 0, 0].
std::optional<glm::dvec3> optional_dvec3(const TableReader& t, std::string_view key,
                                         bool nonzero = false);

}  // namespace toptrace::scene
