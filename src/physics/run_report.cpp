#include "physics/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/observables.hpp"
#include "physics/sampling.hpp"
#include "util/sample_grid.hpp"

namespace toptrace::physics {

RunReport report_run(const Model& model, const State& initial, const IntegratorOptions& options,
                     double duration, double dt) {
  RunReport r;
  auto integrator = make_integrator(model, initial, options);
  InvariantTracker tracker(model, initial);
  r.theta_min = r.theta_max = nutation_angle(model, initial);
  constexpr std::size_t kChunk = 4096;  // samples integrated at a time
  const std::size_t n = sample_count(duration, dt);
  std::vector<double> times;
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    times.clear();
    for (std::size_t i = begin; i < std::min(n, begin + kChunk); ++i)
      times.push_back(sample_time(i, dt, duration));
    for (const State& s : sample_at(*integrator, times)) {
      tracker.add(s);
      const double theta = nutation_angle(model, s);
      r.theta_min = std::min(r.theta_min, theta);
      r.theta_max = std::max(r.theta_max, theta);
    }
  }
  r.samples = n;
  r.drift = tracker.drift();
  // The first maximum: d/dt (R3, k) rises through zero (the event Table 1 uses).
  auto events = make_integrator(model, initial, options);
  if (const auto e = find_first_rising(
          *events, [&](const State& s) { return axis_height_rate(model, s); }, duration))
    r.first_maximum = RunReport::Maximum{e->t, nutation_angle(model, e->state)};
  return r;
}

}  // namespace toptrace::physics
