#pragma once
// The sample times t = 0, dt, 2dt, … ≤ duration of `toptrace simulate` and of a sweep job's run,
// defined once: the count forgives rounding in duration / dt (1 / 0.1 = 9.999…: 11 samples).
#include <algorithm>
#include <cmath>
#include <cstddef>

namespace toptrace {

inline std::size_t sample_count(double duration, double dt) {
  return static_cast<std::size_t>(std::floor(duration / dt + 1e-9)) + 1;
}

inline double sample_time(std::size_t i, double dt, double duration) {
  return std::min(static_cast<double>(i) * dt, duration);
}

}  // namespace toptrace
