// Euler angles of (6.3): Ω from the rates against finite differences, and the inverse maps.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "physics/euler_angles.hpp"

namespace toptrace::physics {
namespace {
EulerAngles path(double t) {
  return {0.3 + 1.1 * t, 0.7 + 0.4 * t, -0.2 + 5.0 * t};
}
const EulerRates kRates{1.1, 0.4, 5.0};
}  // namespace

TEST(Kinematics, OmegaFromEulerRatesMatchesFiniteDifferencesOf63) {
  for (double t : {0.0, 0.5, 1.3, 4.0}) {
    const double h = 1e-5;
    const Eigen::Matrix3d R = rotation_from_euler(path(t));
    const Eigen::Matrix3d R_dot =
        (rotation_from_euler(path(t + h)) - rotation_from_euler(path(t - h))) / (2 * h);
    const Eigen::Matrix3d W = R.transpose() * R_dot;  // [Ω]×, from Ω_i = −½ ε_ijk (RᵀṘ)_jk
    const Eigen::Vector3d w_fd(W(2, 1), W(0, 2), W(1, 0));
    const Eigen::Vector3d w = omega_from_euler_rates(path(t), kRates);
    EXPECT_LT((w - w_fd).norm(), 1e-8) << "t = " << t;
    EXPECT_LT((W + W.transpose()).norm(), 1e-8);  // skew: R stays a rotation
  }
}

TEST(Kinematics, EulerRatesFromOmegaInvertsTheMap) {
  const EulerAngles e = path(0.8);
  const EulerRates r = euler_rates_from_omega(e, omega_from_euler_rates(e, kRates));
  EXPECT_NEAR(r.phi_dot, kRates.phi_dot, 1e-13);
  EXPECT_NEAR(r.theta_dot, kRates.theta_dot, 1e-13);
  EXPECT_NEAR(r.psi_dot, kRates.psi_dot, 1e-13);
  EXPECT_THROW(euler_rates_from_omega({0, 0, 0}, {1, 2, 3}), std::domain_error);
}

TEST(Kinematics, AnglesFromRotationInvert63) {
  for (const EulerAngles e :
       {EulerAngles{0.3, 0.7, -0.2}, EulerAngles{-2.0, 2.9, 3.0}, EulerAngles{1.0, 1e-3, 0.5}}) {
    const EulerAngles back = euler_from_rotation(rotation_from_euler(e));
    EXPECT_NEAR(back.phi, e.phi, 1e-10);
    EXPECT_NEAR(back.theta, e.theta, 1e-12);
    EXPECT_NEAR(back.psi, e.psi, 1e-10);
  }
  // At θ = 0 only φ + ψ is defined; the rotation is still reproduced.
  const Eigen::Matrix3d R0 = rotation_from_euler({0.4, 0, 0.9});
  EXPECT_LT((rotation_from_euler(euler_from_rotation(R0)) - R0).norm(), 1e-14);
  // (6.3) is Rz(φ) Rx(θ) Rz(ψ) and its third column is R3 = (sinθ sinφ, −sinθ cosφ, cosθ).
  const EulerAngles e{0.3, 0.7, -0.2};
  const Eigen::Matrix3d Rz =
      Eigen::AngleAxisd(e.phi, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      Eigen::AngleAxisd(e.theta, Eigen::Vector3d::UnitX()).toRotationMatrix() *
      Eigen::AngleAxisd(e.psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((rotation_from_euler(e) - Rz).norm(), 1e-15);
}

}  // namespace toptrace::physics
