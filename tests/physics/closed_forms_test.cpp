// Each closed-form motion against integration of (hb8, hb9) from the same Ω(0): R within 1e-9
// over 5 s.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {

using testing::cone_model;
using testing::max_rotation_error;

const IntegratorOptions kTight{Method::Adaptive, 1e-14};
constexpr double kT = 5.0;
constexpr double kRTol = 1e-9;

Eigen::Vector3d k_inclined(double deg_from_vertical) {
  const double a = deg_from_vertical * std::numbers::pi / 180;
  return {0, std::sin(a), std::cos(a)};
}

}  // namespace

TEST(ClosedForms, SleepingTopAn4) {
  const Model m = cone_model();
  const SleepingTop top{2 * std::numbers::pi * 30};
  EXPECT_LT(
      max_rotation_error(m, top.initial(), kTight, kT, 0.01, [&](double t) { return top.R(t); }),
      kRTol);
}

TEST(ClosedForms, HorizontalPrecessionAn23) {
  const Model m = cone_model(Eigen::Vector3d::UnitY());  // k = e2 (an20)
  const HorizontalTop top{lagrange_params(m), 2 * std::numbers::pi * 20};
  EXPECT_NEAR(top.theta_dot0(), m.b / (m.inertia(2, 2) * 2 * std::numbers::pi * 20),
              1e-15);  // (an24)
  EXPECT_LT(
      max_rotation_error(m, top.initial(), kTight, kT, 0.01, [&](double t) { return top.R(t); }),
      kRTol);
}

// (an28) is R_k(γt) Rz(αt): the explicit matrix equals the product of the two rotations.
TEST(ClosedForms, InclinedMatrixAn28IsARotationAboutKTimesOneAboutE3) {
  const Model m = cone_model(k_inclined(35));
  const InclinedTop top{lagrange_params(m), m.k.y(), m.k.z(), 3.0};
  for (double t : {0.0, 0.1, 0.77, 2.5}) {
    const Eigen::Matrix3d product =
        Eigen::AngleAxisd(top.gamma * t, m.k).toRotationMatrix() *
        Eigen::AngleAxisd(top.alpha() * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_LT((top.R(t) - product).cwiseAbs().maxCoeff(), 1e-14) << "t = " << t;
  }
  // (an30) with c and Ω3 of (an32) is (an33).
  const double I2 = m.inertia(1, 1), I3 = m.inertia(2, 2);
  EXPECT_NEAR((I2 - I3) / I2 * top.omega3() + m.b * top.k2 / (I2 * top.c()), top.alpha(), 1e-9);
  // R is consistent with Ω: RᵀṘ = [Ω]× (hb9), checked by a central difference.
  const double t = 0.4, h = 1e-6;
  const Eigen::Matrix3d W = top.R(t).transpose() * (top.R(t + h) - top.R(t - h)) / (2 * h);
  const double tol = 1e-7 * top.omega(t).norm();  // O(h² |Ω|³) of the central difference
  EXPECT_NEAR(W(2, 1), top.omega(t).x(), tol);
  EXPECT_NEAR(W(0, 2), top.omega(t).y(), tol);
  EXPECT_NEAR(W(1, 0), top.omega(t).z(), tol);
}

struct InclinedCase {
  const char* name;
  char letter;
  double h, r;      // cone height and radius, m
  double tilt_deg;  // angle between R3(0) = e3 and k
  double gamma;     // precession frequency, rad/s
};

class InclinedCases : public ::testing::TestWithParam<InclinedCase> {};

TEST_P(InclinedCases, MatchIntegration) {
  const InclinedCase c = GetParam();
  const Model m = cone_model(k_inclined(c.tilt_deg), c.h, c.r);
  const LagrangeParams p = lagrange_params(m);
  EXPECT_EQ(analyse_inclined(p, m.k.z()).case_letter, c.letter);
  const InclinedTop top{p, m.k.y(), m.k.z(), c.gamma};
  EXPECT_LT(
      max_rotation_error(m, top.initial(), kTight, kT, 0.01, [&](double t) { return top.R(t); }),
      kRTol);
}

// Low top 2h < r, high top 2h > r, symmetric 2h = r; k3 > 0 above the horizon, < 0 below.
INSTANTIATE_TEST_SUITE_P(CasesAtoE, InclinedCases,
                         ::testing::Values(InclinedCase{"A_slow", 'A', 0.02, 0.06, 30, 2.0},
                                           InclinedCase{"A_fast", 'A', 0.02, 0.06, 30, 40.0},
                                           InclinedCase{"B", 'B', 0.12, 0.06, 120, 5.0},
                                           InclinedCase{"C", 'C', 0.12, 0.06, 30, 5.0},
                                           InclinedCase{"D", 'D', 0.02, 0.06, 120, 5.0},
                                           InclinedCase{"E", 'E', 0.03, 0.06, 40, 5.0}),
                         [](const auto& info) { return std::string(info.param.name); });

// Case A2: at γ = γcrit the top precesses without rotating about R3 (α = 0).
TEST(ClosedForms, CaseA2PrecessesWithoutRotation) {
  const Model m = cone_model(k_inclined(30), 0.02, 0.06);
  const LagrangeParams p = lagrange_params(m);
  const InclinedAnalysis a = analyse_inclined(p, m.k.z());
  ASSERT_TRUE(a.gamma_crit.has_value());
  const double I2 = p.I2, I3 = p.I3;
  EXPECT_NEAR(*a.gamma_crit, std::sqrt(-m.b / ((I2 - I3) * m.k.z())), 1e-12);
  const InclinedTop top{p, m.k.y(), m.k.z(), *a.gamma_crit};
  EXPECT_NEAR(top.alpha(), 0, 1e-12);
  EXPECT_LT(
      max_rotation_error(m, top.initial(), kTight, kT, 0.01, [&](double t) { return top.R(t); }),
      kRTol);
}

// Case C3: for α > α(γcrit) the two precession frequencies of (an37) both move without nutation.
TEST(ClosedForms, CaseC3TwoPrecessionRatesForOneRotationRate) {
  const Model m = cone_model(k_inclined(30));
  const LagrangeParams p = lagrange_params(m);
  const InclinedAnalysis a = analyse_inclined(p, m.k.z());
  ASSERT_EQ(a.case_letter, 'C');
  ASSERT_TRUE(a.alpha_crit.has_value());
  EXPECT_NEAR(*a.alpha_crit, 2 * std::sqrt((p.I2 - p.I3) * p.b * m.k.z()) / p.I3, 1e-9);
  EXPECT_EQ(gammas_for_alpha(p, m.k.z(), 0.5 * *a.alpha_crit).count, 0);  // C1
  const double alpha = 1.5 * *a.alpha_crit;
  const GammaRoots roots = gammas_for_alpha(p, m.k.z(), alpha);
  ASSERT_EQ(roots.count, 2);
  for (double g : {roots.minus, roots.plus}) {
    const InclinedTop top{p, m.k.y(), m.k.z(), g};
    EXPECT_NEAR(top.alpha(), alpha, 1e-9 * alpha);
    // (R3, k) stays constant: no nutation, checked on the integrated motion.
    auto integrator = make_integrator(m, top.initial(), kTight);
    std::vector<double> times;
    for (double t = 0; t <= 2.0; t += 0.05) times.push_back(t);
    for (const State& s : sample_at(*integrator, times))
      EXPECT_NEAR(s.R.col(2).dot(m.k), m.k.z(), 1e-10) << "gamma = " << g;
  }
}

}  // namespace toptrace::physics
