// Nutation angle, precession and spin rates about k against finite differences of the Euler
// angles of (6.3) (k = e3, where the two descriptions coincide).
#include "physics/observables.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "physics/euler_angles.hpp"
#include "physics_test_util.hpp"

namespace toptrace::physics {

TEST(Observables, RatesMatchFiniteDifferencesOfEulerAngles) {
  const Model m = testing::cone_model();
  const AwakenedTop top{lagrange_params(m), 0.5, 2 * std::numbers::pi * 12};
  const double h = 1e-5;
  auto integrator = make_integrator(m, top.initial(), {Method::Adaptive, 1e-13});
  for (double t : {0.2, 0.35, 0.5}) {
    const std::vector<double> times{t - h, t, t + h};
    const auto s = sample_at(*integrator, times);
    const EulerAngles a = euler_from_rotation(s[0].R), b = euler_from_rotation(s[1].R),
                      c = euler_from_rotation(s[2].R);
    auto unwrap = [](double d) { return std::remainder(d, 2 * std::numbers::pi); };
    EXPECT_NEAR(nutation_angle(m, s[1]), b.theta, 1e-12);
    EXPECT_NEAR(precession_rate(m, s[1]), unwrap(c.phi - a.phi) / (2 * h), 1e-5);
    EXPECT_NEAR(spin_rate(m, s[1]), unwrap(c.psi - a.psi) / (2 * h), 1e-4);
  }
  // At the vertical (t = 0) the pole limit is the closed form φ̇0 of (an10).
  EXPECT_NEAR(precession_rate_at_pole(m, top.initial()), top.phi_dot0(), 1e-12);
  EXPECT_NEAR(spin_rate(m, top.initial()), top.psi_dot0, 1e-12);
}

}  // namespace toptrace::physics
