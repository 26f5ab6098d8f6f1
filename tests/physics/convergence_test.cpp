// Measured convergence orders: error against a closed form as the step (or tolerance) shrinks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {

// Horizontal precession (an23) for 1 s: the error of R at t = 1.
double horizontal_error(const IntegratorOptions& o) {
  const Model m = testing::cone_model(Eigen::Vector3d::UnitY());
  const HorizontalTop top{lagrange_params(m), 2 * std::numbers::pi * 5};
  const State s = testing::integrate_to(m, top.initial(), o, 1.0);
  return (s.R - top.R(1.0)).cwiseAbs().maxCoeff();
}

// An asymmetric body has no closed form: compare with a tight adaptive reference.
double asymmetric_error(const IntegratorOptions& o) {
  BodyDef body;
  body.inertia = Eigen::Vector3d(2.0e-3, 1.4e-3, 0.9e-3).asDiagonal();
  body.mass = 0.2;
  body.com = {0.01, -0.02, 0.04};
  const Model m = make_model(body, Gravity{9.8, Eigen::Vector3d(0.1, 0.2, 1).normalized()});
  State s0;
  s0.omega = {2.0, -1.0, 25.0};
  const State ref = testing::integrate_to(m, s0, {Method::Adaptive, 1e-14}, 0.5);
  const State s = testing::integrate_to(m, s0, o, 0.5);
  return (s.R - ref.R).cwiseAbs().maxCoeff();
}

double observed_order(double e_coarse, double e_fine, double ratio) {
  return std::log(e_coarse / e_fine) / std::log(ratio);
}
}  // namespace

TEST(Convergence, GeometricStrangIsSecondOrder) {
  for (auto error : {&horizontal_error, &asymmetric_error}) {
    const double e1 = error({Method::Geometric, 0, 1e-3, 0, 2});
    const double e2 = error({Method::Geometric, 0, 2.5e-4, 0, 2});
    EXPECT_NEAR(observed_order(e1, e2, 4), 2.0, 0.15) << e1 << " " << e2;
  }
}

TEST(Convergence, GeometricYoshidaIsFourthOrder) {
  const double e1 = asymmetric_error({Method::Geometric, 0, 2e-3, 0, 4});
  const double e2 = asymmetric_error({Method::Geometric, 0, 5e-4, 0, 4});
  EXPECT_NEAR(observed_order(e1, e2, 4), 4.0, 0.3) << e1 << " " << e2;
}

TEST(Convergence, Rk4IsFourthOrder) {
  const double e1 = horizontal_error({Method::RK4, 0, 1e-3});
  const double e2 = horizontal_error({Method::RK4, 0, 2.5e-4});
  EXPECT_NEAR(observed_order(e1, e2, 4), 4.0, 0.2) << e1 << " " << e2;
}

// Error-controlled methods: the global error is proportional to the tolerance
// (order 1 in the tolerance) and reaches the 1e-9 level the closed-form checks need.
TEST(Convergence, AdaptiveErrorIsProportionalToTolerance) {
  for (Method method : {Method::Adaptive, Method::Dopri5}) {
    const double e1 = horizontal_error({method, 1e-8});
    const double e2 = horizontal_error({method, 1e-11});
    const double slope = observed_order(e1, e2, 1e3);
    EXPECT_GT(slope, 0.6) << method_name(method) << " " << e1 << " " << e2;
    EXPECT_LT(slope, 1.4) << method_name(method) << " " << e1 << " " << e2;
    EXPECT_LT(e2, 1e-9) << method_name(method);
  }
}

}  // namespace toptrace::physics
