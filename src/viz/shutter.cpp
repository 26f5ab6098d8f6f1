#include "viz/shutter.hpp"

#include <algorithm>
#include <cmath>

namespace toptrace::viz {

Exposure exposure_of(const options::AnimationOptions& a) {
  return {options::exposure_seconds(a), a.speed / a.fps};
}

int sector_period(int sectors, std::size_t colours) {
  const int n = std::max(1, static_cast<int>(colours));
  return sectors % n == 0 ? n : sectors;
}

double shown_sweep_rad(double spin_rad_s, const Exposure& exposure, double period_rad) {
  if (!(exposure.seconds > 0) || !(period_rad > 0)) return 0;
  const double sweep = std::abs(spin_rad_s) * exposure.seconds / period_rad;  // periods
  const double turn = std::abs(spin_rad_s) * exposure.frame_interval_s / period_rad;
  if (!(turn > kStrobeStart) || !std::isfinite(turn)) return sweep * period_rad;
  const double whole = std::max(1.0, std::ceil(sweep - 1e-9));
  const double x = std::clamp((turn - kStrobeStart) / (kStrobeFull - kStrobeStart), 0.0, 1.0);
  const double s = x * x * (3 - 2 * x);  // smoothstep
  return (sweep + s * (whole - sweep)) * period_rad;
}

}  // namespace toptrace::viz
