#pragma once
// Degrees and revolutions against radians, defined once. Inside, every angle is in rad and every
// rate in rad/s (SI); users read and write degrees and rev/s (scene files, HUD, figures, CSVs).
#include <numbers>

namespace toptrace {

inline constexpr double kDegPerRad = 180 / std::numbers::pi;      // also (deg/s) per (rad/s)
inline constexpr double kRadPerDeg = std::numbers::pi / 180;      // also (rad/s) per (deg/s)
inline constexpr double kRevPerRad = 1 / (2 * std::numbers::pi);  // also (rev/s) per (rad/s)
inline constexpr double kRadPerRev = 2 * std::numbers::pi;        // also (rad/s) per (rev/s)

}  // namespace toptrace
