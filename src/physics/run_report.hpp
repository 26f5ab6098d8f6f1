#pragma once
// What one run of a scene comes to, in numbers: the invariants' drift over its samples (what
// `toptrace simulate` reports), the range of the nutation angle about k, and the first maximum
// of that angle (for an awakened top: θmax and the time of (an16), found as an event).
#include <cstddef>
#include <optional>

#include "physics/integrator.hpp"
#include "physics/invariants.hpp"

namespace toptrace::physics {

struct RunReport {
  InvariantDrift drift;  // over the samples at t = 0, dt, 2dt, … ≤ duration
  std::size_t samples = 0;
  double theta_min = 0;  // angle between R3 and k over the samples, rad
  double theta_max = 0;
  struct Maximum {
    double t = 0;      // s
    double theta = 0;  // rad
  };
  std::optional<Maximum> first_maximum;  // of the angle, located to 1e-13 s, if within duration
};

RunReport report_run(const Model& model, const State& initial, const IntegratorOptions& options,
                     double duration, double dt);

}  // namespace toptrace::physics
