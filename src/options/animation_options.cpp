#include "options/animation_options.hpp"

#include <algorithm>
#include <cmath>

namespace toptrace::options {

double shown_duration(const AnimationOptions& a, double simulation_duration) {
  return a.duration.value_or(simulation_duration);
}

double exposure_seconds(const AnimationOptions& a) {
  return a.shutter_deg / 360 * a.speed / a.fps;
}

std::int64_t frame_count(double duration, double fps, double speed) {
  return static_cast<std::int64_t>(std::llround(duration * fps / speed)) + 1;
}

double frame_time(std::int64_t k, double duration, double fps, double speed) {
  return std::min(static_cast<double>(k) * speed / fps, duration);
}

}  // namespace toptrace::options
