#pragma once
// Shared helpers of the physics tests.
#include <cmath>
#include <functional>
#include <vector>

#include "physics/body.hpp"
#include "physics/closed_forms.hpp"
#include "physics/sampling.hpp"

namespace toptrace::physics::testing {

// The cone top of (an17).
inline Model cone_model(Eigen::Vector3d k = Eigen::Vector3d::UnitZ(), double h = 0.12,
                        double r = 0.06) {
  return make_model(cone_body(0.1, h, r), Gravity{9.8, k.normalized()});
}

// Samples every dt on [0, T] and returns max over samples of ‖R_num − R_exact(t)‖_max.
inline double max_rotation_error(const Model& model, const State& initial,
                                 const IntegratorOptions& o, double T, double dt,
                                 const std::function<Eigen::Matrix3d(double)>& exact) {
  std::vector<double> times;
  for (double t = 0; t <= T + 1e-12; t += dt) times.push_back(t);
  auto integrator = make_integrator(model, initial, o);
  const auto states = sample_at(*integrator, times);
  double err = 0;
  for (std::size_t i = 0; i < times.size(); ++i)
    err = std::max(err, (states[i].R - exact(times[i])).cwiseAbs().maxCoeff());
  return err;
}

inline State integrate_to(const Model& model, const State& initial, const IntegratorOptions& o,
                          double t) {
  auto integrator = make_integrator(model, initial, o);
  const double times[] = {t};
  return sample_at(*integrator, times).front();
}

}  // namespace toptrace::physics::testing
