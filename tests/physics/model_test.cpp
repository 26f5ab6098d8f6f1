#include <gtest/gtest.h>

#include <Eigen/LU>

#include "physics/body.hpp"

namespace toptrace::physics {

TEST(Model, ConeOfAn17HasThePapersMomentsAndB) {
  const Model m = make_model(cone_body(0.1, 0.12, 0.06), Gravity{});
  // (an17): L = 0.09 m, I1 = I2 = 918e-6, I3 = 108e-6; (an18): b = 0.0882.
  EXPECT_NEAR(m.L, 0.09, 1e-15);
  EXPECT_NEAR(m.inertia(0, 0), 918e-6, 1e-18);
  EXPECT_NEAR(m.inertia(1, 1), 918e-6, 1e-18);
  EXPECT_NEAR(m.inertia(2, 2), 108e-6, 1e-18);
  EXPECT_NEAR(m.b, 0.0882, 1e-15);
  EXPECT_TRUE(is_lagrange_top(m));
  const LagrangeParams p = lagrange_params(m);
  EXPECT_DOUBLE_EQ(p.I2, m.inertia(1, 1));
  EXPECT_DOUBLE_EQ(p.I3, m.inertia(2, 2));
}

TEST(Model, PrincipalAxesDiagonaliseAGeneralTensor) {
  BodyDef body;
  body.inertia << 3, 0.4, -0.2, 0.4, 2, 0.1, -0.2, 0.1, 1.5;
  body.com = {0.1, -0.2, 0.3};
  const Model m = make_model(body, Gravity{});
  const Eigen::Matrix3d D = m.principal_axes.transpose() * m.inertia * m.principal_axes;
  EXPECT_LT((D - Eigen::Matrix3d(m.principal_moments.asDiagonal())).norm(), 1e-12);
  EXPECT_NEAR(m.principal_axes.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(m.z0.norm(), 1.0, 1e-15);
  EXPECT_FALSE(is_lagrange_top(m));
  EXPECT_THROW(lagrange_params(m), std::invalid_argument);
}

TEST(Model, RefusesNonPositiveDefiniteInertia) {
  BodyDef body;
  body.inertia = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_THROW(make_model(body, Gravity{}), std::invalid_argument);
}

}  // namespace toptrace::physics
