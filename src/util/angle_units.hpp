#pragma once
// The factors from radians to the units users read (degrees, revolutions): one definition for
// every file, where each had its own (a unity batch sees a second definition as a redefinition).
#include <numbers>

namespace toptrace {

inline constexpr double kDeg = 180 / std::numbers::pi;            // degrees per radian
inline constexpr double kRevPerRad = 1 / (2 * std::numbers::pi);  // revolutions per radian

}  // namespace toptrace
