#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "physics/euler_poisson.hpp"

namespace toptrace::physics {
namespace {
Model asymmetric_rhs_model() {
  BodyDef body;
  body.inertia = Eigen::Vector3d(2.0e-3, 1.3e-3, 0.7e-3).asDiagonal();
  body.mass = 0.3;
  body.com = {0.02, -0.01, 0.05};
  return make_model(body, Gravity{9.81, Eigen::Vector3d(0.3, -0.2, 0.9).normalized()});
}
}  // namespace

// (hb14, hb15) written out in components must equal the vector form (hb10, hb11) we integrate.
TEST(Rhs, ReducedSystemMatchesComponentFormHb14Hb15) {
  const Model m = asymmetric_rhs_model();
  const double I1 = m.inertia(0, 0), I2 = m.inertia(1, 1), I3 = m.inertia(2, 2);
  const Eigen::Vector3d z = m.z0;
  const Eigen::Vector3d W(3.0, -1.5, 20.0);
  const Eigen::Vector3d K = Eigen::Vector3d(0.2, 0.5, -0.7).normalized();
  ReducedPacked y{W.x(), W.y(), W.z(), K.x(), K.y(), K.z()}, dy{};
  reduced_rhs(m, y, dy);
  const double b = m.b;
  EXPECT_NEAR(dy[0], (I2 - I3) / I1 * W.y() * W.z() + b / I1 * (K.y() * z.z() - K.z() * z.y()),
              1e-12);
  EXPECT_NEAR(dy[1], (I3 - I1) / I2 * W.x() * W.z() + b / I2 * (K.z() * z.x() - K.x() * z.z()),
              1e-12);
  EXPECT_NEAR(dy[2], (I1 - I2) / I3 * W.x() * W.y() + b / I3 * (K.x() * z.y() - K.y() * z.x()),
              1e-12);
  EXPECT_NEAR(dy[3], W.z() * K.y() - W.y() * K.z(), 1e-14);
  EXPECT_NEAR(dy[4], -W.z() * K.x() + W.x() * K.z(), 1e-14);
  EXPECT_NEAR(dy[5], W.y() * K.x() - W.x() * K.y(), 1e-14);
}

// K = Rᵀk evolves by (hb11) when R evolves by (hb9), and Ω̇ agrees between the two systems.
TEST(Rhs, FullAndReducedSystemsAgree) {
  const Model m = asymmetric_rhs_model();
  State s;
  s.R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  s.omega = {1.0, -2.0, 15.0};
  Packed dy{};
  euler_poisson_rhs(m, pack(s), dy);
  const Eigen::Matrix3d R_dot = Eigen::Map<const Eigen::Matrix3d>(dy.data());
  const Eigen::Vector3d K = s.R.transpose() * m.k;
  ReducedPacked y{s.omega.x(), s.omega.y(), s.omega.z(), K.x(), K.y(), K.z()}, dr{};
  reduced_rhs(m, y, dr);
  const Eigen::Vector3d K_dot = R_dot.transpose() * m.k;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(dr[i], dy[9 + i], 1e-12);
    EXPECT_NEAR(dr[3 + i], K_dot[i], 1e-12);
  }
}

// (hb9) in index form: Ṙ_ij = −ε_jkm Ω_k R_im.
TEST(Rhs, PoissonEquationIndexForm) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 0.5, 2).normalized()).toRotationMatrix();
  const Eigen::Vector3d w(0.3, -4.0, 2.5);
  const Eigen::Matrix3d R_dot = rotation_dot(R, w);
  auto eps = [](int i, int j, int k) { return 0.5 * (i - j) * (j - k) * (k - i); };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double v = 0;
      for (int k = 0; k < 3; ++k)
        for (int mm = 0; mm < 3; ++mm) v -= eps(j, k, mm) * w[k] * R(i, mm);
      EXPECT_NEAR(R_dot(i, j), v, 1e-14);
    }
}

}  // namespace toptrace::physics
