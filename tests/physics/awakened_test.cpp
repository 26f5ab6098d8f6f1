// The awakened top (an5–an19): its closed forms against each other and against integration.
#include <gtest/gtest.h>

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <numbers>

#include "physics/euler_angles.hpp"
#include "physics/table1.hpp"
#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {
AwakenedTop top_n(int n) {
  return AwakenedTop{lagrange_params(testing::cone_model()), 0.2, 2 * std::numbers::pi * n};
}
}  // namespace

TEST(Awakened, GammaAndDeltaMatchThePapersNumbers) {
  // (an18) prints γ = 0.565694455e-3 for n = 1: that is ψ̇0 = 2 · 3.14 rad/s, i.e. π rounded to
  // 3.14 (with 2π the value is 0.566268553e-3, 0.1 % larger); 3.14 gives 0.56569455e-3 exactly,
  // so the printed ninth digit is a slip. (an19): δ = 0.3672e-4.
  const AwakenedTop papers{lagrange_params(testing::cone_model()), 0.2, 2 * 3.14};
  EXPECT_NEAR(papers.gamma(), 0.565694455e-3, 2e-10);
  EXPECT_NEAR(top_n(1).gamma(), 0.566268553e-3, 1e-12);
  EXPECT_NEAR(top_n(1).delta(), 0.3672e-4, 1e-15);
}

TEST(Awakened, ThetaMaxIsATurningPointOfTheEffectiveEnergy) {
  for (int n : {1, 10, 13, 16, 20, 23, 25, 26}) {
    const AwakenedTop top = top_n(n);
    const double th = top.theta_max();
    // (an14) with θ̇ = 0: U_eff(θmax) = E − ... i.e. ½I2θ̇² + U_eff = E.
    EXPECT_NEAR(top.U_eff(th), top.energy(), 1e-14) << n;
    EXPECT_NEAR(top.theta_dot(th), 0, 2e-5) << n;  // √ of a rounding-level radicand
    EXPECT_NEAR(top.U_eff(0) + 0.5 * top.delta(), top.energy(), 1e-15) << n;
  }
}

TEST(Awakened, InitialOmegaIsTheEulerRatesAtTheVertical) {
  const AwakenedTop top = top_n(10);
  // Ω(0) from (6.3) at θ = φ = ψ = 0 with θ̇0, φ̇0, ψ̇0.
  const Eigen::Vector3d w =
      omega_from_euler_rates({0, 0, 0}, {top.phi_dot0(), top.theta_dot0, top.psi_dot0});
  EXPECT_LT((w - top.initial().omega).norm(), 1e-14);
  EXPECT_NEAR(top.m_psi(), top.p.I3 * w.z(), 1e-15);  // (an6)
}

// The elliptic closed form of (an16) against direct quadrature of the integral as printed.
TEST(Awakened, TimeToMaximumAgreesWithQuadratureOfAn16) {
  boost::math::quadrature::tanh_sinh<double> quad;
  for (int n : {1, 10, 20, 26}) {
    const AwakenedTop top = top_n(n);
    const double E = top.energy(), b = top.p.b, g = top.gamma();
    const double x_max = 1 - top.cos_theta_max();
    const auto integrand = [&](double x) {
      const double v = x * ((E - b + b * x) * (2 - x) - g);
      return v > 0 ? 1 / std::sqrt(v) : 0.0;
    };
    const double t = quad.integrate(integrand, 0.0, x_max) / std::sqrt(2 / top.p.I2);
    // The printed integrand cancels badly near x_max (f(x) → 0 as a difference of O(E) terms),
    // which limits the quadrature to ~1e-6; the integration test (Table1) checks to 1e-8.
    EXPECT_NEAR(top.time_to_theta_max(), t, 2e-6 * t) << n;
  }
}

// θ(t) from integration of (hb8, hb9) obeys the first integral (an15) and θ̈ of (an12).
TEST(Awakened, IntegratedNutationObeysTheEffectiveProblem) {
  const Model m = testing::cone_model();
  const AwakenedTop top = top_n(13);
  auto integrator = make_integrator(m, top.initial(), {Method::Adaptive, 1e-13});
  std::vector<double> times;
  for (double t = 0.05; t < 2 * top.time_to_theta_max(); t += 0.05) times.push_back(t);
  int checked = 0;
  for (const State& s : sample_at(*integrator, times)) {
    const double c = s.R(2, 2);
    const double theta = std::acos(c);
    if (std::sin(theta) < 0.2) continue;  // both rates divide by sinθ
    ++checked;
    // |θ̇| = |d(cosθ)/dt| / sinθ; d(cosθ)/dt = (k, Ṙ3).
    const double theta_dot = std::abs(axis_height_rate(m, s)) / std::sin(theta);
    EXPECT_NEAR(theta_dot, top.theta_dot(theta), 1e-7);
    EXPECT_NEAR(precession_rate(m, s), top.phi_dot(theta), 1e-8);  // (an9)
  }
  EXPECT_GT(checked, 10);
}

}  // namespace toptrace::physics
