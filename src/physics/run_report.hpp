#pragma once
// What one run of a scene comes to, in numbers: the invariants' drift over its samples (what
// `toptrace simulate` reports), the range of the angle between a body axis and k (R3 by
// default, or the axis a picture traces), and the first maximum of that angle (for an awakened
// top: θmax and the time of (an16)). The angles come from the dense output: the range is the
// angle at both ends and at every turning point, each located as an event, not the samples'.
#include <cstddef>
#include <optional>

#include "physics/integrator.hpp"
#include "physics/invariants.hpp"

namespace toptrace::physics {

struct RunReport {
  InvariantDrift drift;  // over the samples at t = 0, dt, 2dt, … ≤ duration
  std::size_t samples = 0;
  double theta_min = 0;  // angle between the axis and k over [0, duration], rad
  double theta_max = 0;
  struct Maximum {
    double t = 0;      // s
    double theta = 0;  // rad
  };
  std::optional<Maximum> first_maximum;  // of the angle, located to 1e-13 s, if within duration
};

// `axis`: unit, body axes (R3 = e3; the centre of mass's direction z(0); …).
RunReport report_run(const Model& model, const State& initial, const IntegratorOptions& options,
                     double duration, double dt,
                     const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ());

}  // namespace toptrace::physics
