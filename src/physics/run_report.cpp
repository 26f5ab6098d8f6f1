#include "physics/run_report.hpp"

#include <algorithm>
#include <vector>

#include "physics/nutation_bounds.hpp"
#include "physics/sampling.hpp"
#include "util/sample_grid.hpp"

namespace toptrace::physics {

RunReport report_run(const Model& model, const State& initial, const IntegratorOptions& options,
                     double duration, double dt, const Eigen::Vector3d& axis) {
  RunReport r;
  auto integrator = make_integrator(model, initial, options);
  InvariantTracker tracker(model, initial);
  constexpr std::size_t kChunk = 4096;  // samples integrated at a time
  const std::size_t n = sample_count(duration, dt);
  std::vector<double> times;
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    times.clear();
    for (std::size_t i = begin; i < std::min(n, begin + kChunk); ++i)
      times.push_back(sample_time(i, dt, duration));
    for (const State& s : sample_at(*integrator, times)) tracker.add(s);
  }
  r.samples = n;
  r.drift = tracker.drift();
  // The angle's range and first maximum (d/dt (A, k) rising through zero: the event Table 1
  // uses) from a second pass over the dense output.
  auto events = make_integrator(model, initial, options);
  const AngleScan scan = scan_axis_angle(*events, model, initial, axis, duration);
  r.theta_min = scan.range.min;
  r.theta_max = scan.range.max;
  if (scan.first_maximum)
    r.first_maximum = RunReport::Maximum{scan.first_maximum->t, scan.first_maximum->theta};
  return r;
}

}  // namespace toptrace::physics
